# Issue 26's property: over random linear loops under `event`, no measured inter-event interval
# is below its certified bound, and how tight the bound is (docs/certification.md, "A certified
# minimum inter-event time"). Each case is examples/certify/event-lti.yaml with random gains
# (AV1's speed damping, AV2's and AV3's gap, gap-rate and speed gains: every draw a stable loop),
# masses (the input gain m_hat/m), trigger constants, sample period and leader profile.
#   platoon sweep examples/sweeps/event-certified.yaml --out out/event-certified
name: event-certified
base: ../certify/event-lti.yaml
cases: 1000
seed: 1
certify: 0.02
claims: [C1, C2]
vary:
  controller.lti.K[0][4]: [-3, -1]
  controller.lti.K[1][12]: [0.3, 3]
  controller.lti.K[1][13]: [0.5, 3]
  controller.lti.K[1][7]: [-1.5, 0]
  controller.lti.K[2][12]: [0.3, 3]
  controller.lti.K[2][13]: [0.5, 3]
  controller.lti.K[2][10]: [-1.5, 0]
  vehicles[0].mass: [1500, 2200]
  vehicles[1].mass: [1500, 2200]
  vehicles[2].mass: [1500, 2200]
  trigger.s_sigma: [0.05, 0.2]
  trigger.s_D: [0.03, 0.1]
  measurement.T: {values: [0.001, 0.002, 0.005, 0.01]}
  reference.x.v0: [18, 22]
  reference.x.segments[0].duration: [2, 8]
  reference.x.segments[0].v_end: [15, 30]
  duration: {values: [10]}
  metrics.t_settle: {values: [5]}
