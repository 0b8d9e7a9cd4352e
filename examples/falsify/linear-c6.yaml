# The paper's NN-adaptive controller (the built-in `linear` scenario, policy self) under C6, the
# safety distance (docs/falsify.md): the leader's acceleration from t = 20 s to 30 s, 5 pieces
# of 2 s within [-1.2, 1] m/s^2 (from 12 m/s: the speed stays >= 0), searched for the
# manoeuvre that brings two vehicles closest. The global phase alone is a random sample of the same inputs, as a sweep draws
# them: the local searches' gain over it is what the search adds.
name: linear-c6
base: linear
claim: C6
seed: 1
evaluations: 200
search: {global: 100, starts: 2, local: bobyqa}
leader: {axis: x, start: 20, end: 30, pieces: 5, lo: -1.2, hi: 1}
