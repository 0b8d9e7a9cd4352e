# ARCH-COMP Platoon PLAD01 under its spec BND30 on e_1 (docs/falsify.md): the leader's
# acceleration u(t) in [-9, 1] m/s^2, piecewise constant on 40 pieces of 0.5 s, searched for the
# one that brings the first follower's spacing error e_1 lowest. JuliaReach verifies
# e_1 >= -30 m for every such input (docs/benchmarks-external.md): a sound falsifier finds no
# violation, and its worst e_1 is compared there with the reachable minimum, -26.85 m.
# The sensors sample at the packets' period, 10 ms, and RK4 steps 10 ms: an evaluation is ~10x
# cheaper than at the benchmark file's 1 ms, and the worst e_1 found moves by 6 mm.
name: plad01-bnd30
base: ../benchmarks/arch-plad01.yaml
set: [measurement.T=0.01, integrator.h_max=0.01]
claim: bounds
target: BND30-e1
seed: 1
evaluations: 2000
search: {global: 200, starts: 4, local: bobyqa}
leader: {axis: x, start: 0, end: 20, pieces: 40, lo: -9, hi: 1}
