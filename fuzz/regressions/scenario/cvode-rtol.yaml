integrator: {kind: cvode, rtol: 5e-324}
