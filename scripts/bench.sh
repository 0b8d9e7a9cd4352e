#!/usr/bin/env bash
# Full benchmark run (not part of CI): every suite with repetitions, results as JSON, and the
# scaling plot (ns per vehicle-sample against N, log-log). Usage: scripts/bench.sh [OUTDIR]
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/bench}
mkdir -p "$out"
bench=build/release/bench/platoon_bench
[ -x "$bench" ] || { cmake --preset release && cmake --build --preset release; }

# Micro-benchmarks: 5 repetitions, median/mean/stddev reported (the machine may be noisy).
"$bench" --benchmark_filter='BM_(Trigger|VehicleRhs|QueueHold)' --benchmark_repetitions=5 \
  --benchmark_report_aggregates_only=true --benchmark_out="$out/micro.json" --benchmark_out_format=json
# Whole runs, then scaling (one iteration each: a 10,000-vehicle second takes ~20-30 s). The
# scaling CSV feeds the plot; CSV needs the same counters in every row, hence two runs.
"$bench" --benchmark_filter='BM_LinearScenario' --benchmark_out="$out/linear.json" --benchmark_out_format=json
"$bench" --benchmark_filter='BM_Scaling' --benchmark_out="$out/scaling.json" --benchmark_out_format=json \
  --benchmark_format=csv > "$out/runs.csv"

# N, ns per vehicle-sample, bytes per vehicle for each topology, from the CSV's counter columns.
awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) { h = $i; gsub(/"/, "", h); col[h] = i }; next }
         /BM_Scaling\/random:[01]\/N:[0-9]+\/iterations:1"?,/ {
           match($1, /N:[0-9]+/); n = substr($1, RSTART + 2, RLENGTH - 2)
           topo = ($1 ~ /random:1/) ? "random" : "chain"
           print topo, n, $col["ns_per_vehicle_sample"], $col["bytes_per_vehicle"] }' "$out/runs.csv" > "$out/scaling.dat"

if command -v gnuplot > /dev/null; then
  gnuplot <<GP
set terminal pngcairo size 900,600 font ',11'
set output '$out/scaling.png'
set logscale xy
set grid
set xlabel 'vehicles N'
set ylabel 'ns per vehicle-sample (1 simulated s, RK4)'
set title 'platoon scaling: cost per vehicle per 1 ms sample'
set key top left
plot '< grep ^chain $out/scaling.dat' using 2:3 with linespoints pt 7 title 'predecessor chain', \
     '< grep ^random $out/scaling.dat' using 2:3 with linespoints pt 5 title 'random admissible digraph', \
     500 with lines dt 2 lc 'red' title 'target 500 ns'
GP
  echo "wrote $out/scaling.png"
fi
echo "wrote $out/micro.json, $out/linear.json, $out/scaling.json, $out/scaling.dat"
