road:
  kind: sine
  height_m: 0.1
