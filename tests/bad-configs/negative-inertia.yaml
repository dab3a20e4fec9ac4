vehicle:
  chassis: {pitch_inertia_kg_m2: -10}
