"""The figures of ``platoon run --plot`` from Python, with matplotlib (docs/python.md):

    import platoon, platoon.plot
    r = platoon.run("linear")
    platoon.plot.fig2(r).savefig("fig2.png"); platoon.plot.fig3(r).savefig("fig3.png")

Each function takes a :class:`platoon.Result` recorded with ``record=True`` and returns a
matplotlib Figure (nothing is shown or saved). A vehicle has the same colour in every figure.
"""

from __future__ import annotations

import re
from typing import Any, Optional


def _pyplot():
    import matplotlib.pyplot as plt

    return plt


def _colour(i: int) -> str:
    return f"C{(i - 1) % 10}"


def _formation(result: Any):
    if result.formation is None:
        raise ValueError("result: this run was not recorded (run with record=True)")
    return result.formation


def _vehicles(result: Any) -> int:
    return len(result.summary["vehicles"])


def fig2(result: Any):
    """Fig. 2: (a) positions and longitudinal errors, (b) lateral positions, (c) the distance
    of each vehicle to the one ahead with ``metrics.min_distance``; the error axis is as large
    as the run's largest error."""
    f, n = _formation(result), _vehicles(result)
    plt = _pyplot()
    fig, axes = plt.subplots(4, 1, figsize=(10, 13), sharex=True)
    title = f"{result.summary['scenario']} ({result.summary['policy']})"
    axes[0].plot(f["t"], f["r_x"], "k--", label="reference $r_x$")
    axes[2].plot(f["t"], f["r_y"], "k--", label="reference lane $r_y$")
    for i in range(1, n + 1):
        c = _colour(i)
        axes[0].plot(f["t"], f[f"p_x_{i}"], color=c, label=f"AV{i}")
        axes[1].plot(f["t"], f[f"e_long_{i}"], color=c,
                     label="AV1 − reference" if i == 1 else f"AV{i} spacing error")
        axes[2].plot(f["t"], f[f"p_y_{i}"], color=c, label=f"AV{i}")
        if i > 1:
            axes[3].plot(f["t"], f[f"dist_{i}"], color=c, label=f"AV{i - 1}–AV{i}")
    d = min_distance(result)
    if d is not None:
        axes[3].axhline(d, color="red", linestyle="--", linewidth=2, label=f"min distance ({d:g} m)")
    axes[3].set_ylim(bottom=0)
    for ax, label in zip(axes, ("position $p_x$ [m]", "longitudinal error [m]",
                                "lateral position $p_y$ [m]", "distance to the vehicle ahead [m]")):
        ax.set_ylabel(label)
        ax.grid(True, alpha=0.3)
        ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1), fontsize=8)
    axes[-1].set_xlabel("time t [s]")
    fig.suptitle(f"Fig. 2 — {title}")
    fig.tight_layout()
    return fig


def fig3(result: Any):
    """Fig. 3: each vehicle's inter-event intervals (log scale) in its own panel, its shortest
    interval circled."""
    ev, n = result.events, _vehicles(result)
    if ev is None:
        raise ValueError("result: this run was not recorded (run with record=True)")
    import numpy as np

    plt = _pyplot()
    fig, axes = plt.subplots(n, 1, figsize=(10, max(4, 2.2 * n)), sharex=True, squeeze=False)
    for i in range(1, n + 1):
        ax = axes[i - 1][0]
        mine = (ev["vehicle"] == i) & np.isfinite(ev["interval"])
        ax.scatter(ev["t"][mine], ev["interval"][mine], s=2, color=_colour(i), label=f"AV{i}")
        v = result.summary["vehicles"][i - 1]
        if v.get("interval_min") and v.get("interval_min_at") is not None:
            ax.scatter([v["interval_min_at"]], [v["interval_min"]], s=120, facecolors="none",
                       edgecolors="black", linewidths=1.5,
                       label=f"min {v['interval_min'] * 1e3:.3g} ms at {v['interval_min_at']:.3g} s")
        ax.set_yscale("log")
        ax.set_ylabel("interval [s]")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1), fontsize=8)
    axes[-1][0].set_xlabel("time t [s]")
    fig.suptitle(f"Fig. 3 Inter-event intervals — {result.summary['scenario']} "
                 f"({result.summary['policy']})")
    fig.tight_layout()
    return fig


def min_distance(result: Any) -> Optional[float]:
    """The run's ``metrics.min_distance`` (from the effective scenario in its summary)."""
    text = result.summary.get("scenario_yaml", "")
    block = re.search(r"^metrics:\n((?:[ \t]+.*\n?)*)", text, re.MULTILINE)
    m = re.search(r"^\s+min_distance:\s*([-+0-9.eE]+)\s*$", block.group(1), re.MULTILINE) if block else None
    return float(m.group(1)) if m else None
