solver: {step_s: 0}
