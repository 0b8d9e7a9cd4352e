"""What notebook users get beside the raw results (issue 27, docs/python.md): Table 1, verdicts
and a sweep's cases as pandas DataFrames, Figs. 2-3 from Python, the scenario list as the CLI
prints it, and a clear error at import when NumPy is missing. Each checked against the CLI's
own numbers, not against itself."""

import json
import os
import pathlib
import subprocess
import sys

import pandas as pd
import pytest

import platoon
import platoon.plot

BINARY = os.environ.get("PLATOON_BINARY", "platoon")


def short(duration, name="linear"):
    return platoon.scenario(name, duration=duration, metrics__t_settle=duration / 2)


def test_scenarios_lists_what_the_cli_lists():
    names = platoon.scenarios()
    cli = subprocess.run([BINARY, "scenarios"], capture_output=True, text=True, check=True).stdout
    assert names == [line.split()[0] for line in cli.splitlines() if line.strip()]
    assert "cacc-string-N" in names
    assert platoon.scenario("cacc-string-3").vehicles == 3


def test_table1_is_the_summary_as_a_frame(tmp_path):
    s = short(4)
    r = platoon.run(s)
    t = r.table1()
    assert list(t.index) == ["AV1", "AV2", "AV3", "AV4"]
    out = tmp_path / "cli"
    subprocess.run([BINARY, "run", "linear", "--set", "duration=4", "--set", "metrics.t_settle=2",
                    "--out", str(out), "-q"], check=True, capture_output=True)
    cli = json.loads((out / "summary.json").read_text())
    for v in cli["vehicles"]:
        row = t.loc[v["vehicle"]]
        assert row["N_trigger"] == v["triggers"]
        assert row["N_total"] == cli["N_total"]
        assert row["triggering_ratio_percent"] == v["triggering_ratio_percent"]
        assert row["reduction_percent"] == pytest.approx(100 - v["triggering_ratio_percent"])


def test_verdicts_frame_keeps_vehicles_as_integers():
    v = platoon.verify(short(4))
    f = v.to_pandas()
    assert len(f) == len(v)
    assert str(f["vehicle"].dtype) == "Int64"
    assert f["vehicle"].isna().sum() == sum(1 for x in v if x["vehicle"] is None) > 0
    assert set(f["vehicle"].dropna()) == {1, 2, 3, 4}
    assert list(f.loc[~f["passed"] & f["asserted"], "claim"]) == [x["claim"] for x in v.failed()]


def test_results_frame_from_a_folder_equals_the_iterator(tmp_path):
    spec = {"name": "nb", "cases": 6, "seed": 3, "vehicles": {"count": [2, 4]},
            "vary": {"duration": {"values": [2]}, "metrics.t_settle": {"values": [1]},
                     "trigger.policy": {"values": ["self", "periodic"]}}}
    platoon.sweep_to(tmp_path / "sw", spec, jobs=1)
    from_dir = platoon.results_frame(tmp_path / "sw")
    from_iter = platoon.results_frame(platoon.sweep(spec, jobs=1))
    pd.testing.assert_frame_equal(from_dir, from_iter)
    assert list(from_dir.index) == list(range(6))
    lines = [json.loads(x) for x in (tmp_path / "sw" / "results.jsonl").read_text().splitlines()]
    for line in lines:
        row = from_dir.loc[line["index"]]
        assert row["trigger.policy"] == line["params"]["trigger.policy"]
        assert row["vehicles"] == line["params"]["vehicles"]
        ratios = line["triggering_ratio_percent"]
        assert row["triggering_ratio_percent"] == pytest.approx(sum(ratios) / len(ratios))
        for claim, c in line["claims"].items():
            if c["asserted"] > 0:
                assert bool(row[f"pass.{claim}"]) == c["pass"]
            else:
                assert pd.isna(row[f"pass.{claim}"])
    assert str(from_dir["pass.C1"].dtype) == "boolean"


def test_figures_from_python(tmp_path):
    import matplotlib

    matplotlib.use("Agg")
    r = platoon.run(short(3))
    assert platoon.plot.min_distance(r) == 5.0
    f2 = platoon.plot.fig2(r)
    assert len(f2.axes) == 4
    # The distance panel shows the minimum distance inside the frame (from 0).
    assert f2.axes[3].get_ylim()[0] == 0.0
    assert any(line.get_label() == "min distance (5 m)" for line in f2.axes[3].get_lines())
    f3 = platoon.plot.fig3(r)
    assert len(f3.axes) == 4 and all(ax.get_yscale() == "log" for ax in f3.axes)
    for ax, v in zip(f3.axes, r.summary["vehicles"]):
        assert any(t.get_text().startswith("min ") for t in ax.get_legend().get_texts()), v
    f2.savefig(tmp_path / "fig2.png")
    f3.savefig(tmp_path / "fig3.png")
    assert (tmp_path / "fig3.png").stat().st_size > 10000
    with pytest.raises(ValueError, match="record=True"):
        platoon.plot.fig3(platoon.run(short(1), record=False))


def test_import_without_numpy_names_the_interpreter(tmp_path):
    # A NumPy that cannot be imported, ahead of the real one on the path.
    (tmp_path / "numpy").mkdir()
    (tmp_path / "numpy" / "__init__.py").write_text("raise ImportError('no NumPy here')\n")
    env = dict(os.environ, PYTHONPATH=os.pathsep.join([str(tmp_path), os.environ.get("PYTHONPATH", "")]))
    p = subprocess.run([sys.executable, "-c", "import platoon"], capture_output=True, text=True, env=env)
    assert p.returncode != 0
    assert "platoon needs NumPy" in p.stderr and sys.executable in p.stderr
    assert "The module was built for" in p.stderr and "python3-numpy" in p.stderr
