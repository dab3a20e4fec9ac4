speed_kmh: 100000
