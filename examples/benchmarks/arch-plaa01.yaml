# ARCH-COMP Platoon PLAA01, the networked variant: arbitrary switching as four loss windows (here PLAD01's two, and two past the horizon)
# Written by scripts/arch_platoon.py (docs/benchmarks-external.md); do not edit.
base: lti-cacc
name: arch-plaa01
duration: 20
reference:
  x:
    p0: 0
    v0: 30
    segments:  # the leader's input u: 0 for 1 s, -9 m/s^2 for 2 s, +1 m/s^2 for 8 s, then 0
      - {kind: hold, duration: 1}
      - {kind: ramp, duration: 2, v_end: 12}
      - {kind: ramp, duration: 8, v_end: 20}
vehicles:
  - {mass: 1800, mass_actuator: 1800, c_r: 0, cda: 0, p0: [0, 0], v0: [30, 0], p_hat0: [0, 0], v_hat0: [30, 0], delta: [0, 0]}
  - {mass: 1800, mass_actuator: 1800, c_r: 0, cda: 0, p0: [-50, 0], v0: [30, 0], p_hat0: [-50, 0], v_hat0: [30, 0], delta: [-50, 0]}
  - {mass: 1800, mass_actuator: 1800, c_r: 0, cda: 0, p0: [-100, 0], v0: [30, 0], p_hat0: [-100, 0], v_hat0: [30, 0], delta: [-100, 0]}
  - {mass: 1800, mass_actuator: 1800, c_r: 0, cda: 0, p0: [-150, 0], v0: [30, 0], p_hat0: [-150, 0], v_hat0: [30, 0], delta: [-150, 0]}
topology:
  kind: explicit
  edges:
    - {from: 0, to: 1}
    - {from: 1, to: 2}
    - {from: 3, to: 2}
    - {from: 4, to: 2}
    - {from: 1, to: 3}
    - {from: 2, to: 3}
    - {from: 4, to: 3}
    - {from: 1, to: 4}
    - {from: 2, to: 4}
    - {from: 3, to: 4}
channel: {delay: 0}
trigger: {policy: periodic, T_p: 0.01}
controller:
  family: lti
  lti:
    K:
      - [0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
      - [0, 0, 0, 0, 0, 0, 0, 0, -3.5754, 0.6256, -0.0644, -0.045, 0.1942, -0.3626, -0.0946, 1.605, 4.868, 0]
      - [0, 0, 0, 0.8718, 3.814, 0, -0.8718, -3.814, -0.0754, 0, 0, -3.2396, 0.595, -0.1294, -0.0796, 1.1936, 3.6258, 0]
      - [0, 0, 0, 0.7132, 3.573, 0, 0.134, -0.3162, -0.0964, -0.8472, -3.2568, -0.0876, 0, 0, -3.1356, 1.2726, 3.072, 0]
    rates: [[0, 1, 1, 1]]
    h: 0
    timeout: 0.015  # a packet older than 1.5 T_p: its link is down
    lateral: 0
metrics:
  min_distance: 5
  bounds:
    - {name: BND50-e1, terms: [{signal: spacing_error, vehicle: 2}], lo: -50, start: 0, end: 20}
    - {name: BND50-e2, terms: [{signal: spacing_error, vehicle: 3}], lo: -50, start: 0, end: 20}
    - {name: BND50-e3, terms: [{signal: spacing_error, vehicle: 4}], lo: -50, start: 0, end: 20}
    - {name: BND42-e1, terms: [{signal: spacing_error, vehicle: 2}], lo: -42, start: 0, end: 20}
    - {name: BND42-e2, terms: [{signal: spacing_error, vehicle: 3}], lo: -42, start: 0, end: 20}
    - {name: BND42-e3, terms: [{signal: spacing_error, vehicle: 4}], lo: -42, start: 0, end: 20}
    - {name: BND30-e1, terms: [{signal: spacing_error, vehicle: 2}], lo: -30, start: 0, end: 20}
    - {name: BND30-e2, terms: [{signal: spacing_error, vehicle: 3}], lo: -30, start: 0, end: 20}
    - {name: BND30-e3, terms: [{signal: spacing_error, vehicle: 4}], lo: -30, start: 0, end: 20}
faults:
  link_outages:
    - {from: 1, to: 2, start: 5, end: 10}
    - {from: 3, to: 2, start: 5, end: 10}
    - {from: 4, to: 2, start: 5, end: 10}
    - {from: 1, to: 3, start: 5, end: 10}
    - {from: 2, to: 3, start: 5, end: 10}
    - {from: 4, to: 3, start: 5, end: 10}
    - {from: 1, to: 2, start: 15, end: 20}
    - {from: 3, to: 2, start: 15, end: 20}
    - {from: 4, to: 2, start: 15, end: 20}
    - {from: 1, to: 3, start: 15, end: 20}
    - {from: 2, to: 3, start: 15, end: 20}
    - {from: 4, to: 3, start: 15, end: 20}
    - {from: 1, to: 2, start: 30, end: 31}
    - {from: 3, to: 2, start: 30, end: 31}
    - {from: 4, to: 2, start: 30, end: 31}
    - {from: 1, to: 3, start: 30, end: 31}
    - {from: 2, to: 3, start: 30, end: 31}
    - {from: 4, to: 3, start: 30, end: 31}
    - {from: 1, to: 2, start: 40, end: 41}
    - {from: 3, to: 2, start: 40, end: 41}
    - {from: 4, to: 2, start: 40, end: 41}
    - {from: 1, to: 3, start: 40, end: 41}
    - {from: 2, to: 3, start: 40, end: 41}
    - {from: 4, to: 3, start: 40, end: 41}
