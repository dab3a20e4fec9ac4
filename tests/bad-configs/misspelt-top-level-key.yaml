vehicel:
  wheelbase_m: 2.7
