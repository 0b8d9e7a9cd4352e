base: linear
name: faults
duration: 30
plant: {saturate: true, u_max: [6, 3], rate_limit: true, du_max: [20, 20]}
channel: {delay: 0.02, jitter: 0.01, loss: gilbert-elliott, p_good_to_bad: 0.05, p_bad_to_good: 0.4}
faults:
  link_outages: [{from: 1, to: 2, start: 5, end: 6}]
  radio_outages: [{vehicle: 2, start: 10, end: .inf}]
  sensor_dropouts: [{vehicle: 3, start: 20, end: 20.5}]
  sensor_biases: [{vehicle: 4, bias: [0.2, -0.1], start: 1, end: 2}]
  sensor_spikes: [{vehicle: 2, probability: 0.01, magnitude: 1.0, start: 0, end: .inf}]
  force_pulses: [{vehicle: 1, force: [-9000, 0], start: 25, end: 27}]
