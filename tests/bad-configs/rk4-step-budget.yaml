solver: {method: rk4, step_s: 1.0e-300}
