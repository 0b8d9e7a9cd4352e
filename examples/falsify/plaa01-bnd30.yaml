# ARCH-COMP Platoon PLAA01 under BND30 on e_1 (docs/falsify.md): arbitrary switching between the
# connected and the disconnected mode, written as four loss windows of every link into AV2 and
# AV3, each starting anywhere in [0, 20] s and lasting 0.01 to 10 s (overlapping windows are one
# loss), searched together with the leader's acceleration u(t) in [-9, 1] m/s^2 on 40 pieces.
# Four windows are eight switches at most: arbitrary switching within that number.
name: plaa01-bnd30
base: ../benchmarks/arch-plaa01.yaml
set: [measurement.T=0.01, integrator.h_max=0.01]
claim: bounds
target: BND30-e1
seed: 1
evaluations: 2000
search: {global: 200, starts: 4, local: bobyqa}
leader: {axis: x, start: 0, end: 20, pieces: 40, lo: -9, hi: 1}
outages:
  - {entries: [0, 1, 2, 3, 4, 5], start: [0, 20], length: [0.01, 10]}
  - {entries: [6, 7, 8, 9, 10, 11], start: [0, 20], length: [0.01, 10]}
  - {entries: [12, 13, 14, 15, 16, 17], start: [0, 20], length: [0.01, 10]}
  - {entries: [18, 19, 20, 21, 22, 23], start: [0, 20], length: [0.01, 10]}
