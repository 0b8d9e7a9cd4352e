name: lti-cacc
duration: 30
seed: 1
reference:
  x:
    p0: 0
    v0: 20
    segments:
      - {kind: hold, duration: 5}
      - {kind: ramp, duration: 5, v_end: 25}
      - {kind: hold, duration: 10}
      - {kind: ramp, duration: 4, v_end: 17}
  y:
    p0: 0
    v0: 0
    segments:
      []
vehicles:
  - {mass: 1800, mass_actuator: 1800, c_r: 0, cda: 0, p0: [0, 0], v0: [20, 0], p_hat0: [0, 0], v_hat0: [20, 0], delta: [0, 0]}
  - {mass: 1800, mass_actuator: 1800, c_r: 0, cda: 0, p0: [-20, 0], v0: [20, 0], p_hat0: [-20, 0], v_hat0: [20, 0], delta: [-10, 0]}
  - {mass: 1800, mass_actuator: 1800, c_r: 0, cda: 0, p0: [-40, 0], v0: [20, 0], p_hat0: [-40, 0], v_hat0: [20, 0], delta: [-20, 0]}
  - {mass: 1800, mass_actuator: 1800, c_r: 0, cda: 0, p0: [-60, 0], v0: [20, 0], p_hat0: [-60, 0], v_hat0: [20, 0], delta: [-30, 0]}
topology:
  kind: predecessor
  edges:
    []
  random:
    extra_edge_probability: 0.2
    pin_probability: 0.2
    seed: 1
plant:
  kind: point-mass
  g: 9.81
  rho: 1.225
  k_y: 0
  disturbance:
    ax1: 0
    wx1: 0.4
    ax2: 0
    wx2: 2.1
    ay: 0
    wy: 0.3
    phase_step: 0
  saturate: false
  u_max: [10, 10]
  rate_limit: false
  du_max: [50, 50]
measurement:
  T: 0.001
  zeta_bar: 0
observer:
  innovation: own
controller:
  family: lti
  udot_step: 0.0001
  lti:
    K:
      - [0.2, 0.7, 1, -0.2, -0.7, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
      - [0, 0, 0, 0, 0, 2, 0, -0.2, -0.7, 0, 0, 0, 0, 0, 0, 0.4, 1.4, -2]
      - [0, 0, 0, 0, 0, 0, 0, 0, 2, 0, -0.2, -0.7, 0, 0, 0, 0.4, 1.4, -2]
      - [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 2, 0, -0.2, -0.7, 0.4, 1.4, -2]
    rate: 0
    rates:
      - [0, 1, 1, 1]
    timeout: 1000000000
    lateral: 1
    h: 0.5
trigger:
  policy: periodic
  timing: continuous
  s_sigma: 0.1
  s_D: 0.05
  s_Lambda: 1
  T_max: 0.2
  T_p: 0.01
channel:
  delay: 0.02
  jitter: 0
  loss: none
  loss_probability: 0
  p_good_to_bad: 0.01
  p_bad_to_good: 0.3
  loss_good: 0
  loss_bad: 1
integrator:
  kind: rk4
  h_max: 0.001
  method: adams
  rtol: 1e-08
  atol: 1e-10
metrics:
  settle_fraction: 0.3
  record_interval: 0.01
  spacing_uub: 0.5
  lateral_uub: 0.1
  min_distance: 5
  divergence_bound: 1000
faults:
  {}
