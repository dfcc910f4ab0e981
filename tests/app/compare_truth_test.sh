#!/usr/bin/env bash
# compare's verdict against the ground truth on a small case whose truth is large
# (docs/compare.md, "Checked against simulated matches"): yellow on the defaults or on
# weak_kicks (kicks capped at 2 m/s) against the default opponent, 3 seeds x 60 s per side;
# compare --rollouts on the A matches must give the truth's sign with an interval that
# excludes zero (STRICT=1), and the truth must be beyond 2 standard errors.
#   tests/app/compare_truth_test.sh BIN OUT
set -euo pipefail
cd "$(dirname "$0")/../.."
BIN=$1
OUT=$2
rm -rf "$OUT"
table=$(BIN="$BIN" OUT="$OUT" DURATION=60 SEEDS="1 2 3" OPPONENTS=default \
  VARIANTS=scripts/truth/variants/weak_kicks.pbtxt ROLLOUTS=6 MAX_SPANS=30 JOBS=2 STRICT=1 \
  scripts/compare-truth.sh)
echo "$table"
echo "$table" | grep -q "| default | weak_kicks |.*| right |"
