road: {kind: sine, length_m: 4000}
speed_kmh: 30
solver: {max_steps: 100000000}
output: {time_history: true}
