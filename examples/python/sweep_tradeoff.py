#!/usr/bin/env python3
"""A small random-topology sweep from Python, and its trade-off plot (docs/python.md).

Runs examples/sweeps/tradeoff.yaml (24 random platoons of 3–6 vehicles) case by case with
platoon.sweep, collects the records into a pandas DataFrame, and plots each case's mean
triggering ratio against its worst longitudinal tracking error, coloured by policy, to
OUT/tradeoff.png.

    PYTHONPATH=build/release/python python3 examples/python/sweep_tradeoff.py --out out/py-sweep
"""
import argparse
import os
import pathlib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

import platoon  # noqa: E402

SPEC = pathlib.Path(__file__).resolve().parents[1] / "sweeps" / "tradeoff.yaml"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default="out/py-sweep-tradeoff", help="folder for tradeoff.png")
    ap.add_argument("--spec", default=str(SPEC), help="sweep spec (docs/sweeps.md)")
    ap.add_argument("--jobs", type=int, default=None, help="threads (default: the cores)")
    args = ap.parse_args()

    rows = []
    for case in platoon.sweep(args.spec, jobs=args.jobs):
        if case.get("status") == "invalid":
            continue
        rows.append({
            "index": case["index"],
            "policy": case["params"]["trigger.policy"],
            "vehicles": int(case["params"]["vehicles"]),
            "ratio": float(np.mean(case["triggering_ratio_percent"])),
            "error": case["max_long_error"],
            "C1": case["claims"]["C1"]["pass"],
        })
    df = pd.DataFrame(rows)
    print(df.groupby("policy")[["ratio", "error"]].describe().round(3).to_string())

    fig, ax = plt.subplots(figsize=(8, 5))
    for policy, g in df.groupby("policy"):
        ax.scatter(g["ratio"], g["error"], label=policy, s=20 + 6 * g["vehicles"])
    ax.set_xlabel("mean triggering ratio [% of samples]")
    ax.set_ylabel("max longitudinal error after t_settle [m]")
    ax.set_yscale("log")
    ax.set_title(f"Triggering against tracking, {len(df)} random platoons")
    ax.grid(True, alpha=0.3)
    ax.legend(title="policy (size: N)")
    os.makedirs(args.out, exist_ok=True)
    path = os.path.join(args.out, "tradeoff.png")
    fig.savefig(path, dpi=120, bbox_inches="tight")
    print(f"wrote {path}")


if __name__ == "__main__":
    main()
