#!/usr/bin/env python3
"""String stability in the frequency domain (docs/verification.md, C7-frequency).

For the linear CACC (`cacc-string`, 8 vehicles, h = 0.5 s, theta = 20 ms) under every trigger
policy, and for the paper's controller (`scenarios/linear-8.yaml` with the leader's
perturbation as the only excitation), one `platoon verify --frequency-sweep`: the measured
|Gamma(jw)| of every consecutive pair at each leader frequency, beside the closed form of the
implemented CACC loop (docs/model.md section 13), plus each policy's triggering ratio from a
`platoon run`. Deterministic: the same build gives the same tables.

    python3 scripts/string_stability.py                # tables into out/string-stability.md
    python3 scripts/string_stability.py --out DIR      # tables into DIR/string-stability.md
    python3 scripts/string_stability.py --update-docs  # into docs/verification.md

With --update-docs (for the maintainers) it replaces the block between the markers in
docs/verification.md; otherwise the checkout is not touched. Files are written whole and
renamed into place.
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
POLICIES = ["periodic", "self", "event", "self+guard"]
BEGIN, END = "<!-- string-stability:begin -->", "<!-- string-stability:end -->"
QUIET_PAPER = ["plant.disturbance.ax1=0", "plant.disturbance.ax2=0", "plant.disturbance.ay=0",
               "measurement.zeta_bar=0"]


def platoon(binary, args):
    r = subprocess.run([binary] + args, capture_output=True, text=True)
    if r.returncode not in (0, 3):
        sys.exit(f"platoon {' '.join(args)} failed ({r.returncode}):\n{r.stderr}")
    return r


def sets(assignments):
    return [a for s in assignments for a in ("--set", s)]


def sweep(binary, scenario, policy, extra, work):
    d = os.path.join(work, f"{os.path.basename(scenario)}-{policy}")
    platoon(binary, ["verify", scenario, "--policy", policy, "--frequency-sweep", "--json",
                     os.path.join(d, "verify.json")] + sets(extra))
    with open(os.path.join(d, "verify.json")) as f:
        v = json.load(f)
    platoon(binary, ["run", scenario, "-q", "--out", os.path.join(d, "run"),
                     "--set", f"trigger.policy={policy}"] + sets(extra))
    with open(os.path.join(d, "run", "summary.json")) as f:
        s = json.load(f)
    ratios = [veh["triggering_ratio_percent"] for veh in s["vehicles"]]
    c7 = [x for x in v["verdicts"] if x["claim"] == "C7" and x["asserted"]]
    closed = [x for x in v["verdicts"] if x["claim"] == "C7-frequency"
              and x["quantity"].startswith("closed-form sup")]
    return {"rows": v["details"]["C7-frequency"], "ratio": sum(ratios) / len(ratios),
            "c7_pass": all(x["pass"] for x in c7), "closed": closed[0]["detail"] if closed else ""}


def table(results, with_closed):
    omegas = [r["omega"] for r in next(iter(results.values()))["rows"]]
    head = "| policy | triggers (% of samples) | " + " | ".join(f"w = {w:g}" for w in omegas)
    head += " | C7 at the scenario's own perturbation |\n|---|---|" + "---|" * len(omegas) + "---|\n"
    out = head
    if with_closed:
        row = next(iter(results.values()))["rows"]
        out += "| closed form, periodic | | " + " | ".join(
            f"{r['closed_form_gain']:.4f}" for r in row) + " | |\n"
    for policy, res in results.items():
        cells = []
        for r in res["rows"]:
            g = r["pair_gain"]
            lo, hi = f"{min(g):.4f}", f"{max(g):.4f}"
            cells.append(hi if lo == hi else f"{lo}–{hi}")
            if max(g) > 1:
                cells[-1] = f"**{cells[-1]}**"
        out += f"| {policy} | {res['ratio']:.2f} | " + " | ".join(cells) + \
            f" | {'pass' if res['c7_pass'] else '**fails**'} |\n"
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--binary", default=os.path.join(ROOT, "build/release/cli/platoon"))
    ap.add_argument("--out", help="write DIR/string-stability.md (default out/)")
    ap.add_argument("--update-docs", action="store_true",
                    help="replace the tables of docs/verification.md")
    a = ap.parse_args()
    if a.update_docs and a.out:
        sys.exit("string_stability.py: --update-docs writes docs/; it takes no --out")
    with tempfile.TemporaryDirectory() as work:
        cacc = {p: sweep(a.binary, "cacc-string", p, [], work) for p in POLICIES}
        print("cacc-string done", file=sys.stderr)
        paper = {p: sweep(a.binary, os.path.join(ROOT, "scenarios/linear-8.yaml"), p, QUIET_PAPER,
                          work) for p in POLICIES}
    text = ("Measured |Gamma(jw)| = |V_i(jw)| / |V_{i-1}(jw)| over the 7 consecutive pairs "
            "(one value when they agree to 4 decimals, else the range; bold: above 1), "
            "`python3 scripts/string_stability.py`.\n\n"
            "**Linear CACC**, `cacc-string` (h = 0.5 s, k_p = 0.2, k_d = 0.7, tau = 0.1 s, "
            "theta = 20 ms, T_p = 10 ms):\n\n" + table(cacc, True) +
            "\nThe framework's closed-form thresholds (periodic): " +
            cacc["periodic"]["closed"].split("; ")[-1] + ".\n\n"
            "**The paper's controller**, `scenarios/linear-8.yaml`, disturbances and noise off "
            "(the leader's sinusoid is the only excitation):\n\n" + table(paper, False))
    if not a.update_docs:
        out = a.out or "out"
        os.makedirs(out, exist_ok=True)
        path, new = os.path.join(out, "string-stability.md"), text
    else:
        path = os.path.join(ROOT, "docs/verification.md")
        with open(path) as f:
            doc = f.read()
        if BEGIN not in doc or END not in doc:
            sys.exit(f"{path}: the markers {BEGIN} … {END} are missing")
        new = doc[:doc.index(BEGIN) + len(BEGIN)] + "\n" + text + doc[doc.index(END):]
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        f.write(new)
    os.replace(tmp, path)
    print(f"wrote {path}", file=sys.stderr)


if __name__ == "__main__":
    main()
