# The 10,000-case soak of docs/verification.md "Soak (issue 28)": random platoons of 2-12
# vehicles on random admissible digraphs, every trigger policy, channel losses and faults
# drawn, 10 s each. scripts/soak.sh runs it on 2 MPI ranks, interrupted and resumed twice,
# against an uninterrupted run.
name: soak
base: soak-base.yaml
cases: 10000
seed: 28
vehicles: {count: [2, 12]}
vary:
  trigger.policy: {values: [self, self+guard, event, periodic]}
  trigger.s_sigma: [0.05, 0.2]
  trigger.s_D: [0.03, 0.1]
  channel.loss: {values: [none, bernoulli]}
  channel.loss_probability: [0, 0.3]
  faults.radio_outages[0].start: [0, 4.9]
  faults.sensor_dropouts[0].end: [2.1, 4]
  faults.sensor_spikes[0].probability: [0, 0.05]
  faults.force_pulses[0].start: [0, 6.9]
