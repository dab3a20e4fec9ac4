vehicle:
  wheelbase_m: -2.7
