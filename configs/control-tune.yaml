# Tuning a controlled suspension on the duty cycle of configs/design-duty-cycle.yaml:
# `halfcar optimize --config configs/control-tune.yaml` finds the skyhook gain that minimises the
# duty cycle's ISO 2631-1 weighted seat acceleration with the suspension travel within 10 cm, the
# battery where the passive car's duty cycle puts it. The gains of configs/control.yaml were found
# so, each law with its own key: `control.c_ground` for groundhook, `control.crossover_hz` for
# SH-ADD, `control.lqr.force_weight` for the LQR (see docs/control.md).
model:
  seat_offset: signed
  motor_unbalance: true
vehicle:
  battery:
    position_m: 1.1
road:
  - { name: city, kind: sine_squared, height_m: 0.075, count: 4, obstacle_length_m: 16, length_m: 100 }
  - { name: rural, kind: iso8608, class: C, length_m: 300 }
  - { name: highway, kind: iso8608, class: B, length_m: 500 }
speed_kmh: [30, 60, 100]
zip: [[road, speed_kmh]]
weights: { road: [0.40, 0.35, 0.25] }
solver:
  method: rk4   # fixed steps: an on-off damper switches faster than an adaptive pair can follow
metrics:
  iso2631: true
control:
  law: skyhook
  c_min: 500
  c_max: 6000
design:
  variables:
    control.c_sky: { min: 0, max: 8000 }
  objectives: [seat_acc_wk_rms_m_s2]
  aggregate: mean
  constraints:
    front_suspension_travel_max_m: { max: 0.10 }
    rear_suspension_travel_max_m: { max: 0.10 }
output:
  dir: out/control-tune
