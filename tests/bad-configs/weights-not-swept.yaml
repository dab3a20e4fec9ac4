vehicle: {battery: {position_m: [0.5, 1.5]}}
speed_kmh: [30, 60]
weights: {road.class: [1, 2]}
