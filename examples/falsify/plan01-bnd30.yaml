# ARCH-COMP Platoon PLAN01 under BND30 on e_1 (docs/falsify.md): connected until one loss that
# starts at an unknown t_b in [10, 20] and lasts up to 20 s (to the horizon and beyond: a loss
# still on at 20 s is one that persists), searched together with the leader's acceleration u(t)
# in [-9, 1] m/s^2 on 40 pieces of 0.5 s. The six outages of the base (every link into AV2 and
# AV3) move together: one loss of communication.
name: plan01-bnd30
base: ../benchmarks/arch-plan01.yaml
set: [measurement.T=0.01, integrator.h_max=0.01]
claim: bounds
target: BND30-e1
seed: 1
evaluations: 2000
search: {global: 200, starts: 4, local: bobyqa}
leader: {axis: x, start: 0, end: 20, pieces: 40, lo: -9, hi: 1}
outages:
  - {entries: [0, 1, 2, 3, 4, 5], start: [10, 20], length: [0.01, 20]}
