name: triggers
base: linear
cases: 1000
seed: 1
vehicles:
  count: [2, 12]
  extra_edge_probability: 0.15
  pin_probability: 0.2
vary:
  trigger.policy: {values: [self, self+guard, event]}
  trigger.s_sigma: [0.05, 0.2]
  trigger.s_D: [0.03, 0.1]
  channel.loss: {values: [bernoulli]}
  channel.loss_probability: [0, 0.3]
  controller.family: {values: [paper]}
  duration: {values: [10]}
  metrics.t_settle: {values: [5]}
