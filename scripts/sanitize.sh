#!/usr/bin/env bash
# Builds the project under a sanitizer in a second build folder and runs the tests there;
# any sanitizer report fails the run.
# Usage: scripts/sanitize.sh [BUILD_DIR] [SUITE...] [-- CTEST_ARG...]
#          AddressSanitizer + UndefinedBehaviorSanitizer; BUILD_DIR defaults to build-asan.
#        scripts/sanitize.sh thread [BUILD_DIR] [SUITE...] [-- CTEST_ARG...]
#          ThreadSanitizer; BUILD_DIR defaults to build-tsan.
#   With no SUITE the whole suite is built and run. A SUITE is a test executable
#   (log_tests, replay_tests, ...) or fuzz_replay (the four corpus replays): only those are
#   built, and only their tests run (ctest labels). Arguments after -- go to ctest (a
#   subset: -E REGEX, -R REGEX).
# Benchmarks are skipped, and so is the Qt GUI: Qt's own allocations would count as
# leaks, and Qt is not built with ThreadSanitizer. The replay engine behind it is Qt-free
# and is built and tested here.
set -euo pipefail
cd "$(dirname "$0")/.."
mode=address
if [ "${1:-}" = thread ]; then
  mode=thread
  shift
fi
if [ "$mode" = thread ]; then
  dir="${1:-build-tsan}"
else
  dir="${1:-build-asan}"
fi
shift || true
suites=()
ctest_args=()
while [ "$#" -gt 0 ]; do
  if [ "$1" = -- ]; then
    shift
    ctest_args=("$@")
    break
  fi
  suites+=("$1")
  shift
done
if [ "$mode" = thread ]; then
  sanitizers="thread"
  # halt_on_error: the first report ends the test with a failure.
  export TSAN_OPTIONS="halt_on_error=1:abort_on_error=1:second_deadlock_stack=1:history_size=4"
else
  sanitizers="address,undefined"
  # halt_on_error: the first report ends the test with a failure; leaks count too.
  export ASAN_OPTIONS="halt_on_error=1:abort_on_error=1:detect_leaks=1:strict_string_checks=1"
  export UBSAN_OPTIONS="halt_on_error=1:abort_on_error=1:print_stacktrace=1"
fi
if [ "$mode" = thread ]; then
  flags="-fsanitize=thread -fno-omit-frame-pointer"
else
  flags="-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer"
fi
cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" -DSKILLSCOPE_BUILD_BENCH=OFF -DSKILLSCOPE_BUILD_GUI=OFF \
  -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=$sanitizers" \
  -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=$sanitizers"
if [ "${#suites[@]}" -eq 0 ]; then
  cmake --build "$dir" -j2
  ctest --test-dir "$dir" -j2 --output-on-failure ${ctest_args[@]+"${ctest_args[@]}"}
  exit 0
fi
targets=()
for suite in "${suites[@]}"; do
  if [ "$suite" = fuzz_replay ]; then
    targets+=(fuzz_replay_log_reader fuzz_replay_world_builder fuzz_replay_config fuzz_replay_database)
  else
    targets+=("$suite")
  fi
done
cmake --build "$dir" -j2 --target "${targets[@]}"
labels="^($(IFS='|'; echo "${suites[*]}"))\$"
ctest --test-dir "$dir" -j2 --output-on-failure -L "$labels" ${ctest_args[@]+"${ctest_args[@]}"}
