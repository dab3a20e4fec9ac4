vehicle:
  battery:
    position_m: {from: 0, to: 10, step: 0.001}
speed_kmh: {from: 1, to: 100, step: 1}
