control:
  law: skyhook
  c_min: 2000
  c_max: 800
