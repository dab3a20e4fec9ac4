vehicle:
  chassis: {mass_kg: 0}
