vehicle:
  front:
    tire: {diameter_m: 0}
