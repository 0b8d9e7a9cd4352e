name: g
base: linear
set: [duration=5, metrics.t_settle=2]
claim: C1
seed: 7
evaluations: 20
search: {global: 20, starts: 0}
vary:
  trigger.s_sigma: [0.05, 0.3]
  trigger.s_D: [0.01, 0.2]
