# A scenario (not a `certify` spec): three vehicles under `event` with static linear laws on
# their own sensors, for `platoon verify examples/certify/event-lti.yaml --certify`
# (docs/certification.md, "A certified minimum inter-event time"). AV1 tracks the reference,
# u = (r - q1) + 2 (r' - v1); AV2 and AV3 keep a time gap to their predecessor by range sensor,
# u = (g - d_r - 0.5 v_i) + 2 g'. Point-mass plants without resistance, exact samples (zeta_bar 0),
# no packets read: the loop the certified bound covers. The leader ramps from 20 to 25 m/s over
# 5 s, so the bound holds for every leader acceleration in [0, 1] m/s^2.
base: lti-cacc
name: event-lti
duration: 20
metrics: {t_settle: 10}
reference:
  x: {p0: 0, v0: 20, segments: [{kind: ramp, duration: 5, v_end: 25}]}
  y: {p0: 0, v0: 0, segments: []}
vehicles:
  - {mass: 1800, mass_actuator: 1800, c_r: 0, cda: 0, p0: [0.5, 0], v0: [20, 0], p_hat0: [0.5, 0], v_hat0: [20, 0], delta: [0, 0]}
  - {mass: 1800, mass_actuator: 1800, c_r: 0, cda: 0, p0: [-30, 0], v0: [20.3, 0], p_hat0: [-30, 0], v_hat0: [20.3, 0], delta: [-20, 0]}
  - {mass: 1800, mass_actuator: 1800, c_r: 0, cda: 0, p0: [-60.4, 0], v0: [20, 0], p_hat0: [-60.4, 0], v_hat0: [20, 0], delta: [-40, 0]}
topology: {kind: predecessor}
measurement: {T: 0.001, zeta_bar: 0}
channel: {delay: 0}
plant:
  kind: point-mass
  disturbance: {ax1: 0, ax2: 0, ay: 0}
trigger:
  policy: event
controller:
  family: lti
  lti:
    K: [[1, 2, 0, -1, -2, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0],
        [0, 0, 0, 0, 0, 0, 0, -0.5, 0, 0, 0, 0, 1, 2, 0],
        [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, -0.5, 0, 1, 2, 0]]
    rate: 0
    rates: []
    lateral: 0
    h: 0.5
