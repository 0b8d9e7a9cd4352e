name: h
base: lti-cacc
set: ['faults.link_outages=[{from: 1, to: 2, start: 5, end: 6}]']
claim: C6
evaluations: 30
search: {global: 10, starts: 1, local: sbplx}
outages:
  - {entries: [0], start: [2, 8], length: [0.1, 4]}
