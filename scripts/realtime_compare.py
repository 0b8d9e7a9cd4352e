#!/usr/bin/env python3
"""platoon's wake-up lateness against cyclictest's (docs/realtime.md), back to back.

Each round runs `cyclictest -m -p P -i 1000 -l L -h 10000` (a 1 ms timer, SCHED_FIFO priority
P, memory locked), then `platoon run linear --realtime 1 --rt-priority P --mlock` for the same
L milliseconds under each policy given; rounds alternate so that both see the same machine.
platoon's comparable number is the lateness of its `sample` events: each is the first event
of its millisecond, reached by an absolute clock_nanosleep like cyclictest's timer. Both
histograms have 1 µs bins; the percentiles are bin lower edges for both.

    python3 scripts/realtime_compare.py [--rounds 3] [--loops 10000] [--priority 80] [--cpu C]

Needs rt-tests (cyclictest; `apt-get install rt-tests`) and the privilege to use SCHED_FIFO
(root, or CAP_SYS_NICE); prints a markdown table.
"""
import argparse
import json
import os
import shutil
import statistics
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def stats(counts):
    """(n, min, mean, p50, p99, max) of a {µs: count} histogram."""
    n = sum(counts.values())
    if n == 0:
        return None
    keys = sorted(counts)

    def pct(q):
        rank, seen = int(q * (n - 1)) + 1, 0
        for k in keys:
            seen += counts[k]
            if seen >= rank:
                return k
        return keys[-1]

    return n, keys[0], sum(k * c for k, c in counts.items()) / n, pct(0.5), pct(0.99), keys[-1]


def cyclictest(args, work, r):
    hist = os.path.join(work, f"ct{r}.hist")
    cmd = ["cyclictest", "-m", "-p", str(args.priority), "-i", "1000", "-l", str(args.loops),
           "-q", "-h", "10000", f"--histfile={hist}"]
    if args.cpu is not None:
        cmd += ["-a", str(args.cpu)]
    subprocess.run(cmd, check=True, capture_output=True)
    counts = {}
    for line in open(hist):
        f = line.split()
        if len(f) >= 2 and not line.startswith("#") and f[0].isdigit() and int(f[1]) > 0:
            counts[int(f[0])] = int(f[1])
    return stats(counts)


def platoon(args, work, r, policy):
    out = os.path.join(work, f"pl-{policy}-{r}")
    cmd = [args.binary, "run", "linear", "--set", f"duration={args.loops / 1000:g}",
           "--set", "metrics.t_settle=0", "--set", f"trigger.policy={policy}",
           "--realtime", "1", "--rt-priority", str(args.priority), "--mlock", "--out", out, "-q"]
    if args.cpu is not None:
        cmd += ["--cpu", str(args.cpu)]
    p = subprocess.run(cmd, capture_output=True, text=True)
    if p.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)} exited {p.returncode}: {p.stderr}")
    d = json.load(open(os.path.join(out, "realtime.json")))
    if d["warnings"]:
        print("realtime_compare.py: platoon: " + "; ".join(d["warnings"]), file=sys.stderr)
    h = d["histograms"]["lateness_by_kind"]["sample"]
    w = h["bin_width_ns"]
    counts = {b[0] // w: b[1] for b in h["bins"]}
    if h["overflow"]:
        counts[h["overflow_from_ns"] // w] = h["overflow"]
    return stats(counts), d["deadline_misses"], d["trigger_compute"]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--loops", type=int, default=10000, help="1 ms periods per run")
    ap.add_argument("--priority", type=int, default=80)
    ap.add_argument("--cpu", type=int)
    ap.add_argument("--policies", default="self,periodic")
    ap.add_argument("--binary", default=os.path.join(ROOT, "build/release/cli/platoon"))
    a = ap.parse_args()
    if shutil.which("cyclictest") is None:
        print("realtime_compare.py: cyclictest not found (apt-get install rt-tests)", file=sys.stderr)
        return 2
    if not (1 <= a.priority <= 99) or a.rounds < 1 or a.loops < 100:
        print("realtime_compare.py: --priority in [1, 99], --rounds >= 1, --loops >= 100", file=sys.stderr)
        return 2
    policies = a.policies.split(",")
    rows = []
    with tempfile.TemporaryDirectory() as work:
        for r in range(a.rounds):
            rows.append(("cyclictest", r, cyclictest(a, work, r), None, None))
            for pol in policies:
                s, misses, compute = platoon(a, work, r, pol)
                rows.append((f"platoon `{pol}` samples", r, s, misses, compute))
            print(f"realtime_compare.py: round {r + 1}/{a.rounds} done", file=sys.stderr)
    print(f"| who | round | n | min µs | mean µs | p50 µs | p99 µs | max µs | deadline misses | "
          f"trigger compute p50 / p99 / max µs |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for who, r, s, misses, compute in rows:
        c = "" if compute is None else (f"{compute['p50_ns'] / 1000:.1f} / {compute['p99_ns'] / 1000:.1f} / "
                                        f"{compute['max_ns'] / 1000:.0f}")
        print(f"| {who} | {r + 1} | {s[0]} | {s[1]} | {s[2]:.1f} | {s[3]} | {s[4]} | {s[5]} | "
              f"{'' if misses is None else misses} | {c} |")
    print()
    for who in ["cyclictest"] + [f"platoon `{p}` samples" for p in policies]:
        p99 = [s[4] for w, _, s, _, _ in rows if w == who]
        print(f"- {who}: median p99 over the rounds {statistics.median(p99)} µs, min {min(p99)} µs")
    return 0


if __name__ == "__main__":
    sys.exit(main())
