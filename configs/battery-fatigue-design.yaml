# The driver's comfort against the pack's damage: `halfcar optimize --config
# configs/battery-fatigue-design.yaml`. The duty cycle, life and test of
# configs/battery-fatigue.yaml; NSGA-II over the battery's position, minimising the duty cycle's
# ISO 2631-1 weighted seat acceleration and the pack's damage against NAVMAT P-9492 within its
# band (battery_damage_ratio, the whole life's, summed over the roads).
model:
  seat_offset: signed
  motor_unbalance: true
road:
  - { name: city, kind: sine_squared, height_m: 0.075, count: 4, obstacle_length_m: 16, length_m: 100 }
  - { name: rural, kind: iso8608, class: C, length_m: 300 }
  - { name: highway, kind: iso8608, class: B, length_m: 500 }
speed_kmh: [30, 60, 100]
zip: [[road, speed_kmh]]
weights: { road: [0.40, 0.35, 0.25] }
solver:
  method: dopri5
metrics:
  iso2631: true
  battery_fds:
    f_min_hz: 1
    f_max_hz: 100
    points: 100
    q: 10
    b: 8
    distance_km: 160000
    test: { file: navmat-p9492.csv, duration_h: 1 }
design:
  variables:
    vehicle.battery.position_m: { min: -0.4, max: 3.1 }
  objectives: [seat_acc_wk_rms_m_s2, battery_damage_ratio]
  seed: 1
  population: 24
  generations: 12
output:
  dir: out/battery-fatigue-design
