# Which of the vehicle's parameters decide the ride on a duty cycle of random roads, and how much:
# `halfcar sensitivity --config configs/sensitivity.yaml` — Sobol' indices by Saltelli's sampling,
# 1024 base samples of 10 factors (12 288 samples, each ridden over both roads).
#
# The duty cycle (zip: each road at its own speed, weights: its share of the driving):
#   rural    ISO 8608 class C (300 m) at 60 km/h,  60 %
#   highway  ISO 8608 class B (500 m) at 100 km/h, 40 %
# ridden from the roads' spectra (solver.method: spectral: the model linearised at its static
# equilibrium), motor unbalance on, signed seat geometry.
#
# The factors: the battery's position over the whole wheelbase (the design choice), and production
# and use spreads of the rest — the chassis and battery masses normal (25 kg and 5 kg standard
# deviations: payload and build), the suspension springs and dampers ±15 % and ±20 % (tolerance and
# wear), the front tyre's stiffness ±10 % (pressure), the seat's spring and damper ±20 %.
model:
  seat_offset: signed
  motor_unbalance: true
road:
  - { name: rural, kind: iso8608, class: C, length_m: 300 }
  - { name: highway, kind: iso8608, class: B, length_m: 500 }
speed_kmh: [60, 100]
zip: [[road, speed_kmh]]
weights: { road: [0.6, 0.4] }
solver:
  method: spectral
metrics:
  iso2631: true
sensitivity:
  method: sobol
  factors:
    vehicle.battery.position_m: { min: 0.0, max: 2.7 }
    vehicle.chassis.mass_kg: { distribution: normal, mean: 725, sd: 25 }
    vehicle.battery.mass_kg: { distribution: normal, mean: 192.5, sd: 5 }
    vehicle.front.suspension.spring.linear: { min: 51850, max: 70150 }
    vehicle.rear.suspension.spring.linear: { min: 51850, max: 70150 }
    vehicle.front.suspension.damper.linear: { min: 2880, max: 4320 }
    vehicle.rear.suspension.damper.linear: { min: 2880, max: 4320 }
    vehicle.front.tire.spring.linear: { min: 252000, max: 308000 }
    vehicle.seat.spring.linear: { min: 15200, max: 22800 }
    vehicle.seat.damper.linear: { min: 480, max: 720 }
  samples: 1024
  outputs: [seat_acc_wk_rms_m_s2, front_tire_load_rms_ratio]
output:
  dir: out/sensitivity
