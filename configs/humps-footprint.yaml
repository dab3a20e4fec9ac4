# The speed-hump study (configs/humps.yaml: 19 battery positions × 10 speeds, RK4 at 0.1 ms,
# motor unbalance on) with the point contact and under tyres with a 15 cm contact patch (both
# tyres together, by `zip`): 380 cases. Each hump is 5 m long, so the patch passes its
# fundamental with gain sinc(0.15/5) = 0.9985: the humps are where a patch matters least
# (docs/tyre-contact.md).
vehicle:
  battery:
    position_m: [3.1, 2.9, 2.7, 2.5, 2.3, 2.1, 1.9, 1.7, 1.5, 1.3, 1.1, 0.9, 0.7, 0.5, 0.3, 0.1, 0.0, -0.2, -0.4]
  front:
    tire: { footprint_m: [0, 0.15] }
  rear:
    tire: { footprint_m: [0, 0.15] }
zip: [[vehicle.front.tire.footprint_m, vehicle.rear.tire.footprint_m]]
model:
  seat_offset: signed
  motor_unbalance: true
road:
  kind: sine_squared
  height_m: 0.12
  count: 14
  obstacle_length_m: 70
  length_m: 140
speed_kmh: { from: 30, to: 120, step: 10 }
solver:
  method: rk4
  step_s: 1.0e-4
output:
  dir: out/humps-footprint
