#!/usr/bin/env bash
# The simulated matches of scripts/compare-truth.sh: for each opponent team play (blue) and
# each yellow config (the baseline A and every variant B), one match per seed. Skips matches
# already written. Runs JOBS matches at a time.
#
#   scripts/compare-truth-matches.sh          (env as scripts/compare-truth.sh)
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=${SIM_BIN:-${BIN:-build/app/skillscope}}
OUT=${OUT:-build/compare-truth}
DURATION=${DURATION:-180}
SEEDS=${SEEDS:-$(seq -s ' ' 1 30)}
JOBS=${JOBS:-2}
OPPONENTS=${OPPONENTS:-"default scripts/truth/opponents/press_early.pbtxt scripts/truth/opponents/sit_back.pbtxt"}
VARIANTS=${VARIANTS:-"docs/variants/kick_only.pbtxt docs/variants/dr_forward_circle.pbtxt scripts/truth/variants/delta_high.pbtxt scripts/truth/variants/careful_passes.pbtxt"}
name() { [ "$1" = default ] && echo default || basename "$1" .pbtxt; }

jobs_list() {
  for o in $OPPONENTS; do
    for v in default $VARIANTS; do
      for s in $SEEDS; do echo "$o $v $s"; done
    done
  done
}

one() {  # opponent variant seed
  local dir="$OUT/$(name "$1")" log truth
  log="$dir/$(name "$2")_s$3.log"
  truth="$dir/$(name "$2")_s$3.truth.json"
  [ -s "$truth" ] && return 0
  mkdir -p "$dir"
  local args=(sim match --duration "$DURATION" --seed "$3" -o "$log.part" --truth "$truth.part")
  [ "$1" != default ] && args+=(--config "$1")
  [ "$2" != default ] && args+=(--yellow-config "$2")
  "$BIN" "${args[@]}" >/dev/null
  mv "$log.part" "$log" && mv "$truth.part" "$truth"
}
export -f one name
export BIN OUT DURATION
jobs_list | xargs -P "$JOBS" -n 3 bash -c 'one "$@"' _
