#!/usr/bin/env bash
# Builds the project with AddressSanitizer + UndefinedBehaviorSanitizer in a second build
# folder and runs the tests there; any sanitizer report fails the run.
# Usage: scripts/sanitize.sh [BUILD_DIR] [SUITE...]
#   BUILD_DIR defaults to build-asan. With no SUITE the whole suite is built and run.
#   A SUITE is a test executable (log_tests, world_tests, ...) or fuzz_replay (the four
#   corpus replays): only those are built, and only their tests run (ctest labels).
# Benchmarks are skipped, and so is the Qt GUI: Qt's own allocations would count as
# leaks. The replay engine behind it is Qt-free and is built and tested here.
set -euo pipefail
cd "$(dirname "$0")/.."
dir="${1:-build-asan}"
shift || true
flags="-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer"
cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" -DSKILLSCOPE_BUILD_BENCH=OFF -DSKILLSCOPE_BUILD_GUI=OFF \
  -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=address,undefined"
# halt_on_error: the first report ends the test with a failure; leaks count too.
export ASAN_OPTIONS="halt_on_error=1:abort_on_error=1:detect_leaks=1:strict_string_checks=1"
export UBSAN_OPTIONS="halt_on_error=1:abort_on_error=1:print_stacktrace=1"
if [ "$#" -eq 0 ]; then
  cmake --build "$dir" -j2
  ctest --test-dir "$dir" -j2 --output-on-failure
  exit 0
fi
targets=()
for suite in "$@"; do
  if [ "$suite" = fuzz_replay ]; then
    targets+=(fuzz_replay_log_reader fuzz_replay_world_builder fuzz_replay_config fuzz_replay_database)
  else
    targets+=("$suite")
  fi
done
cmake --build "$dir" -j2 --target "${targets[@]}"
labels="^($(IFS='|'; echo "$*"))\$"
ctest --test-dir "$dir" -j2 --output-on-failure -L "$labels"
