#!/usr/bin/env bash
# Interleaved A/B of one Google Benchmark between two builds (the machine is noisy: rounds
# alternate A and B, and the median and the minimum of the rounds are compared).
# Usage: scripts/ab_bench.sh BENCH_A BENCH_B FILTER [ROUNDS] [COUNTER]
#   COUNTER: a user counter to compare instead of real time (e.g. ns_per_vehicle_sample).
# Prints one line per round and a summary; raw JSON lines go to stdout prefixed with "raw".
set -euo pipefail
a=$1 b=$2 filter=$3 rounds=${4:-9} counter=${5:-}
one() {
  "$1" --benchmark_filter="$filter" --benchmark_format=json 2>/dev/null |
    python3 -c "import json,sys; b=json.load(sys.stdin)['benchmarks'][0]; c='$counter'; print(b[c] if c else b['real_time'])"
}
ra=() rb=()
for r in $(seq "$rounds"); do
  x=$(one "$a"); y=$(one "$b")
  ra+=("$x") rb+=("$y")
  echo "round $r: A $x  B $y"
done
python3 - "${ra[*]}" "${rb[*]}" <<'PY'
import statistics, sys
a = [float(v) for v in sys.argv[1].split()]
b = [float(v) for v in sys.argv[2].split()]
ratios = [y / x for x, y in zip(a, b)]
print(f"A median {statistics.median(a):.4g} min {min(a):.4g}")
print(f"B median {statistics.median(b):.4g} min {min(b):.4g}")
print(f"B/A median of per-round ratios {statistics.median(ratios):.3f}, of minima {min(b) / min(a):.3f}")
PY
