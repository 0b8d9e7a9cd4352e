name: explicit
topology:
  kind: explicit
  edges: [{from: 0, to: 1}, {from: 1, to: 2}, {from: 2, to: 3}, {from: 1, to: 4}]
reference:
  x: {p0: 0, v0: 0, segments: [{kind: quintic, duration: 10, v_end: 20}, {kind: hold, duration: 5}]}
