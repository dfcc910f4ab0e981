#!/usr/bin/env bash
# Ground truth for `skillscope compare` (docs/compare.md, "Checked against simulated
# matches"): for each opponent team play (blue: the defaults, or a config setting
# sim.match.blue_play) and each variant B, simulated matches where yellow plays the baseline
# A (the defaults) and, on the same seeds, B give the true difference B - A in the share of
# yellow's possessions it keeps and in its pass success per kick, with a standard error
# (bootstrap over the seeds, paired). Then `compare --rollouts` runs on the A matches only
# (yellow's carriers) with the opponent's play handed to the rollouts (`--config OPP`: the
# play that played, an "oracle" fit; PLAY=PART.pbtxt hands a fitted part instead) and its
# estimates are printed beside the truth, with whether each verdict is right.
#
#   scripts/compare-truth.sh
#   env: BIN (build/app/skillscope), OUT (build/compare-truth), DURATION (180 s),
#        SEEDS ("1 ... 30"), OPPONENTS, VARIANTS (files; see compare-truth-matches.sh),
#        ROLLOUTS (20), MAX_SPANS (100: possessions per pair), JOBS (2), PLAY (none),
#        ESTIMATE_SEEDS (SEEDS: the A matches compare runs on; the truth uses all SEEDS),
#        STRICT (unset; 1: exit 1 unless every pair whose truth is beyond 2 standard errors
#        gets the right sign and no verdict is confidently wrong)
set -euo pipefail
cd "$(dirname "$0")/.."
export BIN=${BIN:-build/app/skillscope}
export OUT=${OUT:-build/compare-truth}
export DURATION=${DURATION:-180}
export SEEDS=${SEEDS:-$(seq -s ' ' 1 30)}
export OPPONENTS=${OPPONENTS:-"default scripts/truth/opponents/press_early.pbtxt scripts/truth/opponents/sit_back.pbtxt"}
export VARIANTS=${VARIANTS:-"docs/variants/kick_only.pbtxt docs/variants/dr_forward_circle.pbtxt scripts/truth/variants/delta_high.pbtxt scripts/truth/variants/careful_passes.pbtxt"}
ROLLOUTS=${ROLLOUTS:-20}
MAX_SPANS=${MAX_SPANS:-100}
JOBS=${JOBS:-2}
PLAY=${PLAY:-}
name() { [ "$1" = default ] && echo default || basename "$1" .pbtxt; }

JOBS=$JOBS scripts/compare-truth-matches.sh

for o in $OPPONENTS; do
  dir="$OUT/$(name "$o")"
  res="$dir/compare.json"
  [ -s "$res" ] && continue
  logs=()
  for s in ${ESTIMATE_SEEDS:-$SEEDS}; do logs+=("$dir/default_s$s.log"); done
  args=(compare "${logs[@]}" --variant default)
  for v in $VARIANTS; do args+=(--variant "$v"); done
  args+=(--team yellow --rollouts "$ROLLOUTS" --max-spans "$MAX_SPANS" --jobs "$JOBS" --format json)
  [ "$o" != default ] && args+=(--config "$o")
  [ -n "$PLAY" ] && args+=(--play "$PLAY")
  "$BIN" "${args[@]}" >"$res.part"
  mv "$res.part" "$res"
done

python3 - <<'PY'
import json, os, random

out, seeds = os.environ["OUT"], os.environ["SEEDS"].split()
opponents, variants = os.environ["OPPONENTS"].split(), os.environ["VARIANTS"].split()
name = lambda f: "default" if f == "default" else os.path.basename(f)[: -len(".pbtxt")]
LOST = ("intercepted", "out_touch_line", "out_goal_line", "own_goal")

def counts(path):
    # Yellow's possessions as the estimand counts them: each of its kicks and each steal
    # from it; kept unless intercepted, out, an own goal, or a steal.
    t = json.load(open(path))
    kicks = [k for k in t["kicks"] if k["kicker"]["team"] == "yellow"]
    steals = sum(1 for x in t["steals"] if x["from"] == "yellow")
    lost = sum(1 for k in kicks if k["outcome"] in LOST) + steals
    completed = sum(1 for k in kicks if k["outcome"] == "completed")
    return dict(units=len(kicks) + steals, kept=len(kicks) + steals - lost,
                kicks=len(kicks), completed=completed)

def rates(rows):
    u = sum(r["units"] for r in rows); k = sum(r["kicks"] for r in rows)
    return (sum(r["kept"] for r in rows) / max(u, 1), sum(r["completed"] for r in rows) / max(k, 1))

def truth(o, v):
    a = [counts(f"{out}/{o}/default_s{s}.truth.json") for s in seeds]
    b = [counts(f"{out}/{o}/{v}_s{s}.truth.json") for s in seeds]
    ka, pa = rates(a); kb, pb = rates(b)
    rng = random.Random(1)
    boot = []
    for _ in range(2000):
        idx = [rng.randrange(len(seeds)) for _ in seeds]
        ka_, pa_ = rates([a[i] for i in idx]); kb_, pb_ = rates([b[i] for i in idx])
        boot.append((kb_ - ka_, pb_ - pa_))
    def se(j):
        m = sum(x[j] for x in boot) / len(boot)
        return (sum((x[j] - m) ** 2 for x in boot) / (len(boot) - 1)) ** 0.5
    return dict(kept=kb - ka, kept_se=se(0), pass_=pb - pa, pass_se=se(1), ka=ka, kb=kb,
                units_a=sum(r["units"] for r in a), units_b=sum(r["units"] for r in b))

def verdict(t, se, lo, hi):
    if lo is None or hi is None:
        return "no estimate"
    z = abs(t) / se if se > 0 else float("inf")
    holds_zero = lo <= 0 <= hi
    if holds_zero:
        return "right (cannot tell)" if z <= 2 else "undecided (truth beyond 2 SE)"
    same = (lo > 0) == (t > 0)
    if z > 1 and same:
        return "right"
    if z <= 1:
        return "WRONG (confident where the truth is within 1 SE)"
    return "WRONG (confident, sign)" if not same else "right"

print(f"seeds {seeds[0]}..{seeds[-1]} ({len(seeds)}) x {os.environ['DURATION']} s per side; "
      "yellow plays A (defaults) or B, blue the opponent's play")
print("| opponent | B | true kept B - A (SE) | estimate per team possession [95%] | truth inside | "
      "per divergent possession [95%] | true pass B - A (SE) | est. pass [95%] | divergent share | "
      "possessions rolled out / divergent | timeouts | verdict |")
print("|---|---|---|---|---|---|---|---|---|---|---|---|")
tally = dict(n=0, inside=0, wrong=0, missed=0)
for o in map(name, opponents):
    c = json.load(open(f"{out}/{o}/compare.json"))
    est = {r["pair"].split(" vs ")[1]: r for r in c["rollout_estimate"]["rows"]}
    for v in map(name, variants):
        t = truth(o, v)
        e = next((r for p, r in est.items() if name(p) == v or p.endswith(v + ".pbtxt")), None)
        f = lambda x: "n/a" if x is None else f"{x:+.3f}"
        lo, hi = (e["team_ci_lo"], e["team_ci_hi"]) if e else (None, None)
        inside = lo is not None and lo <= t["kept"] <= hi
        vd = verdict(t["kept"], t["kept_se"], lo, hi)
        tally["n"] += 1; tally["inside"] += inside; tally["wrong"] += vd.startswith("WRONG")
        tally["missed"] += vd.startswith("undecided") or vd == "no estimate"
        print(f"| {o} | {v} | {t['kept']:+.3f} ({t['kept_se']:.3f}) | "
              f"{f(e and e['per_team_possession'])} [{f(lo)}, {f(hi)}] | {'yes' if inside else 'no'} | "
              f"{f(e and e['kept_difference'])} [{f(e and e['ci_lo'])}, {f(e and e['ci_hi'])}] | "
              f"{t['pass_']:+.3f} ({t['pass_se']:.3f}) | "
              f"{f(e and e['pass_difference'])} [{f(e and e['pass_ci_lo'])}, {f(e and e['pass_ci_hi'])}] | "
              f"{(e or {}).get('divergent_share') or 0:.3f} | "
              f"{(e or {}).get('rolled_out')} / {(e or {}).get('divergent_possessions')} | "
              f"{(e or {}).get('timeout_share') or 0:.2f} | {vd} |")
print(f"\ntruth inside the interval: {tally['inside']} of {tally['n']}; confident wrong verdicts: "
      f"{tally['wrong']}; truth beyond 2 SE left undecided: {tally['missed']}")
if os.environ.get("STRICT") == "1" and (tally["wrong"] or tally["missed"]):
    raise SystemExit(1)
PY
