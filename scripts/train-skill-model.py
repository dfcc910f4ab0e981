#!/usr/bin/python3
"""Trains the observed-skill model (analyzers/models/observed_skill.json).

Reads episode features dumped by the simulator accuracy test on development seeds only:

  SKILLSCOPE_SIM_SEEDS="1 2 ... 200" SKILLSCOPE_SIM_DUMP=/tmp/dev.csv \\
      build/tests/analyzers/analyzers_tests --gtest_filter='SimAccuracy.*'
  /usr/bin/python3 scripts/train-skill-model.py /tmp/dev.csv analyzers/models/observed_skill.json

Each row is an episode that ended in a kick whose truth names a ball skill; the label is
the truth's executed_skill. The model is a random forest (scikit-learn, Debian's
python3-sklearn), written as plain trees: per node the feature, threshold, children and
class shares; analyzers/skill_model.cpp reads it. The seeds are fixed and the forest's
random_state too, so the same dump gives the same model. Prints a cross-validation by
seed (no seed in both its training and test folds) and the confusion matrix.

Docs: docs/analyzers.md ("Observed skill", "The model").
"""
import argparse
import csv
import json
import sys

import numpy as np
from sklearn.ensemble import RandomForestClassifier
from sklearn.metrics import confusion_matrix, f1_score, precision_recall_fscore_support
from sklearn.model_selection import GroupKFold

CLASSES = ["K", "AnotD", "DR", "DM"]
META = ["log", "team", "robot", "start_s", "end_s", "executed", "rules", "model", "confidence"]
MIX = ["t_K", "t_AnotD", "t_DR", "t_DM"]


def load(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        sys.exit(f"{path}: no episodes")
    features = [c for c in rows[0].keys() if c not in META and c not in MIX]
    x = np.array([[float(r[c]) for c in features] for r in rows], dtype=np.float64)
    y = np.array([CLASSES.index(r["executed"]) for r in rows])
    groups = np.array([r["log"] for r in rows])
    rules = np.array([CLASSES.index(r["rules"]) if r["rules"] in CLASSES else -1 for r in rows])
    return features, x, y, groups, rules


def make(args):
    return RandomForestClassifier(
        n_estimators=args.trees, max_depth=args.depth, min_samples_leaf=args.min_leaf,
        class_weight="balanced", random_state=20261222, n_jobs=1)


def report(what, y, pred):
    p, r, f, n = precision_recall_fscore_support(y, pred, labels=range(4), zero_division=0)
    acc = float(np.mean(y == pred))
    print(f"{what}: accuracy {acc:.3f} ({int(np.sum(y == pred))}/{len(y)}), "
          f"macro-F1 {f1_score(y, pred, labels=range(4), average='macro'):.3f}")
    for i, c in enumerate(CLASSES):
        print(f"  {c:6s} n {n[i]:4d} recall {r[i]:.3f} precision {p[i]:.3f} F1 {f[i]:.3f}")
    print("  confusion (rows executed, columns observed K AnotD DR DM):")
    for i, row in enumerate(confusion_matrix(y, pred, labels=range(4))):
        print(f"  {CLASSES[i]:6s} " + " ".join(f"{v:4d}" for v in row))


def tree_json(t):
    tr = t.tree_
    value = []
    for v in tr.value[:, 0, :]:
        s = float(v.sum())
        value.append([round(float(a) / s, 6) if s > 0 else 0.25 for a in v])
    return {
        "feature": [int(f) if l != -1 else -1 for f, l in zip(tr.feature, tr.children_left)],
        "threshold": [float(th) if l != -1 else 0.0 for th, l in zip(tr.threshold, tr.children_left)],
        "left": [int(a) for a in tr.children_left],
        "right": [int(a) for a in tr.children_right],
        "value": value,
    }


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("dump", help="CSV from SKILLSCOPE_SIM_DUMP on development seeds")
    ap.add_argument("out", nargs="?", help="model JSON to write (omit: cross-validate only)")
    ap.add_argument("--seeds", default="", help="the development seeds, recorded in the model")
    ap.add_argument("--trees", type=int, default=60)
    ap.add_argument("--depth", type=int, default=9)
    ap.add_argument("--min-leaf", type=int, default=3)
    ap.add_argument("--folds", type=int, default=5)
    args = ap.parse_args()

    features, x, y, groups, rules = load(args.dump)
    print(f"{len(y)} episodes from {len(set(groups))} logs; features: {', '.join(features)}")
    report("hand rules", y, rules)
    # Features as 32-bit floats, as the trees compare them (and as the C++ does).
    x = x.astype(np.float32)
    pred = np.zeros_like(y)
    for train, test in GroupKFold(n_splits=args.folds).split(x, y, groups):
        pred[test] = make(args).fit(x[train], y[train]).predict(x[test])
    report(f"forest, {args.folds}-fold cross-validation by seed", y, pred)
    if not args.out:
        return
    model = make(args).fit(x, y)
    order = np.argsort(-model.feature_importances_)
    print("feature importance: " +
          ", ".join(f"{features[i]} {model.feature_importances_[i]:.3f}" for i in order))
    checks_x = x[:: max(1, len(x) // 40)][:40]
    checks_p = model.predict_proba(checks_x)
    out = {
        "format": "skillscope-skill-trees/1",
        "kind": "forest",
        "trained_on": {
            "seeds": args.seeds,
            "episodes": int(len(y)),
            "per_class": {c: int(np.sum(y == i)) for i, c in enumerate(CLASSES)},
            "trainer": "scripts/train-skill-model.py, scikit-learn RandomForestClassifier",
            "trees": args.trees, "max_depth": args.depth, "min_samples_leaf": args.min_leaf,
        },
        "features": features,
        "classes": CLASSES,
        "trees": [tree_json(t) for t in model.estimators_],
        "checks": [{"x": [float(v) for v in cx], "p": [round(float(v), 6) for v in cp]}
                   for cx, cp in zip(checks_x, checks_p)],
    }
    with open(args.out, "w") as f:
        json.dump(out, f, separators=(",", ":"))
        f.write("\n")
    print(f"wrote {args.out}: {args.trees} trees, "
          f"{sum(len(t['feature']) for t in out['trees'])} nodes")


if __name__ == "__main__":
    main()
