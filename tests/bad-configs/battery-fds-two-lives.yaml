metrics: {battery_fds: {duration_h: 10, distance_km: 1000}}
