#!/usr/bin/env python3
"""The paper's Table 1 and Fig. 3 from Python (docs/python.md, docs/reproduction.md).

Runs `linear` (policy self) with the trajectories recorded, prints Table 1 — triggers per
vehicle, N_trigger/N_total and the paper's "Ratio" column, which is the reduction (model.md
errata 2) — and draws Fig. 3, the inter-event intervals on a log scale, to OUT/fig3.png.

    PYTHONPATH=build/release/python python3 examples/python/table1_fig3.py --out out/py-fig3
"""
import argparse
import os

import matplotlib

matplotlib.use("Agg")  # files only: runs headless (CI)
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import platoon  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default="out/py-table1-fig3", help="folder for fig3.png")
    ap.add_argument("--scenario", default="linear", help="built-in name or YAML file")
    ap.add_argument("--duration", type=float, default=None, help="override the duration [s]")
    args = ap.parse_args()

    s = platoon.scenario(args.scenario)
    if args.duration is not None:
        s.set("duration", args.duration)
    r = platoon.run(s)
    n_total = r.summary["N_total"]
    print(f"Table 1 — {s.name}, policy {s.policy}, N_total = {n_total} (fingerprint "
          f"{r.fingerprint})")
    print(f"{'vehicle':<8} {'N_trigger':>10} {'N_trigger/N_total':>18} {'reduction (paper Ratio)':>24}")
    for v in r.summary["vehicles"]:
        print(f"{v['vehicle']:<8} {v['triggers']:>10} {v['triggering_ratio_percent']:>17.2f}% "
              f"{v['reduction_percent']:>23.2f}%")

    ev = r.events
    fig, ax = plt.subplots(figsize=(10, 5))
    for i in range(1, s.vehicles + 1):
        mine = (ev["vehicle"] == i) & np.isfinite(ev["interval"])
        ax.scatter(ev["t"][mine], ev["interval"][mine], s=1, label=f"AV{i}")
    ax.set_yscale("log")
    ax.set_xlabel("time t [s]")
    ax.set_ylabel("inter-event interval $t_{k+1} - t_k$ [s]")
    ax.set_title(f"Fig. 3 Inter-event intervals — {s.name} ({s.policy})")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(markerscale=8)
    os.makedirs(args.out, exist_ok=True)
    path = os.path.join(args.out, "fig3.png")
    fig.savefig(path, dpi=120, bbox_inches="tight")
    print(f"wrote {path}")


if __name__ == "__main__":
    main()
