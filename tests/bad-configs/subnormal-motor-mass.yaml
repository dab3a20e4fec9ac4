vehicle:
  front: {motor: {mass_kg: 1.0e-310}}
