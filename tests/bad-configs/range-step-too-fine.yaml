speed_kmh: {from: 1, to: 2, step: 1.0e-16}
