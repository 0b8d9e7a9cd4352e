#!/usr/bin/env python3
"""The fault matrix of docs/robustness.md: every fault setting under every trigger policy.

Each cell is one `platoon verify` of the built-in `linear` scenario (4 vehicles, predecessor
chain, 50 s) with the fault set by `--set`; the worst verdict of each claim over the vehicles
is kept with its margin, and a run that diverged (exit 3 with every claim "not checked") or
came closer than metrics.min_distance (C6) is marked. Everything is deterministic: the same
build gives the same matrix.

    python3 scripts/robustness.py                  # the whole matrix, into out/robustness/
    python3 scripts/robustness.py --update-docs    # into docs/robustness.md and its csv
    python3 scripts/robustness.py --smoke --out DIR  # two cells, for the test suite

Writes <out>/robustness.csv (every verdict) and <out>/matrix.md (out/robustness by default);
with --update-docs, docs/robustness.csv and the block between the markers in
docs/robustness.md instead (for the maintainers: the checkout is not touched otherwise). Files
are written whole and renamed into place, so an interrupted run leaves the old ones.
"""
import argparse
import concurrent.futures
import csv
import json
import os
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
POLICIES = ["self", "periodic", "event", "self+guard"]
CLAIMS = ["C1", "C2", "C3", "C4", "C6"]  # C5 (the topology's eigenvalues) no fault changes
MASSES = [1800, 1900, 1850, 1760]  # `linear`, docs/model.md §3
BEGIN, END = "<!-- robustness-matrix:begin -->", "<!-- robustness-matrix:end -->"


def mass_mismatch(ratio):
    return [f"vehicles[{i}].mass_actuator={m * ratio:g}" for i, m in enumerate(MASSES)]


# (group, label, --set assignments). Faults start at 20 s, after the launch transient
# (t_settle = 15 s), so C3's ultimate bound sees them. First the settings that model a fault
# (the channel's loss and delay, mass mismatch, the actuator's limits), then every registered
# fault model's own rows (`platoon faults --json`: a model of yours is in the matrix by being
# linked into the binary).
SETTINGS = [("none", "no fault", [])]
SETTINGS += [("Bernoulli loss", f"{p}% of packets lost",
              ["channel.loss=bernoulli", f"channel.loss_probability={p / 100:g}"])
             for p in (10, 20, 30, 40, 50)]
SETTINGS += [("burst loss", f"Gilbert-Elliott p_gb={gb}, p_bg={bg} (~{round(100 * gb / (gb + bg))}% lost, bursts of ~{1 / bg:.0f})",
              ["channel.loss=gilbert-elliott", f"channel.p_good_to_bad={gb}",
               f"channel.p_bad_to_good={bg}"])
             for gb, bg in ((0.01, 0.3), (0.05, 0.1))]
SETTINGS += [("delay", f"{d} ms constant delay", [f"channel.delay={d / 1000:g}"])
             for d in (10, 25, 50, 100)]
SETTINGS += [("mass", f"m̂ = {r:g} m (every vehicle)", mass_mismatch(r)) for r in (0.8, 0.9, 1.1, 1.2)]
SETTINGS += [("actuator", f"rate limit {r} m/s³", ["plant.rate_limit=true", f"plant.du_max=[{r}, {r}]"])
             for r in (50, 200, 1000)]
SETTINGS += [("actuator", f"saturation |u| ≤ {u} m/s²", ["plant.saturate=true", f"plant.u_max=[{u}, {u}]"])
             for u in (5, 3)]


def registered_faults(binary):
    """Each registered fault model's rows of the matrix, in registry order."""
    p = subprocess.run([binary, "faults", "--json"], capture_output=True, text=True)
    if p.returncode != 0:
        raise RuntimeError(f"{binary} faults --json exited {p.returncode}:\n{p.stderr}")
    return [(c["group"], c["label"], [c["set"]])
            for model in json.loads(p.stdout) for c in model["robustness_cells"]]


def run_cell(binary, policy, fault, work, extra, index):
    group, label, sets = fault
    out = os.path.join(work, f"{index}.json")
    cmd = [binary, "verify", "linear", "--policy", policy, "--json", out] + extra
    for s in sets:
        cmd += ["--set", s]
    p = subprocess.run(cmd, capture_output=True, text=True)
    if p.returncode not in (0, 3) or not os.path.exists(out):
        raise RuntimeError(f"{' '.join(cmd)} exited {p.returncode}:\n{p.stderr}")
    with open(out) as f:
        report = json.load(f)
    return group, label, policy, report


def worst_by_claim(report):
    """The verdict with the smallest margin per claim (asserted ones first), and divergence."""
    worst, diverged = {}, None
    for v in report["verdicts"]:
        if "diverged" in v["quantity"]:
            diverged = v
        c = v["claim"]
        key = (not v["asserted"], v["margin"] if v["margin"] is not None else float("-inf"))
        if c not in worst or key < worst[c][0]:
            worst[c] = (key, v)
    return {c: v for c, (_, v) in worst.items()}, diverged


def cell_text(v):
    if v is None:
        return "–"
    mark = "✓" if v["pass"] else ("✗" if v["asserted"] else "viol.")
    if v["margin"] is None:  # not a number (verify.json writes NaN as null): never a pass
        return f"{mark} n/a"
    return f"{mark} {v['margin']:+.3g}"


def render(results):
    lines = [BEGIN, "",
             "Generated by `python3 scripts/robustness.py --update-docs`; do not edit by hand (the legend is "
             "above). Each number is the worst margin of verify.json over the vehicles: positive "
             "when the claim holds.", ""]
    units = {"C1": "C1 [s]", "C2": "C2 (ρ)", "C3": "C3 [m]", "C4": "C4", "C6": "C6 [m]"}
    for policy in POLICIES:
        if not any(r[2] == policy for r in results):
            continue
        lines += [f"### Policy `{policy}`", "",
                  "| fault | " + " | ".join(units[c] for c in CLAIMS) + " | min distance [m] | outcome |",
                  "|---|" + "---|" * (len(CLAIMS) + 2)]
        for group, label, pol, report in results:
            if pol != policy:
                continue
            worst, diverged = worst_by_claim(report)
            if diverged is not None:
                t = diverged["measured"]
                lines.append(f"| {label} | " + " | ".join("–" for _ in CLAIMS) +
                             f" | – | **DIVERGED** at {t:.3g} s ({diverged['vehicle']}) |")
                continue
            cells = [cell_text(worst.get(c)) for c in CLAIMS]
            c6 = worst.get("C6")
            dist = f"{c6['measured']:.2f}" if c6 else "–"
            failed = [c for c in CLAIMS if worst.get(c) and worst[c]["asserted"] and not worst[c]["pass"]]
            outcome = "collision risk (C6)" if "C6" in failed else (
                "fails " + ", ".join(failed) if failed else "all asserted claims hold")
            lines.append(f"| {label} | " + " | ".join(cells) + f" | {dist} | {outcome} |")
        lines.append("")
    lines.append(END)
    return "\n".join(lines) + "\n"


def write_atomically(path, text):
    d = os.path.dirname(os.path.abspath(path))
    fd, tmp = tempfile.mkstemp(dir=d, prefix=".partial-")
    with os.fdopen(fd, "w") as f:
        f.write(text)
    os.replace(tmp, path)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--binary", default=os.path.join(ROOT, "build/release/cli/platoon"))
    ap.add_argument("--out", help="write robustness.csv and matrix.md here (default out/robustness)")
    ap.add_argument("--update-docs", action="store_true",
                    help="write docs/robustness.csv and the matrix of docs/robustness.md")
    ap.add_argument("--smoke", action="store_true", help="two cells of 5 s (for the tests)")
    ap.add_argument("-j", "--jobs", type=int, default=os.cpu_count() or 2)
    a = ap.parse_args()
    if not os.access(a.binary, os.X_OK):
        print(f"robustness.py: no platoon binary at {a.binary} (build it: bash scripts/test.sh)", file=sys.stderr)
        return 2
    if a.jobs < 1:
        print(f"robustness.py: --jobs must be at least 1, got {a.jobs}", file=sys.stderr)
        return 2
    faults, policies, extra = SETTINGS + registered_faults(a.binary), POLICIES, []
    if a.smoke:
        faults = [faults[0], next(f for f in faults if f[0] == "radio")]
        policies = ["self"]
        extra = ["--set", "duration=5", "--set", "metrics.t_settle=1"]
        faults = [(g, l, [s.replace("start: 20", "start: 2").replace("end: 21", "end: 3") for s in sets])
                  for g, l, sets in faults]
    if a.update_docs and a.out:
        print("robustness.py: --update-docs writes docs/; it takes no --out", file=sys.stderr)
        return 2
    out_dir = (os.path.join(ROOT, "docs") if a.update_docs
               else os.path.abspath(a.out or os.path.join("out", "robustness")))
    os.makedirs(out_dir, exist_ok=True)
    cells = [(p, f) for f in faults for p in policies]
    results = [None] * len(cells)
    with tempfile.TemporaryDirectory() as work, \
            concurrent.futures.ThreadPoolExecutor(max_workers=a.jobs) as pool:
        futures = {pool.submit(run_cell, a.binary, p, f, work, extra, k): k for k, (p, f) in enumerate(cells)}
        for done, fut in enumerate(concurrent.futures.as_completed(futures), 1):
            results[futures[fut]] = fut.result()
            print(f"\rrobustness.py: {done}/{len(cells)} runs", end="", file=sys.stderr, flush=True)
    print(file=sys.stderr)

    for group, label, policy, report in results:  # every cell checked every claim
        missing = set(CLAIMS) - {v["claim"] for v in report["verdicts"]}
        if missing:
            print(f"robustness.py: {policy} / {label}: no verdict for {sorted(missing)}", file=sys.stderr)
            return 1
    rows = []
    for group, label, policy, report in results:
        for v in report["verdicts"]:
            rows.append([group, label, policy, v["claim"], v["vehicle"], v["quantity"],
                         v["measured"], v["bound"], v["margin"], v["pass"], v["asserted"]])
    fd, tmp = tempfile.mkstemp(dir=out_dir, prefix=".partial-")
    with os.fdopen(fd, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["group", "fault", "policy", "claim", "vehicle", "quantity", "measured",
                    "bound", "margin", "pass", "asserted"])
        w.writerows(rows)
    os.replace(tmp, os.path.join(out_dir, "robustness.csv"))

    matrix = render(results)
    if not a.update_docs:
        write_atomically(os.path.join(out_dir, "matrix.md"), matrix)
    else:
        doc = os.path.join(ROOT, "docs/robustness.md")
        text = open(doc).read()
        if BEGIN not in text or END not in text:
            print(f"robustness.py: {doc} lacks the markers {BEGIN} … {END}", file=sys.stderr)
            return 1
        head, rest = text.split(BEGIN, 1)
        tail = rest.split(END, 1)[1]
        write_atomically(doc, head + matrix.rstrip("\n") + tail)
    print(f"robustness.py: {len(cells)} runs; wrote {out_dir}/robustness.csv and the matrix", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
