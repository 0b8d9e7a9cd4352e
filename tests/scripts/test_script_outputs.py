#!/usr/bin/env python3
"""The doc-generating scripts leave the checkout alone unless asked (issue 27): run as the
README shows them, scripts/robustness.py writes out/robustness/ in the working folder and
docs/robustness.md and docs/robustness.csv keep their bytes; --update-docs with --out is
refused. Usage: test_script_outputs.py BINARY WORKDIR"""
import hashlib
import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def digest(path):
    with open(path, "rb") as f:
        return hashlib.sha256(f.read()).hexdigest()


def main():
    binary, work = sys.argv[1], sys.argv[2]
    os.makedirs(work, exist_ok=True)
    docs = [os.path.join(ROOT, "docs", n) for n in ("robustness.md", "robustness.csv")]
    before = [digest(d) for d in docs]
    script = os.path.join(ROOT, "scripts", "robustness.py")
    subprocess.run([sys.executable, script, "--smoke", "--binary", binary], cwd=work, check=True,
                   capture_output=True)
    assert os.path.exists(os.path.join(work, "out", "robustness", "matrix.md")), "no out/robustness"
    assert [digest(d) for d in docs] == before, "the script rewrote docs/ without --update-docs"
    p = subprocess.run([sys.executable, script, "--smoke", "--update-docs", "--out", work,
                        "--binary", binary], cwd=work, capture_output=True, text=True)
    assert p.returncode == 2 and "--update-docs" in p.stderr, (p.returncode, p.stderr)
    print("ok")


if __name__ == "__main__":
    main()
