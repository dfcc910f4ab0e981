#!/usr/bin/env bash
# Writes the outputs of the main commands on the sample logs to a folder, so that two
# builds (before and after a refactor) can be compared byte for byte:
#
#   scripts/golden-outputs.sh build /tmp/before      # on the old build
#   scripts/golden-outputs.sh build /tmp/after       # on the new build
#   diff -r /tmp/before /tmp/after
#   scripts/golden-outputs.sh build /tmp/after /tmp/before   # the same: writes, then diffs
#
# Covers `frames`, `decisions`, `analyze` + `stats` + `events`, `config --defaults` and the
# simulator's tables and experiments, with small episode counts (a minute or two in all).
set -euo pipefail

usage="usage: golden-outputs.sh BUILD_DIR OUT_DIR [BEFORE_DIR]"
build=${1:?$usage}
out=${2:?$usage}
before=${3:-}
here=$(cd "$(dirname "$0")/.." && pwd)
bin="$build/app/skillscope"
[[ -x $bin ]] || { echo "golden-outputs.sh: $bin not found (build the skillscope target)" >&2; exit 2; }
mkdir -p "$out"
logs=("$here"/sample_logs/*.log.gz)

# Runs one command, keeping its stdout, stderr and exit code.
run() {
  local name=$1
  shift
  local rc=0
  "$bin" "$@" >"$out/$name.out" 2>"$out/$name.err" || rc=$?
  # Paths and wall-clock times differ between runs; keep them out of the comparison.
  sed -i -E "s|$here|ROOT|g; s|$out|OUT|g; s|(\"wall_time_s\": )[0-9.e+-]+|\\1T|" \
    "$out/$name.out" "$out/$name.err"
  echo "$rc" >"$out/$name.rc"
}

run config-defaults config --defaults
for log in "${logs[@]}"; do
  n=$(basename "$log" .log.gz)
  run "frames-$n" frames "$log"
  run "frames-$n-csv" frames "$log" --from 0 --to 20 --csv
  run "frames-$n-json" frames "$log" --from 0 --to 5 --json
  run "decisions-$n" decisions "$log" --team both --jobs 2
  run "decisions-$n-hindsight-csv" decisions "$log" --team both --target hindsight --csv --jobs 2
  run "decisions-$n-json" decisions "$log" --team blue --from 0 --to 30 --json
done

db="$out/analyze.db"
rm -f "$db"
run analyze analyze "${logs[@]}" --db "$db" --jobs 2 --frames -q
for fmt in md csv latex json; do run "stats-$fmt" stats --db "$db" --format "$fmt"; done
for type in kicks passes possession steals threats episodes decisions; do
  run "events-$type" events --db "$db" --type "$type" --csv
done
rm -f "$db"

for table in table2 table3; do run "sim-$table" sim "$table" --episodes 10 --seed 3 --causes; done
run sim-exp1-sda sim exp1 --opponent drive --dT 360 --approach sda --episodes 10 --seed 5 --json
run sim-exp2-dm sim exp2 --opponent clear --dT 260 --approach dm --episodes 10 --seed 5 --json
run sim-match sim match --duration 20 --seed 7 -o "$out/match.log.gz" --truth "$out/match.truth.json"
if [[ -f $out/match.log.gz ]]; then
  gzip -dc "$out/match.log.gz" | sha256sum >"$out/sim-match.log.sha256"
  rm -f "$out/match.log.gz"
  sed -i "s|$out|OUT|g" "$out/match.truth.json"
fi
echo "golden-outputs.sh: wrote $(ls "$out" | wc -l) files to $out"
if [[ -n $before ]]; then
  if diff -r "$before" "$out"; then
    echo "golden-outputs.sh: identical to $before"
  else
    echo "golden-outputs.sh: differs from $before" >&2
    exit 1
  fi
fi
