speed_kmh: 30
null: 3
