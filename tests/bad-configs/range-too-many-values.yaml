speed_kmh: {from: 1, to: 1.0e300, step: 1}
