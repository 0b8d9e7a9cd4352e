name: cacc-string
duration: 100
seed: 1
reference:
  x:
    p0: 0
    v0: 20
    segments:
      - {kind: hold, duration: 5}
      - {kind: sine, duration: 1000000, amplitude: 1, omega: 0.5}
  y:
    p0: 0
    v0: 0
    segments:
      []
vehicles:
  - {mass: 1800, mass_actuator: 1800, c_r: 0.01, cda: 0.68, p0: [0, 0], v0: [20, 0], p_hat0: [0, 0], v_hat0: [20, 0], delta: [0, 0]}
  - {mass: 1800, mass_actuator: 1800, c_r: 0.01, cda: 0.68, p0: [-20, 0], v0: [20, 0], p_hat0: [-20, 0], v_hat0: [20, 0], delta: [-10, 0]}
  - {mass: 1800, mass_actuator: 1800, c_r: 0.01, cda: 0.68, p0: [-40, 0], v0: [20, 0], p_hat0: [-40, 0], v_hat0: [20, 0], delta: [-20, 0]}
  - {mass: 1800, mass_actuator: 1800, c_r: 0.01, cda: 0.68, p0: [-60, 0], v0: [20, 0], p_hat0: [-60, 0], v_hat0: [20, 0], delta: [-30, 0]}
  - {mass: 1800, mass_actuator: 1800, c_r: 0.01, cda: 0.68, p0: [-80, 0], v0: [20, 0], p_hat0: [-80, 0], v_hat0: [20, 0], delta: [-40, 0]}
  - {mass: 1800, mass_actuator: 1800, c_r: 0.01, cda: 0.68, p0: [-100, 0], v0: [20, 0], p_hat0: [-100, 0], v_hat0: [20, 0], delta: [-50, 0]}
  - {mass: 1800, mass_actuator: 1800, c_r: 0.01, cda: 0.68, p0: [-120, 0], v0: [20, 0], p_hat0: [-120, 0], v_hat0: [20, 0], delta: [-60, 0]}
  - {mass: 1800, mass_actuator: 1800, c_r: 0.01, cda: 0.68, p0: [-140, 0], v0: [20, 0], p_hat0: [-140, 0], v_hat0: [20, 0], delta: [-70, 0]}
topology:
  kind: predecessor
  edges:
    []
  random:
    extra_edge_probability: 0.2
    pin_probability: 0.2
    seed: 1
plant:
  kind: linear-lag
  tau: 0.1
  g: 9.81
  rho: 1.225
  k_y: 900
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
  L1: 20
  L2: 100
  innovation: own
controller:
  family: cacc
  cacc:
    k_p: 0.2
    k_d: 0.7
    h: 0.5
    lane_kp: 1
    lane_kd: 2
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
  settle_fraction: 0.4  # t_settle = 0.4 x duration unless set
  record_interval: 0.01
  spacing_uub: 0.5
  lateral_uub: 0.1
  min_distance: 5
  divergence_bound: 1000
faults:
  link_outages:
    []
  radio_outages:
    []
  sensor_dropouts:
    []
  sensor_biases:
    []
  sensor_spikes:
    []
  force_pulses:
    []
