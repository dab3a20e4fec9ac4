speed_kmh: []
