#!/usr/bin/env bash
# Runs each libFuzzer target for N seconds (default 60) in an instrumented clang build
# (build-fuzz), starting from the committed corpus in tests/fuzz/corpus/TARGET; inputs it
# finds go to build-fuzz/corpus/TARGET, crashes to build-fuzz/crashes/TARGET.
# Usage: scripts/fuzz.sh [SECONDS] [TARGET...]   targets: log_reader world_builder config database
# A crash found becomes a regression test: copy its file to tests/fuzz/reproducers/TARGET/.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-60}"
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(log_reader world_builder config database)
dir=build-fuzz
CC=clang-14 CXX=clang++-14 cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DSKILLSCOPE_BUILD_BENCH=OFF -DSKILLSCOPE_FUZZ_INSTRUMENT=ON
cmake --build "$dir" -j2 --target $(printf 'fuzz_%s ' "${targets[@]}")
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1"
export UBSAN_OPTIONS="halt_on_error=1:abort_on_error=1:print_stacktrace=1"
status=0
for t in "${targets[@]}"; do
  mkdir -p "$dir/corpus/$t" "$dir/crashes/$t"
  echo "== fuzz_$t for ${seconds}s"
  rc=0
  "$dir/tests/fuzz/fuzz_$t" -max_total_time="$seconds" -print_final_stats=1 -timeout=20 -rss_limit_mb=2048 \
    -artifact_prefix="$dir/crashes/$t/" "$dir/corpus/$t" "tests/fuzz/corpus/$t" >"$dir/fuzz_$t.log" 2>&1 || rc=$?
  # The last status line (execs, coverage, features, corpus) and the final counters.
  grep -E '^#[0-9]+' "$dir/fuzz_$t.log" | tail -n 1 || true
  grep -E 'stat::(number_of_executed_units|average_exec_per_sec|peak_rss_mb)|ERROR|SUMMARY' "$dir/fuzz_$t.log" || true
  [ "$rc" -eq 0 ] || { echo "fuzz_$t failed (exit $rc), see $dir/fuzz_$t.log"; status=1; }
done
exit $status
