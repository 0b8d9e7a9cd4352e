#!/usr/bin/env python3
"""scripts/check_docs.py is code under test: it must pass a table whose numbers the commands
print, and fail one with a wrong digit, a quote its document lacks, a malformed entry or a
command that fails.  Usage: test_check_docs.py CHECK_DOCS_PY PLATOON_BINARY"""
import importlib.util
import json
import os
import subprocess
import sys
import tempfile

check_docs, binary = sys.argv[1], sys.argv[2]
failures = []


def expect(cond, what):
    if not cond:
        failures.append(what)
        print("FAILED:", what, file=sys.stderr)


with tempfile.TemporaryDirectory() as tmp:
    doc = os.path.join(tmp, "doc.md")
    with open(doc, "w", encoding="utf-8") as f:
        f.write("A two-second run has\nN_total = 2000 samples, and AV1 triggers a lot.\n")

    def table(**override):
        entry = {"id": "n-total", "doc": doc, "quote": "N_total = 2000 samples", "expect": "2000",
                 "run": "{platoon} run linear --set duration=2 --out {out}/r",
                 "match": r"N_total = duration/T = (\d+)"}
        entry.update(override)
        entry = {k: v for k, v in entry.items() if v is not None}
        path = os.path.join(tmp, "table.yaml")
        with open(path, "w", encoding="utf-8") as f:
            f.write("numbers:\n- " + "\n  ".join(f"{k}: {json.dumps(v)}" for k, v in entry.items()) + "\n")
        p = subprocess.run([sys.executable, check_docs, "--table", path, "--binary", binary, "-j", "1"],
                           capture_output=True, text=True)
        return p.returncode, p.stdout + p.stderr

    code, out = table()
    expect(code == 0, f"a table the command reproduces passes (exit {code}): {out}")
    code, out = table(quote="N_total = 2001 samples", expect="2001")
    expect(code == 3 and "no longer contains the quote" in out and "got '2000'" in out,
           f"a wrong digit in doc and table fails (exit {code}): {out}")
    code, out = table(expect="200")
    expect(code == 3 and "MISMATCH" in out, f"a number the command does not print fails: {out}")
    code, out = table(quote="N_total = 2000 vehicles")
    expect(code == 3 and "no longer contains the quote" in out,
           f"a quote the document lacks fails (exit {code}): {out}")
    code, out = table(expect="7")
    expect(code == 2 and "is not part of the quote" in out, f"expect outside the quote: exit {code}")
    code, out = table(colour="red")
    expect(code == 2 and "unknown field" in out, f"an unknown field: exit {code}: {out}")
    code, out = table(match=r"N_total = (\d+) (\d+)")
    expect(code == 2 and "exactly one group" in out, f"a regex with two groups: exit {code}")
    code, out = table(run="{platoon} run linear --set duration=-1 --out {out}/r")
    expect(code == 1 and "exit 2" in out, f"a command that fails is an internal failure: exit {code}: {out}")
    code, out = table()
    path = os.path.join(tmp, "table.yaml")
    p = subprocess.run([sys.executable, check_docs, "--table", path, "--quotes", "--binary", "/nonexistent"],
                       capture_output=True, text=True)
    expect(p.returncode == 0 and "1 of 1 quotes found" in p.stdout, f"--quotes runs nothing: {p.stdout}{p.stderr}")
    table(quote="N_total = 2000 vehicles")
    p = subprocess.run([sys.executable, check_docs, "--table", path, "--quotes"], capture_output=True, text=True)
    expect(p.returncode == 3 and "no longer contains" in p.stderr, f"--quotes finds a lost quote: {p.returncode}")
    code, out = table(match=r"no such line (\d+)")
    expect(code == 3 and "got None" in out, f"a pattern that matches nothing fails: exit {code}")

# How numbers are rendered as the docs write them.
spec = importlib.util.spec_from_file_location("check_docs", check_docs)
mod = importlib.util.module_from_spec(spec)
spec.loader.exec_module(mod)
cases = [
    ({"format": "·10", "expect": "3·10⁻⁴"}, ["0.0003045"], "3·10⁻⁴"),
    ({"format": "·10", "expect": "1·10⁻³"}, ["0.00097"], "1·10⁻³"),
    ({"round": -2, "format": ",", "expect": "8,800"}, ["8782"], "8,800"),
    ({"offset": -1, "scale": 100, "format": ".0f", "expect": "6"}, ["1.057"], "6"),
    ({"reduce": "max", "format": ".2f", "expect": "0.17"}, ["0.1293", "0.1651"], "0.17"),
    ({"reduce": "mean", "format": ".2f", "expect": "2.40"}, ["5.16"] + ["2.00"] * 7, "2.40"),
    ({"format": ".4f", "expect": "−26.8503"}, ["-26.85031"], "−26.8503"),
    ({"expect": "0.097"}, ["0.097", "0.5"], "0.097"),
    ({"reduce": "count", "expect": "3"}, ["a", "b", "c"], "3"),
]
for entry, values, want in cases:
    got = mod.render(entry, values)
    expect(got == want, f"render({entry}, {values}) = {got!r}, want {want!r}")
expect(mod.render({"expect": "1"}, []) is None, "no value renders as None")

print(f"{'FAIL' if failures else 'ok'}: {len(failures)} failure(s)")
sys.exit(1 if failures else 0)
