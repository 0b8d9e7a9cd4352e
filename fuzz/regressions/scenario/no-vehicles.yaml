topology: {kind: random, random: {extra_edge_probability: 1}}
vehicles: []
