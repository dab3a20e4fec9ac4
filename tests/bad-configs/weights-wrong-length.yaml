vehicle: {battery: {position_m: [0.5, 1.5]}}
speed_kmh: [30, 60, 90]
weights: {speed_kmh: [1, 2]}
