"""platoon from Python: scenarios, runs, claim checks and sweeps over the C++ core.

The same runs as the ``platoon`` command line, with the same fingerprints (docs/python.md)::

    import platoon
    s = platoon.scenario("linear", trigger__s_sigma=0.2)   # or {"trigger.s_sigma": 0.2}
    r = platoon.run(s)
    r.fingerprint, r.summary["table1"], r.trajectories["p_x"]
    [v for v in platoon.verify(s) if not v["passed"]]
    for case in platoon.sweep("scenarios/sweeps/small.yaml", jobs=2): ...

Bad input raises :class:`InputError` (a ``ValueError``) naming the field and its allowed range,
as the CLI prints it; internal failures raise ``RuntimeError``; a failed claim is data (a
verdict with ``passed`` False), not an exception. C++ runs without the GIL, and Ctrl-C stops it
(``KeyboardInterrupt``), leaving nothing half-written.
"""

from __future__ import annotations

import os
from typing import Any, Dict, Iterator, List, Mapping, Optional, Sequence, Union

import sys

from . import _platoon

# The tables are NumPy arrays: without NumPy in this interpreter, say so now, and which
# interpreter the module was built for, rather than fail inside the first run().
try:
    import numpy as _numpy  # noqa: F401
except ImportError as _error:
    raise ImportError(
        f"platoon needs NumPy, which this interpreter ({sys.executable}, Python "
        f"{sys.version.split()[0]}) cannot import: {_error}. The module was built for "
        f"{_platoon.__built_for__}; run it with that interpreter, or install NumPy for this one "
        f"(Debian: python3-numpy, which scripts/install-deps.sh installs)") from _error

from ._platoon import (
    InputError,
    Scenario,
    claims,
    controllers,
    plants,
    policies,
    scenarios,
    trigger_terms,
)

__all__ = [
    "InputError",
    "Result",
    "Scenario",
    "Verdicts",
    "claims",
    "controllers",
    "plants",
    "policies",
    "run",
    "scenario",
    "scenarios",
    "sweep",
    "sweep_to",
    "falsify",
    "certify",
    "results_frame",
    "trigger_terms",
    "verify",
]
__version__ = "0.1.0"

InputError.__doc__ = (
    "Bad input (scenario field, override, option): a ValueError whose message names the field "
    "and its allowed range; .field is the field alone."
)

_TERMS = _platoon.trigger_terms()


def _scenario_get(self: Scenario, key: str) -> Any:
    """A field by its ``--set`` key path: ``s.get("trigger.s_sigma")``,
    ``s.get("vehicles[1].mass")`` or ``s.get("vehicles.1.mass")``. Raises InputError naming the
    path when there is no such field."""
    node: Any = self.to_dict()
    shown = ""
    for part in key.replace("[", ".").replace("]", "").split("."):
        if isinstance(node, list) and part.isdigit() and int(part) < len(node):
            node = node[int(part)]
        elif isinstance(node, dict) and part in node:
            node = node[part]
        else:
            known = list(node) if isinstance(node, dict) else f"0..{len(node) - 1}" \
                if isinstance(node, list) else "nothing (a value)"
            error = InputError(f"{key}: no field '{part}' under '{shown or '(top)'}' "
                               f"(known: {known})")
            error.field = key
            raise error
        shown = f"{shown}.{part}" if shown else part
    return node


Scenario.get = _scenario_get


def scenario(name_or_path: Union[str, os.PathLike] = "linear",
             overrides: Optional[Mapping[str, Any]] = None, **kw: Any) -> Scenario:
    """A built-in scenario (``platoon.scenarios()``) or a YAML file, with overrides applied.

    Overrides use the key paths of ``--set`` (docs/scenario-format.md), given as a dict
    ``{"trigger.s_sigma": 0.2}`` or as keywords with ``__`` for the dots
    (``trigger__s_sigma=0.2``). Raises InputError naming the field for any bad value.
    """
    return _platoon.scenario(os.fspath(name_or_path), overrides, **kw)


class Result:
    """One run: what ``platoon run`` writes, as Python objects.

    summary       dict, the content of summary.json
    fingerprint   str, the run fingerprint (hex, as the CLI prints it)
    diverged      bool; divergence: the message, or None
    trajectories  dict of 1-D NumPy arrays, trajectories.csv's columns (record=True)
    events        dict of 1-D arrays, events.csv's columns; term/next_term as str arrays
    formation     dict of 1-D arrays, formation.csv's columns
    arrays        the three tables as structured arrays (the columns are views into them;
                  events' term columns there are codes into platoon.trigger_terms())
    realtime      dict (realtime.json) for a paced run, else None
    """

    def __init__(self, raw: Dict[str, Any]):
        self.summary: Dict[str, Any] = raw["summary"]
        self.fingerprint: str = raw["fingerprint"]
        self.diverged: bool = raw["diverged"]
        self.divergence: Optional[str] = raw["divergence"]
        self.wall_seconds: float = raw["wall_seconds"]
        self.realtime: Optional[Dict[str, Any]] = raw["realtime"]
        # Each table is one structured NumPy array (the C++ rows, not copied); its columns
        # are views into it.
        self.arrays: Dict[str, Any] = {}
        for table in ("trajectories", "events", "formation"):
            if table in raw:
                self.arrays[table] = raw[table].pop("_table")
        self.trajectories: Optional[Dict[str, Any]] = raw.get("trajectories")
        self.formation: Optional[Dict[str, Any]] = raw.get("formation")
        self.events: Optional[Dict[str, Any]] = None
        if "events" in raw:
            import numpy as np

            # An object array of the shared names: 8 bytes per event, not a copy of the text.
            names = np.array(_TERMS, dtype=object)
            self.events = dict(raw["events"])
            for column in ("term", "next_term"):
                self.events[column] = names[self.events[column]]

    def to_pandas(self, table: str = "trajectories"):
        """One table (trajectories, events or formation) as a pandas DataFrame."""
        if table not in ("trajectories", "events", "formation"):
            raise ValueError(f"table: must be trajectories, events or formation, got {table!r}")
        columns = getattr(self, table)
        if columns is None:
            raise ValueError("table: this run was not recorded (run with record=True)")
        import pandas as pd

        return pd.DataFrame(columns)

    def table1(self):
        """The paper's Table 1 as a pandas DataFrame, one row per vehicle (index "AV1", ...):
        N_trigger, N_total, the triggering ratio N_trigger/N_total [%] and the paper's "Ratio"
        column, which is the reduction 100 − ratio [%] (docs/model.md errata 2)."""
        import pandas as pd

        rows = self.summary["vehicles"]
        return pd.DataFrame(
            {"N_trigger": [v["triggers"] for v in rows],
             "N_total": [self.summary["N_total"]] * len(rows),
             "triggering_ratio_percent": [v["triggering_ratio_percent"] for v in rows],
             "reduction_percent": [v["reduction_percent"] for v in rows]},
            index=pd.Index([v["vehicle"] for v in rows], name="vehicle"))

    def __repr__(self) -> str:
        status = "diverged" if self.diverged else "ok"
        return (f"<platoon.Result {self.summary['scenario']} ({self.summary['policy']}): "
                f"fingerprint {self.fingerprint}, {status}>")


class _ProgressLine:
    """The CLI's progress line on stderr: silent for the first 2 s of wall time, then one line
    per 10 % of the run (rewritten in place on a terminal). Written in Python, not the CLI's
    C++ ProgressLine, because it must go to sys.stderr: a notebook shows that, not fd 2."""

    def __init__(self, label: str):
        import sys
        import time

        self._label, self._sys, self._time = label, sys, time
        self._start, self._decile, self._shown = time.monotonic(), -1, False

    def __call__(self, t: float, duration: float) -> None:
        wall = self._time.monotonic() - self._start
        decile = int(10 * t / duration)
        if wall < 2.0 or decile == self._decile:
            return
        self._decile = decile
        tty = self._sys.stderr.isatty()
        self._shown = self._shown or tty
        self._sys.stderr.write(f"{chr(13) if tty else ''}[platoon] {self._label}: t = {t:.0f} / "
                               f"{duration:.0f} s ({100 * t / duration:.0f}%), {wall:.1f} s wall"
                               f"{'' if tty else chr(10)}")
        self._sys.stderr.flush()

    def close(self) -> None:
        if self._shown:
            self._sys.stderr.write("\n")


def _as_scenario(s: Any) -> Scenario:
    """A Scenario, or a built-in name / YAML file loaded as one."""
    if isinstance(s, Scenario):
        return s
    if isinstance(s, (str, os.PathLike)):
        return scenario(s)
    error = InputError(f"scenario: expected a platoon.Scenario, a built-in name or a YAML file, "
                       f"got {type(s).__name__}")
    error.field = "scenario"
    raise error


def _progress_of(progress: Any, label: str) -> Any:
    if progress is True:
        return _ProgressLine(label)
    return None if progress is False else progress


def run(scenario: Union[Scenario, str, os.PathLike], record: bool = True,
        realtime: Union[None, float, Mapping[str, Any]] = None,
        progress: Any = None) -> Result:
    """Runs the scenario (a Scenario, or a name or file loaded as one), as ``platoon run``
    does (the same fingerprint and summary).

    record    keep the trajectories, events and formation tables as NumPy arrays
              (False: the summary and fingerprint only, the fastest)
    realtime  None (as fast as possible), a speed factor (1.0 = real time), or a dict with
              speed, rt_priority (SCHED_FIFO 1..99), mlock, cpu, spin_us, as the CLI's
              --realtime, --rt-priority, --mlock, --cpu, --spin-us
    progress  None; True: the CLI's progress line on stderr (runs over 2 s of wall time); or a
              callable(t, duration), called about once per simulated second
    """
    scenario = _as_scenario(scenario)
    p = _progress_of(progress, scenario.name)
    try:
        return Result(_platoon.run(scenario, bool(record), realtime, p))
    finally:
        if isinstance(p, _ProgressLine):
            p.close()


class Verdicts(list):
    """The verdicts of ``verify``: a list of dicts (claim, quantity, vehicle, axis, measured,
    bound, margin, passed, asserted, time, detail), with the run's ``fingerprint`` and
    ``all_asserted_pass``."""

    fingerprint: str
    all_asserted_pass: bool

    def failed(self) -> List[Dict[str, Any]]:
        """The asserted verdicts that failed."""
        return [v for v in self if v["asserted"] and not v["passed"]]

    def to_pandas(self):
        """The verdicts as a pandas DataFrame, one row each; ``vehicle`` is an integer column
        (pandas' nullable Int64: <NA> for a verdict about the whole platoon), ``axis`` "x", "y"
        or None."""
        import pandas as pd

        columns = ["claim", "quantity", "vehicle", "axis", "measured", "bound", "margin",
                   "passed", "asserted", "kind", "certified_value", "time", "detail"]
        frame = pd.DataFrame([{c: v.get(c) for c in columns} for v in self], columns=columns)
        frame["vehicle"] = frame["vehicle"].astype("Int64")
        for c in ("measured", "bound", "margin", "certified_value", "time"):
            frame[c] = frame[c].astype("float64")
        return frame


def verify(scenario: Union[Scenario, str, os.PathLike], policy: Optional[str] = None, also: Sequence[str] = (),
           omegas: Sequence[float] = (), progress: Any = None, certify: bool = False,
           certify_step: float = 0.02) -> Verdicts:
    """Runs the scenario and checks every claim that applies (docs/claims.md), as
    ``platoon verify``. ``policy`` overrides trigger.policy; ``also`` adds claims that are off
    by default (e.g. "C3-trend", "C7-frequency"); ``omegas`` are C7-frequency's frequencies;
    ``progress`` as for ``run`` (the main run's). ``certify`` as ``verify --certify`` (with
    ``--certify-step``): bounds and C6 carry certified values (``certified_value``, ``kind``
    "certified") where the loop is linear (docs/certification.md)."""
    scenario = _as_scenario(scenario)
    if certify and not (0 < certify_step <= 1):
        raise ValueError(f"certify_step: must be in (0, 1] s, got {certify_step}")
    p = _progress_of(progress, scenario.name + " verify")
    try:
        raw = _platoon.verify(scenario, policy or "", list(also), list(omegas),
                              certify_step if certify else 0.0, p)
    finally:
        if isinstance(p, _ProgressLine):
            p.close()
    out = Verdicts(raw["verdicts"])
    out.fingerprint = raw["fingerprint"]
    out.all_asserted_pass = raw["all_asserted_pass"]
    return out


SweepSpec = Union[str, os.PathLike, Mapping[str, Any]]


def sweep(spec: SweepSpec, jobs: Optional[int] = None) -> Iterator[Dict[str, Any]]:
    """The cases of a sweep (docs/sweeps.md), one dict per case in index order, each the same
    record as the CLI's results.jsonl line. ``spec``: a spec file, YAML text or a dict. ``jobs``
    threads (default: the core count) run ahead of the loop; breaking out stops them."""
    return _platoon.sweep(spec, jobs)


def sweep_to(dir: Union[str, os.PathLike], spec: SweepSpec, jobs: Optional[int] = None,
             resume: bool = False, progress: bool = False) -> Dict[str, Any]:
    """Runs a sweep into ``dir`` exactly as ``platoon sweep SPEC --out DIR`` (results.jsonl,
    summary.json, failing-case-K.yaml, ...). Returns cases, done_before, failed, summary_text
    and summary (summary.json). Interrupted, it raises KeyboardInterrupt and the folder resumes
    with ``resume=True``."""
    out = _platoon.sweep_to(os.fspath(dir), spec, jobs, resume, progress)
    import json

    with open(os.path.join(os.fspath(dir), "summary.json"), encoding="utf-8") as f:
        out["summary"] = json.load(f)
    return out


def results_frame(cases: Union[str, os.PathLike, Iterator[Dict[str, Any]], Sequence[Dict[str, Any]]]):
    """A sweep's cases as a pandas DataFrame, one row per case (index: the case index): from a
    sweep folder (its results.jsonl), or the records ``sweep()`` yields. Columns: status, seed,
    fingerprint, each varied parameter by its key (``trigger.s_sigma``, ``vehicles``, ...),
    ``triggering_ratio_percent`` (the mean over the vehicles), ``max_long_error``,
    ``min_inter_event_time``, ``events``, and per claim ``pass.<id>`` (True/False, <NA> where
    the claim asserted nothing on that case) and ``margin.<id>`` (its worst margin)."""
    import pandas as pd

    if isinstance(cases, (str, os.PathLike)):
        import json

        path = os.path.join(os.fspath(cases), "results.jsonl")
        with open(path, encoding="utf-8") as f:
            cases = [json.loads(line) for line in f if line.strip()]
    rows = []
    for c in cases:
        row: Dict[str, Any] = {"index": c["index"], "status": c.get("status"),
                               "seed": c.get("seed"), "fingerprint": c.get("fingerprint")}
        row.update(c.get("params", {}))
        ratios = [x for x in c.get("triggering_ratio_percent") or [] if x is not None]
        row["triggering_ratio_percent"] = sum(ratios) / len(ratios) if ratios else None
        for key in ("max_long_error", "min_inter_event_time", "events"):
            row[key] = c.get(key)
        for claim, verdict in (c.get("claims") or {}).items():
            asserted = verdict.get("asserted", 0) > 0
            row[f"pass.{claim}"] = verdict.get("pass") if asserted else None
            row[f"margin.{claim}"] = verdict.get("worst_margin") if asserted else None
        rows.append(row)
    frame = pd.DataFrame(rows)
    if frame.empty:
        return frame
    for column in frame.columns:
        if column.startswith("pass."):
            frame[column] = frame[column].astype("boolean")
        elif column.startswith("margin.") or column in ("triggering_ratio_percent",
                                                         "max_long_error", "min_inter_event_time"):
            frame[column] = frame[column].astype("float64")
    return frame.set_index("index")


def certify(spec: SweepSpec) -> Dict[str, Any]:
    """Certified bounds on a switched linear system's outputs, for every input in its box and
    every instant, rounding accounted for: what ``platoon certify SPEC --json FILE`` writes
    (docs/certification.md). ``spec``: a certification spec file, YAML text or a dict. Returns
    name, method, states, inputs, duration, steps, step and bounds: per bound its name, lo, hi,
    verdict ("certified", "falsified", "inconclusive", "not certifiable"), kind, certified_lo /
    certified_hi and their steps' times, attained_lo / attained_hi (reached by some input) and
    their times, margin and attained_margin."""
    return _platoon.certify(spec)


def falsify(spec: SweepSpec, dir: Union[str, os.PathLike], jobs: Optional[int] = None,
            resume: bool = False, progress: bool = False) -> Dict[str, Any]:
    """Searches the inputs a falsification spec leaves free for the one that minimises its
    claim's margin, exactly as ``platoon falsify SPEC --out DIR`` (docs/falsify.md): history.jsonl,
    history.csv, worst.yaml, result.json in ``dir``. ``spec``: a spec file, YAML text or a dict.
    Returns the worst evaluation: margin (negative: falsified), falsified, status, what, vehicle,
    time, x (each free coordinate's value by name), evaluations, reused, summary_text, and
    history (history.csv's rows as dicts). The search and its answer do not depend on ``jobs``.
    Interrupted, it raises KeyboardInterrupt and the folder resumes with ``resume=True``."""
    out = _platoon.falsify(spec, os.fspath(dir), jobs, resume, progress)
    import csv

    with open(os.path.join(os.fspath(dir), "history.csv"), encoding="utf-8", newline="") as f:
        out["history"] = list(csv.DictReader(f))
    return out
