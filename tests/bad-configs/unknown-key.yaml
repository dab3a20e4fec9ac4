vehicle:
  wheelbase: 2.7
