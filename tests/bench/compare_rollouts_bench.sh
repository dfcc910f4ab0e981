#!/usr/bin/env bash
# `compare --rollouts` at the default budget (docs/compare.md, "Speed"): ten simulated 180 s
# matches (seeds 1 to 10, made once), the defaults against K-only on yellow's carriers,
# --rollouts 20, --jobs 2; prints the wall time (goal: under 5 minutes) and the interval
# the rollouts reach.
#   tests/bench/compare_rollouts_bench.sh [BIN (build/app/skillscope)] [OUT (build/bench-logs)]
set -euo pipefail
cd "$(dirname "$0")/../.."
BIN=${1:-build/app/skillscope}
OUT=${2:-build/bench-logs}
mkdir -p "$OUT"
logs=()
for s in 1 2 3 4 5 6 7 8 9 10; do
  log="$OUT/match_s$s.log"
  [ -s "$log" ] || "$BIN" sim match --duration 180 --seed "$s" -o "$log" --truth "$OUT/match_s$s.truth.json" >/dev/null
  logs+=("$log")
done
start=$(date +%s.%N)
"$BIN" compare "${logs[@]}" --variant default --variant docs/variants/kick_only.pbtxt \
  --team yellow --rollouts 20 --jobs 2 --format json >"$OUT/compare.json"
end=$(date +%s.%N)
python3 - "$OUT/compare.json" "$start" "$end" <<'PY'
import json, sys
c = json.load(open(sys.argv[1]))
e = c["rollout_estimate"]["rows"][0]
wall = float(sys.argv[3]) - float(sys.argv[2])
print(f"compare of 10 x 180 s logs, defaults vs K-only, --rollouts 20, default budget, --jobs 2: "
      f"wall {wall:.1f} s (goal: under 300 s)")
print(f"possessions rolled out {e['rolled_out']} of {e['divergent_possessions']} divergent; "
      f"{e['rollouts']} rollouts; kept B - A per divergent possession {e['kept_difference']:+.3f} "
      f"[{e['ci_lo']:+.3f}, {e['ci_hi']:+.3f}] (width {e['ci_hi'] - e['ci_lo']:.3f}); per team "
      f"possession {e['per_team_possession']:+.3f} [{e['team_ci_lo']:+.3f}, {e['team_ci_hi']:+.3f}]")
PY
