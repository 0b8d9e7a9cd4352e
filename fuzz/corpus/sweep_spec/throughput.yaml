# The throughput sweep of docs/sweeps.md "Throughput": `linear`-size cases (4 vehicles, 50 s)
# with metrics only (no recording, no claims), the trigger constants drawn.
#   platoon sweep examples/sweeps/throughput.yaml --out out/throughput -j 2
name: throughput
base: linear
cases: 64
seed: 1
mode: metrics
vary:
  trigger.s_sigma: [0.05, 0.2]
  trigger.s_D: [0.03, 0.1]
