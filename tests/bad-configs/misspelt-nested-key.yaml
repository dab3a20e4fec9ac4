vehicle:
  seat:
    mass_gk: 80
