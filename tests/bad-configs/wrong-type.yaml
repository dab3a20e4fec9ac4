speed_kmh: fast
