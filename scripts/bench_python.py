#!/usr/bin/env python3
"""The Python module's overhead (docs/benchmarks.md "Python"), by interleaved rounds.

Each round runs, back to back: (A) the C++ benchmark of the same run, BM_LinearRunWithSummary
(`linear`/rk4 50 s with the metrics sink and summary.json, what platoon.run(record=False)
returns), one run per repetition; (B) platoon.run(linear, record=False) the same number of
times; (C) platoon.run(linear, record=True). Prints the median and minimum per run of each, the
ratio B/A and the cost of recording C - B, and writes every sample to --json.

    PYTHONPATH=build/release/python python3 scripts/bench_python.py \
        --bench build/release/bench/platoon_bench --rounds 7 --json docs/bench/python.json
"""
import argparse
import datetime
import json
import platform
import statistics
import subprocess
import time

import platoon


def cpp_runs(bench, n):
    out = subprocess.run(
        [bench, "--benchmark_filter=BM_LinearRunWithSummary", f"--benchmark_repetitions={n}",
         "--benchmark_min_time=0.000001", "--benchmark_format=json"],
        check=True, capture_output=True, text=True).stdout
    runs = [b for b in json.loads(out)["benchmarks"] if b.get("run_type") == "iteration"]
    # real_time per iteration, in the benchmark's unit (ms).
    return [b["real_time"] / 1e3 for b in runs]


def python_runs(s, n, record):
    times = []
    for _ in range(n):
        t = time.perf_counter()
        platoon.run(s, record=record)
        times.append(time.perf_counter() - t)
    return times


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--bench", required=True, help="the platoon_bench binary")
    ap.add_argument("--rounds", type=int, default=7)
    ap.add_argument("--per-round", type=int, default=5, help="runs of each kind per round")
    ap.add_argument("--json", help="write every sample here")
    args = ap.parse_args()
    s = platoon.scenario("linear")
    platoon.run(s)  # warm: the first run pays the page faults of a fresh process
    samples = {"cpp": [], "py_no_record": [], "py_record": []}
    rounds = []
    for r in range(args.rounds):
        a = cpp_runs(args.bench, args.per_round)
        b = python_runs(s, args.per_round, False)
        c = python_runs(s, args.per_round, True)
        samples["cpp"] += a
        samples["py_no_record"] += b
        samples["py_record"] += c
        rounds.append({"cpp": statistics.median(a), "py_no_record": statistics.median(b),
                       "py_record": statistics.median(c)})
        print(f"round {r + 1}: C++ {rounds[-1]['cpp'] * 1e3:.1f} ms, Python "
              f"{rounds[-1]['py_no_record'] * 1e3:.1f} ms, recorded {rounds[-1]['py_record'] * 1e3:.1f} ms",
              flush=True)

    def med(k):
        return statistics.median(samples[k]) * 1e3

    def lo(k):
        return min(samples[k]) * 1e3

    ratio = statistics.median(x["py_no_record"] / x["cpp"] for x in rounds)
    record = statistics.median(x["py_record"] - x["py_no_record"] for x in rounds) * 1e3
    print(f"\n{args.rounds} interleaved rounds x {args.per_round} runs, {platform.node()}, "
          f"{datetime.date.today()}")
    print("| run | median [ms] | min [ms] |\n|---|---|---|")
    for k, label in (("cpp", "C++ BM_LinearRunWithSummary"),
                     ("py_no_record", "platoon.run(linear, record=False)"),
                     ("py_record", "platoon.run(linear, record=True)")):
        print(f"| {label} | {med(k):.1f} | {lo(k):.1f} |")
    print(f"\nPython / C++: median per-round ratio {ratio:.3f}, ratio of minima "
          f"{lo('py_no_record') / lo('cpp'):.3f}")
    print(f"recording 50 s (trajectories, events, formation as NumPy): median per-round "
          f"+{record:.1f} ms, difference of minima +{lo('py_record') - lo('py_no_record'):.1f} ms")
    if args.json:
        with open(args.json, "w") as f:
            json.dump({"date": str(datetime.date.today()), "machine": platform.node(),
                       "rounds": rounds, "samples_s": samples}, f, indent=1)


if __name__ == "__main__":
    main()
