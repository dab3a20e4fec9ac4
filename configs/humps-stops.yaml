# The speed-hump study (configs/humps.yaml: 19 battery positions × 10 speeds, RK4 at 0.1 ms,
# motor unbalance on) with progressive bump and rebound stops on both suspensions: 190 cases.
# Without stops the humps' 12 cm compress the suspensions up to 12 cm from their static position;
# these stops are met at 6 cm of compression and 8 cm of extension (docs/tyre-contact.md).
vehicle:
  battery:
    position_m: [3.1, 2.9, 2.7, 2.5, 2.3, 2.1, 1.9, 1.7, 1.5, 1.3, 1.1, 0.9, 0.7, 0.5, 0.3, 0.1, 0.0, -0.2, -0.4]
  front:
    suspension:
      # A polyurethane jounce bumper: 8 kN at 2 cm past its clearance.
      bump_stop: { clearance_m: 0.06, stiffness_n_m: 2.0e7, exponent: 2 }
      rebound_stop: { clearance_m: 0.08, stiffness_n_m: 5.0e6, exponent: 2 }
  rear:
    suspension:
      bump_stop: { clearance_m: 0.06, stiffness_n_m: 2.0e7, exponent: 2 }
      rebound_stop: { clearance_m: 0.08, stiffness_n_m: 5.0e6, exponent: 2 }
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
  dir: out/humps-stops
