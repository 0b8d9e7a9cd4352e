name: linear
duration: 50
seed: 1
reference:
  x:
    p0: 50
    v0: 12
    segments:
      - {kind: hold, duration: 25}
      - {kind: quintic, duration: 6, v_end: 6}
  y:
    p0: 5.4
    v0: 0
    segments:
      []
vehicles:
  - {mass: 1800, mass_actuator: 1800, c_r: 0.01, cda: 0.68, p0: [50, 6], v0: [15, 0], p_hat0: [48, 5.5], v_hat0: [14, 0.2], delta: [0, 0]}
  - {mass: 1900, mass_actuator: 1900, c_r: 0.011, cda: 0.72, p0: [39, 5.8], v0: [14.5, 0], p_hat0: [37.5, 5.2], v_hat0: [13.6, 0.1], delta: [-10, 0]}
  - {mass: 1850, mass_actuator: 1850, c_r: 0.012, cda: 0.7, p0: [28.5, 5], v0: [14, 0], p_hat0: [27, 5.6], v_hat0: [13.2, -0.1], delta: [-20, 0]}
  - {mass: 1760, mass_actuator: 1760, c_r: 0.01, cda: 0.66, p0: [18, 6.2], v0: [13.5, 0], p_hat0: [16.8, 5.7], v_hat0: [12.8, 0.15], delta: [-30, 0]}
topology:
  kind: predecessor
  edges:
    []
  random:
    extra_edge_probability: 0.2
    pin_probability: 0.2
    seed: 1
plant:
  g: 9.81
  rho: 1.225
  k_y: 900
  disturbance:
    ax1: 150
    wx1: 0.4
    ax2: 50
    wx2: 2.1
    ay: 80
    wy: 0.3
    phase_step: 0.7853981633974483
  saturate: false
  u_max: [10, 10]
measurement:
  T: 0.001
  zeta_bar: 0.02
observer:
  L1: 20
  L2: 100
controller:
  K1: [1.5, 1]
  K2: [35, 5]
  C1: 8
  C2: 8
  Gamma: 5
  sigma_W: 0.05
  gamma_Theta: 1
  sigma_Theta: 0.1
  epsilon: 0.1
  udot_step: 0.0001
  rbf:
    count: 5
    lo: -12
    hi: 12
    width: 2.5
trigger:
  policy: self
  timing: continuous
  s_sigma: 0.1
  s_D: 0.05
  s_Lambda: 1
  T_max: 0.2
  T_p: 0.001
channel:
  delay: 0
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
  settle_fraction: 0.3  # t_settle = 0.3 x duration unless set
  record_interval: 0.01
  spacing_uub: 0.5
  lateral_uub: 0.1
  min_distance: 5
