speed_kmh: [30, 0, 60]
