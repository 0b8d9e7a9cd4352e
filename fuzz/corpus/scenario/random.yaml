base: linear-queue
name: random-topology
seed: 7
topology: {kind: random, random: {extra_edge_probability: 0.3, pin_probability: 0.5}}
trigger: {policy: event, timing: sampled}
integrator: {kind: cvode, method: bdf, rtol: 1e-6, atol: 1e-9}
metrics: {divergence_bound: 500}
