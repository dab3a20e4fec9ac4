vehicle:
  rear:
    tire: {footprint_m: 1.5}
