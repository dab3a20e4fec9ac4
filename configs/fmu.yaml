# The thesis' car as an FMU: `halfcar fmu --config configs/fmu.yaml --out halfcar.fmu`.
# One vehicle (an FMU sweeps nothing: its parameters change the keys), the battery 1.1 m ahead
# of the rear axle, over the thesis' fourteen speed humps at 30 km/h, RK4 at 0.1 ms: a
# co-simulation at that communication step retraces `halfcar run`'s history.
vehicle:
  battery: {position_m: 1.1}
speed_kmh: 30
road: {kind: sine_squared, height_m: 0.12, count: 14, obstacle_length_m: 70, length_m: 140}
solver: {method: rk4, step_s: 0.0001}
output: {dir: out/fmu, time_history: true}
