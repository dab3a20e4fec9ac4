vehicle:
  rear:
    suspension:
      rebound_stop: {clearance_m: 0.08, stiffness_n_m: 200000, exponent: 0.5}
