# Controlled suspensions on the duty cycle of configs/design-duty-cycle.yaml, and where the battery
# should sit under each: `halfcar run --config configs/control.yaml`.
#
# The duty cycle (zip: each road at its own speed, weights: its share of the driving):
#   city     speed humps (4 × 7.5 cm over 16 m, then flat; 100 m) at 30 km/h,  40 %
#   rural    ISO 8608 class C (300 m)                                at 60 km/h,  35 %
#   highway  ISO 8608 class B (500 m)                                at 100 km/h, 25 %
# Nonlinear model, motor unbalance on, signed seat geometry, RK4 at 0.1 ms (an on-off damper
# switches faster than an adaptive pair can follow it).
#
# The laws, each tuned on this duty cycle with the battery at 1.1 m (configs/control-tune.yaml,
# `halfcar optimize`): the semi-active ones share one damper, 500 … 6000 N·s/m, two-state —
# skyhook's continuous gain tuned to its bound is its on-off law — SH-ADD switching at 3 Hz,
# groundhook (tuned for road holding, as it is meant to be) on-off; the LQR's weights and force
# weight are the best of a scan (docs/control.md).
model:
  seat_offset: signed
  motor_unbalance: true
vehicle:
  battery:
    position_m: { from: -0.4, to: 3.1, step: 0.25 }
road:
  - { name: city, kind: sine_squared, height_m: 0.075, count: 4, obstacle_length_m: 16, length_m: 100 }
  - { name: rural, kind: iso8608, class: C, length_m: 300 }
  - { name: highway, kind: iso8608, class: B, length_m: 500 }
speed_kmh: [30, 60, 100]
zip: [[road, speed_kmh]]
weights: { road: [0.40, 0.35, 0.25] }
solver:
  method: rk4
metrics:
  iso2631: true
control:
  law: [passive, skyhook, groundhook, sh_add, lqr]
  switching: on_off
  c_min: 500
  c_max: 6000
  crossover_hz: 3.0
  lqr:
    weights: { seat_acc: 1, suspension_travel: 1.0e3, tire_deflection: 1.0e3 }
    force_weight: 1.0e-7
output:
  dir: out/control
  objective: seat_acc_wk_rms_m_s2
