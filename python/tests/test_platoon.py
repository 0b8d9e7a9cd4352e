"""The Python module against the CLI (docs/python.md): the same runs, fingerprints, tables,
verdicts, sweep records and error messages; Ctrl-C; the GIL released.

Run by ctest (python_tests) with PYTHONPATH at the build tree's python/ folder, PLATOON_BINARY
the CLI and PLATOON_SOURCE_DIR the repository.
"""

import csv
import json
import os
import pathlib
import pickle
import signal
import subprocess
import threading
import time

import numpy as np
import pytest

import platoon

BINARY = os.environ.get("PLATOON_BINARY", "platoon")
SOURCE = pathlib.Path(os.environ.get("PLATOON_SOURCE_DIR", pathlib.Path(__file__).parents[2]))


def short(duration, name="linear"):
    """`name` cut to `duration` seconds (t_settle, which must be less, at half of it)."""
    return platoon.scenario(name, duration=duration, metrics__t_settle=duration / 2)


def cli(*args, check=True):
    p = subprocess.run([BINARY, *args], capture_output=True, text=True)
    if check and p.returncode != 0:
        raise AssertionError(f"{args}: exit {p.returncode}\n{p.stderr}")
    return p


def cli_run(tmp_path, name, *sets):
    out = tmp_path / ("cli-" + name)
    args = ["run", name, "--out", str(out), "-q"]
    for s in sets:
        args += ["--set", s]
    cli(*args)
    return out


@pytest.mark.parametrize("name", ["linear", "linear-queue"])
def test_fingerprint_and_summary_equal_the_cli(tmp_path, name):
    out = cli_run(tmp_path, name)
    summary = json.loads((out / "summary.json").read_text())
    r = platoon.run(platoon.scenario(name), record=False)
    assert r.fingerprint == summary["fingerprint"]
    assert not r.diverged
    # The whole summary, but the wall time, is the same document.
    for d in (summary, r.summary):
        d.pop("wall_seconds", None)
        d.get("run", {}).pop("wall_seconds", None)
    assert json.dumps(r.summary, sort_keys=True) == json.dumps(summary, sort_keys=True)


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], rows[1:]


def printed(value):
    """A number as the CSV prints it after t (fmt's {:.9g}; NaN as an empty field)."""
    if isinstance(value, (int, np.integer)):
        return str(int(value))
    return "" if np.isnan(value) else f"{value:.9g}"


def assert_table_equals_csv(columns, path, time_format="{:.6f}"):
    header, rows = read_csv(path)
    assert list(columns) == header
    n = len(rows)
    for name in header:
        assert len(columns[name]) == n, name
    for j, name in enumerate(header):
        col = columns[name]
        for k in range(n):
            v = col[k]
            if isinstance(v, str):
                got = v
            elif name == "t":
                got = time_format.format(v)
            else:
                got = printed(v)
            assert got == rows[k][j], f"{path.name} row {k + 1} column {name}: {got} != {rows[k][j]}"


def test_tables_equal_the_csv_files_to_the_last_digit(tmp_path):
    out = cli_run(tmp_path, "linear", "duration=3", "metrics.t_settle=1.5")
    r = platoon.run(short(3))
    assert_table_equals_csv(r.trajectories, out / "trajectories.csv")
    assert_table_equals_csv(r.formation, out / "formation.csv")
    assert_table_equals_csv(r.events, out / "events.csv", time_format="{:.9f}")
    assert r.trajectories["vehicle"].dtype == np.int32
    # The arrays own no copy: their memory is the C++ columns', kept alive by a capsule.
    assert not r.trajectories["p_x"].flags.owndata


def test_bad_overrides_raise_naming_the_field_as_the_cli_prints_it():
    cases = [
        ({"trigger.s_sigma": -1}, "trigger.s_sigma=-1", "trigger.s_sigma"),
        ({"trigger.policy": "slef"}, "trigger.policy=slef", "trigger.policy"),
        ({"trigger.s_sigmaa": 0.1}, "trigger.s_sigmaa=0.1", "trigger.s_sigmaa"),
        ({"duration": "NaN"}, "duration=NaN", "duration"),
    ]
    for overrides, text, field in cases:
        with pytest.raises(platoon.InputError) as e:
            platoon.scenario("linear", overrides)
        p = cli("show-config", "linear", "--set", text, check=False)
        assert p.returncode == 2
        assert p.stderr.strip() == f"platoon: error: {e.value}"
        assert field in str(e.value)
        assert e.value.field == field
        assert isinstance(e.value, ValueError)
    with pytest.raises(ValueError, match="trigger.s_sigma"):
        platoon.scenario("linear", trigger__s_sigma=-1)
    with pytest.raises(platoon.InputError, match="linear-qeue"):
        platoon.scenario("linear-qeue")
    with pytest.raises(platoon.InputError, match="realtime.rt_priority"):
        platoon.run(short(1), realtime={"speed": 1, "rt_priority": 0})
    with pytest.raises(platoon.InputError, match="did you mean"):
        platoon.verify(short(1), policy="slef")
    # Wrong Python types are input errors naming the field too, not pybind11's RuntimeError.
    for call, field in [(lambda: platoon.run(short(1), realtime="fast"), "realtime"),
                        (lambda: platoon.run(short(1), realtime={"speed": "1"}), "realtime.speed"),
                        (lambda: platoon.run(short(1), realtime={"speed": 1, "cpu": 0.5}),
                         "realtime.cpu"),
                        (lambda: platoon.sweep({"cases": 1}, jobs="2"), "jobs"),
                        (lambda: platoon.run(42), "scenario")]:
        with pytest.raises(platoon.InputError) as e:
            call()
        assert e.value.field == field, (field, str(e.value))
    assert platoon.run("linear-queue", record=False).fingerprint == platoon.run(
        platoon.scenario("linear-queue"), record=False).fingerprint


def test_uninitialised_instances_are_refused_not_read():
    # Issue 28: `Scenario.__new__(Scenario)` then any use crashed (SIGSEGV) or read garbage.
    from platoon import _platoon
    base_new = _platoon.Scenario.__mro__[1].__new__
    for make in (lambda: platoon.Scenario.__new__(platoon.Scenario),
                 lambda: base_new(_platoon.Scenario)):
        s = make()
        for use in (lambda: s.name, lambda: repr(s), lambda: s.to_yaml(), lambda: s.copy(),
                    lambda: s.set("duration", 1), lambda: s == platoon.scenario("linear"),
                    lambda: platoon.scenario("linear") == s, lambda: platoon.run(s)):
            with pytest.raises(TypeError, match="uninitialised"):
                use()
    it = _platoon.SweepIterator.__new__(_platoon.SweepIterator)
    for use in (lambda: next(it), lambda: it.cases, lambda: it.close()):
        with pytest.raises(TypeError, match="uninitialised"):
            use()


def test_numpy_and_hostile_python_values_are_input_errors():
    s = platoon.scenario("linear")
    # A NumPy scalar or 0-d array is its value; an array its list.
    s.set("duration", np.array(2.5))
    s.set("seed", np.int64(7))
    s.set("vehicles[0].p0", np.array([51.0, 6.0]))
    assert (s.duration, s.seed, s.to_dict()["vehicles"][0]["p0"]) == (2.5, 7, [51, 6])
    for call, field in [
            (lambda: s.set("duration", np.zeros(10**7)), "duration"),  # was SystemError
            (lambda: s.set("duration", np.array([1.0, 2.0])), "duration"),
            (lambda: s.set("name", "a\0b"), "name"),                  # was silently 'a'
            (lambda: s.set("dura\0tion", 1), "key"),
            (lambda: platoon.scenario("lin\0ear"), "scenario"),
            (lambda: platoon.scenario("linear", {"dura\0tion": 1}), "overrides"),
            (lambda: platoon.Scenario.from_yaml("name: a\0b"), "text"),
            (lambda: platoon.sweep({"cases": 1}, jobs=10**30), "jobs"),  # was RuntimeError
            (lambda: platoon.sweep({"cases": 1}, jobs=0), "jobs"),
            (lambda: platoon.run(short(1), realtime={"speed": 1, "cpu": 10**30}), "realtime.cpu"),
            (lambda: platoon.run(short(1), realtime=10**400), "realtime"),
            (lambda: s.set("faults.sensor_dropouts", [{"vehicle": "a\0b"}]),
             "faults.sensor_dropouts")]:
        with pytest.raises(platoon.InputError) as e:
            call()
        assert e.value.field == field, (field, str(e.value))

def test_scenario_api_round_trips():
    s = platoon.scenario("linear")
    assert s.name == "linear" and s.vehicles == 4 and s.policy == "self"
    t = s.with_({"trigger.s_sigma": 0.2}, trigger__policy="event")
    assert t.policy == "event" and s.policy == "self"  # with_ copies
    assert t.to_dict()["trigger"]["s_sigma"] == 0.2
    assert t.get("trigger.s_sigma") == 0.2 and t.get("vehicles[1].mass") == s.get("vehicles.1.mass")
    with pytest.raises(platoon.InputError, match="no field 's_sigmaa'"):
        t.get("trigger.s_sigmaa")
    s.set("trigger.s_sigma", 0.2)
    s.set("trigger.policy", "event")
    assert s == t
    assert platoon.Scenario.from_yaml(t.to_yaml()) == t
    assert pickle.loads(pickle.dumps(t)) == t
    assert "linear" in platoon.scenarios() and "self" in platoon.policies()
    assert "C1" in platoon.claims() and "cacc" in platoon.controllers()
    assert "point-mass" in platoon.plants()
    # NumPy scalars: an integer stays an integer, a bool a bool, a float a float.
    n = s.with_({"seed": np.int64(7), "trigger.s_sigma": np.float32(0.25),
                 "plant.saturate": np.bool_(False)})
    assert n.seed == 7 and n.get("trigger.s_sigma") == 0.25 and n.get("plant.saturate") is False
    with pytest.raises(platoon.InputError, match="Python type 'object'"):
        s.set("trigger.s_sigma", object())


def test_verify_equals_the_cli(tmp_path):
    s = platoon.scenario("linear", duration=8, metrics__t_settle=4)
    vs = platoon.verify(s)
    p = cli("verify", "linear", "--set", "duration=8", "--set", "metrics.t_settle=4", "--json",
            str(tmp_path / "v.json"), check=False)
    assert p.returncode in (0, 3)
    ref = json.loads((tmp_path / "v.json").read_text())
    assert vs.fingerprint == ref["fingerprint"]
    assert vs.all_asserted_pass == ref["all_asserted_pass"]
    assert len(vs) == len(ref["verdicts"])
    for got, want in zip(vs, ref["verdicts"]):
        assert got["claim"] == want["claim"] and got["quantity"] == want["quantity"]
        assert got["passed"] == want["pass"] and got["asserted"] == want["asserted"]
        assert got["kind"] == want["kind"]
        assert got["measured"] == want["measured"] and got["margin"] == want["margin"]
        assert (f"AV{got['vehicle']}" if got["vehicle"] else "all") == want["vehicle"]
    # A failed claim is data: C4 fails on linear (docs/verification.md), and nothing raised.
    assert any(v["claim"] == "C4" and not v["passed"] for v in vs.failed())


def test_verify_certify_equals_the_cli(tmp_path):
    plad01 = str(SOURCE / "examples" / "benchmarks" / "arch-plad01.yaml")
    settings = {"trigger.policy": "continuous", "controller.lti.timeout": 0}
    vs = platoon.verify(platoon.scenario(plad01, settings), certify=True)
    p = cli("verify", plad01, "--set", "trigger.policy=continuous", "--set",
            "controller.lti.timeout=0", "--certify", "--json", str(tmp_path / "v.json"),
            check=False)
    assert p.returncode == 3  # C3 and C7 fail on the benchmark's braking
    ref = json.loads((tmp_path / "v.json").read_text())["verdicts"]
    assert [v["kind"] for v in vs] == [v["kind"] for v in ref]
    assert [v.get("certified_value") for v in vs] == [v.get("certified_value") for v in ref]
    certified = [v for v in vs if v["kind"] == "certified"]
    # bounds' nine and C6; C3's AV1 (certified within its 0.5 m radius)
    assert {v["claim"] for v in certified} == {"bounds", "C6", "C3"} and len(certified) == 11
    frame = vs.to_pandas()
    assert frame["certified_value"].notna().sum() == 14  # and C3's followers, not proved
    with pytest.raises(ValueError, match="certify_step"):
        platoon.verify(platoon.scenario(plad01, settings), certify=True, certify_step=0)


def test_sweep_iterator_and_sweep_to_equal_the_cli(tmp_path):
    spec = SOURCE / "examples" / "sweeps" / "tradeoff.yaml"
    cli("sweep", str(spec), "--out", str(tmp_path / "cli"), "-j", "2", "-q", check=False)
    want = (tmp_path / "cli" / "results.jsonl").read_text().splitlines()
    got = [json.dumps(line, sort_keys=True, separators=(",", ":")) for line in
           platoon.sweep(spec, jobs=2)]
    assert [json.loads(g) for g in got] == [json.loads(w) for w in want]
    assert [c["index"] for c in map(json.loads, got)] == list(range(len(want)))
    out = platoon.sweep_to(tmp_path / "py", spec, jobs=1)
    assert (tmp_path / "py" / "results.jsonl").read_text() == "\n".join(want) + "\n"
    assert out["cases"] == len(want) and out["summary"]["cases"] == len(want)
    # A dict spec is the same spec; breaking out of the loop early stops the workers.
    it = platoon.sweep({"name": "d", "base": "linear", "cases": 6, "seed": 2,
                        "vary": {"duration": {"values": [1]}, "metrics.t_settle":
                                 {"values": [0.5]}}}, jobs=2)
    first = next(it)
    assert first["index"] == 0 and it.cases == 6
    it.close()
    with pytest.raises(StopIteration):
        next(it)
    with pytest.raises(platoon.InputError, match="did you mean"):
        platoon.sweep({"name": "d", "cases": 2, "vehicels": {"count": 3}})


def test_to_pandas():
    pd = pytest.importorskip("pandas")
    r = platoon.run(short(1))
    df = r.to_pandas()
    assert isinstance(df, pd.DataFrame) and list(df.columns)[:3] == ["t", "vehicle", "p_x"]
    assert len(r.to_pandas("events")) == len(r.events["t"])
    with pytest.raises(ValueError, match="not recorded"):
        platoon.run(short(1), record=False).to_pandas()


def test_realtime_run_reports_its_lateness():
    r = platoon.run(short(0.2), record=False, realtime=10.0)
    assert r.realtime is not None and r.realtime["speed"] == 10.0
    assert r.fingerprint == platoon.run(short(0.2)).fingerprint


def test_the_gil_is_released_while_cpp_runs():
    s = short(20)
    done = threading.Event()
    ticks = 0

    def work():
        platoon.run(s, record=False)
        done.set()

    t = threading.Thread(target=work)
    t.start()
    while not done.is_set():
        ticks += 1
        time.sleep(0.001)
    t.join()
    # Held for the whole run, the loop would not have run at all until it ended.
    assert ticks > 20


def interrupt_after(seconds):
    sent = {}

    def fire():
        sent["t"] = time.perf_counter()
        os.kill(os.getpid(), signal.SIGINT)

    timer = threading.Timer(seconds, fire)
    timer.start()
    return sent, timer


def test_ctrl_c_interrupts_a_long_run_cleanly():
    s = short(2000)  # ~8 s of work
    sent, timer = interrupt_after(0.5)
    with pytest.raises(KeyboardInterrupt):
        platoon.run(s, record=True)
    latency = time.perf_counter() - sent["t"]
    timer.join()
    print(f"KeyboardInterrupt {latency * 1e3:.1f} ms after SIGINT")
    assert latency < 1.0  # generous: the goal is 100 ms; docs/python.md has the figure
    # The interrupt request was cleared: the next run runs.
    assert platoon.run(short(1), record=False).fingerprint


def test_ctrl_c_during_a_sweep_leaves_it_resumable(tmp_path):
    spec = {"name": "long", "base": "linear", "cases": 60, "seed": 1,
            "vary": {"duration": {"values": [10]}, "metrics.t_settle": {"values": [5]}}}
    sent, timer = interrupt_after(0.8)
    with pytest.raises(KeyboardInterrupt):
        platoon.sweep_to(tmp_path / "s", spec, jobs=2)
    timer.join()
    lines = (tmp_path / "s" / "results.jsonl").read_text().splitlines()
    assert 0 < len(lines) < 60
    assert not (tmp_path / "s" / "summary.json").exists()  # nothing that looks complete
    out = platoon.sweep_to(tmp_path / "s", spec, jobs=2, resume=True)
    assert out["done_before"] == len(lines) and out["cases"] == 60
    sent, timer = interrupt_after(0.5)
    with pytest.raises(KeyboardInterrupt):
        for _ in platoon.sweep(spec, jobs=2):
            pass
    timer.join()


def test_progress_callback_and_its_errors():
    seen = []
    r = platoon.run(short(5), record=False, progress=lambda t, d: seen.append((t, d)))
    assert [round(t) for t, _ in seen] == [1, 2, 3, 4] and all(d == 5 for _, d in seen)
    assert r.fingerprint == platoon.run(short(5), record=False).fingerprint

    def boom(t, d):
        raise ZeroDivisionError("from the callback")

    with pytest.raises(ZeroDivisionError, match="from the callback"):
        platoon.run(short(5), record=False, progress=boom)
    with pytest.raises(platoon.InputError, match="progress"):
        platoon.run(short(1), progress=3)
    vs = platoon.verify(short(3), progress=lambda t, d: seen.append(t))
    assert len(vs) > 0


def test_an_lti_gain_matrix_is_set_as_a_list_of_rows():
    # controller.lti.K (docs/model.md §14) from Python: a list of rows in, the run uses it, and a
    # wrong shape is an InputError naming the matrix and the shape it must have.
    s = platoon.scenario("lti-cacc")
    K = s.to_dict()["controller"]["lti"]["K"]
    assert len(K) == 4 and all(len(row) == 18 for row in K)
    faster = [row[:] for row in K]
    for i, row in enumerate(faster):  # AVi's own position and speed gains, doubled
        row[3 * (i + 1)] *= 2.0
        row[3 * (i + 1) + 1] *= 2.0
    t = s.with_({"controller.lti.K": faster})
    assert t.to_dict()["controller"]["lti"]["K"] == faster
    a, b = platoon.run(s.with_(duration=2.0)), platoon.run(t.with_(duration=2.0))
    assert a.fingerprint != b.fingerprint
    with pytest.raises(platoon.InputError, match=r"controller.lti.K: must be 4 x 18"):
        s.set("controller.lti.K", [[1.0, 2.0]])
    # The closed-loop check, as the CLI prints it: none for lti-cacc, one for a negated gap gain.
    assert s.warnings() == []
    unstable = [row[:] for row in K]
    unstable[2][15] *= -1.0
    (w,) = s.with_({"controller.lti.K": unstable}).warnings()
    assert "is not Hurwitz" in w


def test_falsify_is_the_clis_and_its_answer_reproduces(tmp_path):
    # PLAD01's BND30 on e_1 with lo = -1: broken by most inputs; 30 random points.
    spec = {"name": "f", "base": str(SOURCE / "examples/benchmarks/arch-plad01.yaml"),
            "set": ["measurement.T=0.01", "integrator.h_max=0.01", "metrics.bounds[6].lo=-1"],
            "claim": "bounds", "target": "BND30-e1", "evaluations": 30,
            "search": {"global": 30, "starts": 0},
            "leader": {"pieces": 10, "lo": -9, "hi": 1}}
    out = platoon.falsify(spec, tmp_path / "py", jobs=2)
    assert out["falsified"] and out["margin"] < 0 and out["evaluations"] == 30
    assert sorted(out["x"]) == sorted(f"a_x[{k}]" for k in range(10))
    assert len(out["history"]) == 30
    (tmp_path / "spec.json").write_text(json.dumps(spec))
    cli = subprocess.run([BINARY, "falsify", str(tmp_path / "spec.json"), "-q", "--out",
                          str(tmp_path / "cli"), "-j", "1"], capture_output=True, text=True)
    assert cli.returncode == 3, cli.stderr
    assert (tmp_path / "cli" / "history.jsonl").read_bytes() == \
        (tmp_path / "py" / "history.jsonl").read_bytes()
    worst = platoon.verify(platoon.scenario(str(tmp_path / "py" / "worst.yaml")))
    margins = [v["margin"] for v in worst if v["quantity"].startswith("BND30-e1:")]
    assert margins == [out["margin"]]
    with pytest.raises(platoon.InputError, match="leader.pieces"):
        platoon.falsify(dict(spec, leader={"pieces": 0, "lo": -9, "hi": 1}), tmp_path / "bad")


def test_certify_is_the_clis(tmp_path):
    spec = SOURCE / "examples/certify/arch-plad01.yaml"
    out = platoon.certify(str(spec))
    assert [b["verdict"] for b in out["bounds"]] == ["certified"] * 9
    cli = subprocess.run([BINARY, "certify", str(spec), "--json", str(tmp_path / "c.json")],
                         capture_output=True, text=True)
    assert cli.returncode == 0, cli.stderr
    assert json.loads((tmp_path / "c.json").read_text()) == out
    scalar = {"name": "s", "duration": 1, "step": 0.01, "modes": {"m": {"A": [[-1]], "B": [[1]]}},
              "input": {"lo": -1, "hi": 1}, "bounds": [{"name": "x", "c": [1], "hi": 0.5}]}
    (b,) = platoon.certify(scalar)["bounds"]
    assert b["verdict"] == "falsified" and b["attained_hi"] > 0.5  # 1 - 1/e = 0.632 at t = 1
    with pytest.raises(platoon.InputError, match="input.lo"):
        platoon.certify(dict(scalar, input={"lo": float("-inf"), "hi": 1}))
