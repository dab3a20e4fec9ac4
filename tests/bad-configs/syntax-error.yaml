speed_kmh: [30, 40
