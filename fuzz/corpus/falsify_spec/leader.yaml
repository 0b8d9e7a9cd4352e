name: f
base: linear
claim: C6
evaluations: 50
search: {global: 10, starts: 2, local: cobyla}
leader: {axis: x, start: 20, end: 30, pieces: 5, lo: -1.2, hi: 1}
