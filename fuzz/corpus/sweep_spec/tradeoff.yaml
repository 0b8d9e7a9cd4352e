# A small random-topology sweep (docs/sweeps.md, docs/python.md): 24 platoons of 3 to 6 vehicles
# on random admissible digraphs, 5 s each, the trigger constants drawn from ranges and two
# self-triggered policies. `platoon sweep examples/sweeps/tradeoff.yaml` or
# examples/python/sweep_tradeoff.py (triggering ratio against tracking error).
name: tradeoff
base: linear
cases: 24
seed: 3
vehicles: {count: [3, 6]}
vary:
  duration: {values: [5]}
  metrics.t_settle: {values: [2.5]}
  trigger.s_sigma: [0.02, 0.3]
  trigger.s_D: [0.001, 0.05]
  trigger.policy: {values: [self, self+guard]}
