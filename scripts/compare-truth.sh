#!/usr/bin/env bash
# Ground truth for `skillscope compare` (docs/compare.md, "Checked against simulated
# matches"): simulated matches where yellow plays the baseline A, and the same seeds where it
# plays a variant B (blue plays the defaults in both), give the true difference B - A in
# yellow's pass success and possession kept. Then `compare` runs on the A matches only
# (yellow's carriers) and its observational and rollout estimates of B - A are printed
# beside the truth.
#
#   scripts/compare-truth.sh [VARIANT.pbtxt ...]    (default: kick_only, offensive_half_dribbling)
#   env: BIN (build/app/skillscope), OUT (build/compare-truth), DURATION (120 s),
#        SEEDS ("1 2 3"), ROLLOUTS (20), MAX_SPANS (30), JOBS (2)
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=${BIN:-build/app/skillscope}
OUT=${OUT:-build/compare-truth}
DURATION=${DURATION:-120}
SEEDS=${SEEDS:-"1 2 3"}
ROLLOUTS=${ROLLOUTS:-20}
MAX_SPANS=${MAX_SPANS:-30}
JOBS=${JOBS:-2}
VARIANTS=("$@")
[ ${#VARIANTS[@]} -eq 0 ] && VARIANTS=(docs/variants/kick_only.pbtxt docs/variants/offensive_half_dribbling.pbtxt)
mkdir -p "$OUT"

match() {  # name config seed
  local log="$OUT/$1_s$3.log" truth="$OUT/$1_s$3.truth.json"
  [ -s "$truth" ] && return 0
  if [ "$2" = default ]; then
    "$BIN" sim match --duration "$DURATION" --seed "$3" -o "$log" --truth "$truth" >/dev/null
  else
    "$BIN" sim match --duration "$DURATION" --seed "$3" --yellow-config "$2" -o "$log" \
      --truth "$truth" >/dev/null
  fi
}

for s in $SEEDS; do match default default "$s"; done
for v in "${VARIANTS[@]}"; do
  name=$(basename "$v" .pbtxt)
  for s in $SEEDS; do match "$name" "$v" "$s"; done
  logs=()
  for s in $SEEDS; do logs+=("$OUT/default_s$s.log"); done
  "$BIN" compare "${logs[@]}" --variant default --variant "$v" --team yellow \
    --rollouts "$ROLLOUTS" --max-spans "$MAX_SPANS" --jobs "$JOBS" --format json \
    >"$OUT/compare_$name.json"
done

python3 - "$OUT" "$SEEDS" "${VARIANTS[@]}" <<'PY'
import json, os, sys
out, seeds, variants = sys.argv[1], sys.argv[2].split(), sys.argv[3:]

def truth(name):
    kicks = completed = steals = lost = 0
    for s in seeds:
        t = json.load(open(os.path.join(out, f"{name}_s{s}.truth.json")))
        for k in t["kicks"]:
            if k["kicker"]["team"] != "yellow":
                continue
            kicks += 1
            completed += k["outcome"] == "completed"
            lost += k["outcome"] in ("intercepted", "out_touch_line", "out_goal_line")
        steals += sum(1 for x in t["steals"] if x["from"] == "yellow")
    # pass success: completed / yellow's kicks; kept: the share of yellow's possessions
    # (its kicks and the steals from it) that did not end in an interception, an out or a steal.
    return completed / max(kicks, 1), 1 - (lost + steals) / max(kicks + steals, 1), kicks

base = truth("default")
print(f"seeds {' '.join(seeds)}; yellow plays A (default) or B, blue the defaults")
print("| B | true pass success B - A | true kept B - A | observational B - A | rollouts B - A [95%] (spans, pairs) |")
print("|---|---|---|---|---|")
for v in variants:
    name = os.path.basename(v)[:-len(".pbtxt")]
    t = truth(name)
    c = json.load(open(os.path.join(out, f"compare_{name}.json")))
    est = {r["variant"]: r for r in c["estimate"]["rows"] if r["threat"] == "all"}
    rates = [est[k]["rate"] for k in est]
    obs = (rates[1] - rates[0]) if None not in rates else float("nan")
    pooled = [r for r in c["rollout_differences"]["rows"] if r["rank"] == "all"][0]
    spans = sum(1 for r in c["rollout_differences"]["rows"] if r["rank"] != "all")
    diff = pooled["difference"]
    print(f"| {name} | {t[0] - base[0]:+.3f} ({base[0]:.3f} -> {t[0]:.3f}, {base[2]}/{t[2]} kicks) "
          f"| {t[1] - base[1]:+.3f} | {obs:+.3f} | "
          f"{diff if diff is None else format(diff, '+.3f')} [{pooled['ci_lo']:+.3f}, {pooled['ci_hi']:+.3f}] ({spans}, {pooled['pairs']}) |")
PY
