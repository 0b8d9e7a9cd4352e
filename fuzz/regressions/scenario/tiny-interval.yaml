trigger: {T_max: 1e-12}
