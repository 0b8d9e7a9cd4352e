#!/usr/bin/env python3
"""Reruns the numbers the docs quote and fails on any that a command no longer prints.

The table is scripts/doc_numbers.yaml: per entry the document, the quoted text (verbatim,
whitespace-insensitive), the digits expected (part of the quote), the command that prints the
number and how to read it from the command's output. For every entry the script checks that

  1. the document still contains the quote (so the table cannot drift away from the docs),
  2. the expected digits are part of the quote,
  3. the command, rerun, prints exactly those digits (after the entry's scale and format).

  python3 scripts/check_docs.py                 # the whole table (a few minutes on 2 cores)
  python3 scripts/check_docs.py --fast          # the entries marked fast (the ctest check_docs_fast)
  python3 scripts/check_docs.py --only ID ...   # some entries
  python3 scripts/check_docs.py --list          # the table, without running anything
  python3 scripts/check_docs.py --quotes        # only whether every quote is still in its doc

Speed numbers (docs/benchmarks.md's timings) are not in the table: they are measurements of a
machine, with the machine and the date beside them, and a rerun prints other digits.
Exit codes: 0 every number reproduced, 3 some did not (each mismatch printed), 2 a bad table
or option, 1 a command failed in a way its entry does not allow.
"""
import argparse
import concurrent.futures
import json
import math
import os
import re
import shlex
import shutil
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
TABLE = os.path.join(ROOT, "scripts", "doc_numbers.yaml")
FIELDS = {"id", "doc", "quote", "expect", "run", "read", "match", "reduce", "scale", "format",
          "round", "offset", "fast", "exit", "json", "note"}
REDUCERS = {"first": lambda v: v[0], "last": lambda v: v[-1], "min": min, "max": max,
            "sum": sum, "count": len, "mean": lambda v: sum(v) / len(v)}
SUPERSCRIPTS = str.maketrans("-0123456789", "⁻⁰¹²³⁴⁵⁶⁷⁸⁹")


class TableError(Exception):
    pass


def load_table(path):
    try:
        import yaml
    except ImportError:
        raise TableError("PyYAML is needed (Debian: python3-yaml; scripts/install-deps.sh)")
    with open(path, encoding="utf-8") as f:
        data = yaml.safe_load(f)
    if not isinstance(data, dict) or not isinstance(data.get("numbers"), list):
        raise TableError(f"{path}: must be a mapping with a list 'numbers'")
    seen = set()
    for k, e in enumerate(data["numbers"]):
        where = f"{path}: numbers[{k}]"
        if not isinstance(e, dict):
            raise TableError(f"{where}: must be a mapping")
        unknown = set(e) - FIELDS
        if unknown:
            raise TableError(f"{where}: unknown field(s) {sorted(unknown)}; known: {sorted(FIELDS)}")
        for field in ("id", "doc", "quote", "expect", "run"):
            if not isinstance(e.get(field), str) or not e[field]:
                raise TableError(f"{where}.{field}: must be a non-empty string")
        if e["id"] in seen:
            raise TableError(f"{where}.id: '{e['id']}' appears twice")
        seen.add(e["id"])
        if ("match" in e) == ("json" in e):
            raise TableError(f"{where}: needs exactly one of 'match' (a regex) or 'json' (a path)")
        if e.get("reduce", "first") not in REDUCERS:
            raise TableError(f"{where}.reduce: must be one of {sorted(REDUCERS)}")
        if "match" in e:
            try:
                if re.compile(e["match"]).groups != 1:
                    raise TableError(f"{where}.match: must have exactly one group")
            except re.error as err:
                raise TableError(f"{where}.match: not a regex: {err}")
        if "round" in e and not isinstance(e["round"], int):
            raise TableError(f"{where}.round: must be an integer (digits; -2: hundreds)")
        if e["expect"] not in e["quote"]:
            raise TableError(f"{where}.expect: '{e['expect']}' is not part of the quote")
    return data["numbers"]


def normalised(text):
    return " ".join(text.split())


def json_values(doc, path):
    """The values at a dotted path; a '*' step takes every element of a list."""
    values = [doc]
    for step in path.split("."):
        nxt = []
        for v in values:
            if step == "*":
                nxt.extend(v if isinstance(v, list) else v.values())
            elif isinstance(v, list):
                nxt.append(v[int(step)])
            else:
                nxt.append(v[step])
        values = nxt
    return values


def render(entry, values):
    """The entry's number as the docs print it, from what the command printed."""
    if not values:
        return None
    reduce = entry.get("reduce", "first")
    if reduce == "count":
        return str(len(values))
    # The text as printed, unless the entry transforms the number.
    if not {"format", "scale", "round", "offset"} & set(entry) and reduce in ("first", "last"):
        return str(REDUCERS[reduce](values))
    try:
        numbers = [float(str(v).replace(",", "")) for v in values]
    except ValueError:
        return f"<not a number: {values[0]!r}>"
    x = (REDUCERS[reduce](numbers) + float(entry.get("offset", 0))) * float(entry.get("scale", 1))
    if "round" in entry:  # round: -2 rounds to hundreds ("~8,800")
        x = round(x, int(entry["round"]))
    spec = entry.get("format", "")
    if spec.endswith(","):  # thousands separator with no decimals: "8,000"
        return format(round(x), ",")
    if spec == "·10":  # one significant digit as the docs write it: 3·10⁻⁴
        exponent = math.floor(math.log10(abs(x))) if x else 0
        mantissa = round(x / 10**exponent)
        if abs(mantissa) == 10:
            mantissa, exponent = mantissa // 10, exponent + 1
        return f"{mantissa}·10" + str(exponent).translate(SUPERSCRIPTS)
    if not spec:
        return f"{x:g}" if not float(x).is_integer() else str(int(x))
    out = format(x, spec)
    # The docs write a minus sign as "−" (U+2212); an entry that expects one gets one.
    return out.replace("-", "−") if "−" in entry["expect"] else out


class Runner:
    """Runs each distinct command once, in its own scratch folder (its cwd and {out})."""

    def __init__(self, binary, scratch):
        self.binary = binary
        self.scratch = scratch
        self.done = {}

    def run(self, cmd, allowed):
        out = tempfile.mkdtemp(dir=self.scratch)
        shell = cmd.format(platoon=shlex.quote(self.binary), repo=shlex.quote(ROOT),
                           out=shlex.quote(out))
        p = subprocess.run(shell, shell=True, cwd=out, capture_output=True, text=True)
        if p.returncode not in allowed:
            return out, p, f"exit {p.returncode} (allowed {sorted(allowed)}): {p.stderr.strip()[-400:]}"
        return out, p, None


def read_values(entry, out, proc):
    if "json" in entry:
        file_name, _, path = entry["json"].partition(":")
        with open(os.path.join(out, file_name), encoding="utf-8") as f:
            return json_values(json.load(f), path)
    source = entry.get("read", "stdout")
    if source == "stdout":
        text = proc.stdout
    elif source == "stderr":
        text = proc.stderr
    else:
        with open(os.path.join(out, source), encoding="utf-8") as f:
            text = f.read()
    return re.findall(entry["match"], text)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--binary", default=os.path.join(ROOT, "build", "release", "cli", "platoon"))
    ap.add_argument("--table", default=TABLE)
    ap.add_argument("--fast", action="store_true", help="only the entries marked fast")
    ap.add_argument("--only", nargs="+", metavar="ID")
    ap.add_argument("--list", action="store_true")
    ap.add_argument("--quotes", action="store_true",
                    help="only check that every quote is still in its document (no commands run)")
    ap.add_argument("-j", "--jobs", type=int, default=2)
    a = ap.parse_args()
    try:
        table = load_table(a.table)
    except (TableError, OSError) as err:
        print(f"check_docs: {err}", file=sys.stderr)
        return 2
    if a.only:
        unknown = set(a.only) - {e["id"] for e in table}
        if unknown:
            print(f"check_docs: --only: unknown id(s) {sorted(unknown)}", file=sys.stderr)
            return 2
        table = [e for e in table if e["id"] in a.only]
    if a.fast:
        table = [e for e in table if e.get("fast")]
    if a.list:
        for e in table:
            print(f"{e['id']:40s} {e['doc']:32s} {e['expect']!r:>14}  {e['run']}")
        return 0
    if a.jobs < 1:
        print("check_docs: --jobs: must be at least 1", file=sys.stderr)
        return 2
    if not a.quotes and (not os.path.isfile(a.binary) or not os.access(a.binary, os.X_OK)):
        print(f"check_docs: --binary: {a.binary} is not an executable (build it first: "
              "cmake --build --preset release)", file=sys.stderr)
        return 2

    failures = []
    internal = False
    docs = {}
    for e in table:  # 1 and 2: the table still quotes the docs
        path = os.path.join(ROOT, e["doc"])
        if path not in docs:
            try:
                with open(path, encoding="utf-8") as f:
                    docs[path] = normalised(f.read())
            except OSError as err:
                print(f"check_docs: {e['id']}.doc: {err}", file=sys.stderr)
                return 2
        if normalised(e["quote"]) not in docs[path]:
            failures.append((e, "the document no longer contains the quote"))

    if a.quotes:
        for e, why in failures:
            print(f"MISMATCH {e['id']} ({e['doc']}): {why}\n  quote: {e['quote']}", file=sys.stderr)
        print(f"{len(table) - len(failures)} of {len(table)} quotes found in their documents")
        return 3 if failures else 0
    scratch = tempfile.mkdtemp(prefix="check-docs-")
    try:
        runner = Runner(os.path.abspath(a.binary), scratch)
        commands = {}
        for e in table:
            allowed = frozenset(e.get("exit", [0, 3]))
            commands.setdefault((e["run"], allowed), []).append(e)
        with concurrent.futures.ThreadPoolExecutor(a.jobs) as pool:
            futures = {pool.submit(runner.run, cmd, allowed): entries
                       for (cmd, allowed), entries in commands.items()}
            for fut in concurrent.futures.as_completed(futures):
                out, proc, error = fut.result()
                for e in futures[fut]:
                    if error:
                        failures.append((e, error))
                        internal = True
                        continue
                    try:
                        got = render(e, read_values(e, out, proc))
                    except (OSError, KeyError, IndexError, ValueError, json.JSONDecodeError) as err:
                        got = f"<cannot read: {err}>"
                    ok = got == e["expect"]
                    print(f"{'ok  ' if ok else 'FAIL'} {e['id']:40s} expected {e['expect']!r:>12}"
                          f"  got {got!r}", flush=True)
                    if not ok:
                        failures.append((e, f"the command prints {got!r}, the doc {e['expect']!r}"))
    finally:
        shutil.rmtree(scratch, ignore_errors=True)

    for e, why in failures:
        print(f"\nMISMATCH {e['id']} ({e['doc']}): {why}\n  quote: {e['quote']}\n  run:   {e['run']}",
              file=sys.stderr)
    print(f"\n{len(table) - len({id(e) for e, _ in failures})} of {len(table)} numbers reproduced")
    if failures:
        return 1 if internal else 3
    return 0


if __name__ == "__main__":
    sys.exit(main())
