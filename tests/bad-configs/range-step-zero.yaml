speed_kmh: {from: 30, to: 120, step: 0}
