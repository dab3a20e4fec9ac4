vehicle:
  seat:
    mass_kg: .nan
