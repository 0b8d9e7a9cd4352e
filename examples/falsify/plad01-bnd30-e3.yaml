# As plad01-bnd30.yaml, on the third follower's e_3 (docs/falsify.md): its reachable minimum,
# -9.41 m, is reached late (t = 19.0 s), and the objective (a minimum over time) has local
# minima at other instants that a small budget ends in.
name: plad01-bnd30-e3
base: ../benchmarks/arch-plad01.yaml
set: [measurement.T=0.01, integrator.h_max=0.01]
claim: bounds
target: BND30-e3
seed: 1
evaluations: 2000
search: {global: 200, starts: 4, local: bobyqa}
leader: {axis: x, start: 0, end: 20, pieces: 40, lo: -9, hi: 1}
