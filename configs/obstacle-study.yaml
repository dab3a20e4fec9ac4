# The thesis' whole obstacle study in one run (model spec §10): 19 battery positions × 10 speeds × 2
# roads = 380 cases, RK4 at 0.1 ms, motor unbalance on, physical (signed) seat geometry.
# The humps are the thesis' (h = 0.12 m, N = 14); the bumps' numbers are an assumption, as in
# bumps.yaml (the thesis does not give them).
road:
  - { name: bumps, kind: sine_squared, height_m: 0.1, count: 100, obstacle_length_m: 70, length_m: 140 }
  - { name: humps, kind: sine_squared, height_m: 0.12, count: 14, obstacle_length_m: 70, length_m: 140 }
vehicle:
  battery:
    position_m: [3.1, 2.9, 2.7, 2.5, 2.3, 2.1, 1.9, 1.7, 1.5, 1.3, 1.1, 0.9, 0.7, 0.5, 0.3, 0.1, 0.0, -0.2, -0.4]
speed_kmh: { from: 30, to: 120, step: 10 }
model:
  seat_offset: signed
  motor_unbalance: true
solver:
  method: rk4
  step_s: 1.0e-4
output:
  dir: out/obstacle-study
