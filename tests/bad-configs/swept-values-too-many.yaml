speed_kmh: {from: 1, to: 100, step: 0.00011}
vehicle:
  wheelbase_m: {from: 1, to: 100, step: 0.00011}
  seat: {position_m: {from: 0, to: 1, step: 0.0000011}}
