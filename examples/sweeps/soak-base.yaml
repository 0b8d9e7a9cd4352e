# The soak's base (docs/verification.md "Soak (issue 28)"): `linear` with a fault of every kind
# but link outages (a random digraph need not have the link) on vehicles 1 and 2, which every
# random platoon of the soak has; soak.yaml draws some of their windows and sizes.
base: linear
duration: 10
metrics: {t_settle: 5}
faults:
  radio_outages: [{vehicle: 2, start: 4, end: 5}]
  sensor_dropouts: [{vehicle: 1, start: 2, end: 2.5}]
  sensor_biases: [{vehicle: 2, bias: [0.2, -0.1], start: 1, end: 2}]
  sensor_spikes: [{vehicle: 2, probability: 0.01, magnitude: 1.0, start: 0, end: .inf}]
  force_pulses: [{vehicle: 1, force: [-9000, 0], start: 6, end: 7}]
