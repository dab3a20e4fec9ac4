vehicle:
  battery:
    position_m: {from: 3.1, to: -0.4, step: 0.1}
