vehicle:
  front:
    tire: {footprint_m: 0.15, enveloping: tandem}
