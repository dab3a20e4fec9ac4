# What the battery pack itself endures, and where it should sit for it:
# `halfcar run --config configs/battery-fatigue.yaml`.
#
# The duty cycle of configs/design-duty-cycle.yaml — city speed humps at 30 km/h (40 % of the
# distance), an ISO 8608 class C rural road at 60 km/h (35 %) and a class B highway at 100 km/h
# (25 %) — over a life of 160 000 km (100 000 miles, the life Hooper & Marco's underfloor-pack
# PSD stands for), with the battery swept along the wheelbase. Each case's fatigue damage
# spectrum of the vertical acceleration at the pack (Lalanne: Q = 10, b = 8, relative: K = C = 1)
# is scaled to its road's share of the life and summed (position_mean.csv), and set against a
# random vibration test: NAVMAT P-9492 (US Navy, 1979; configs/navmat-p9492.csv), run for an
# hour. battery_fds.csv holds every case's spectra; battery_fds.svg draws the life's.
# configs/battery-fatigue-design.yaml searches the same duty cycle for the Pareto front of the
# driver's comfort against the pack's damage.
model:
  seat_offset: signed
  motor_unbalance: true
vehicle:
  battery:
    position_m: [-0.4, -0.1, 0.2, 0.5, 0.8, 1.1, 1.4, 1.7, 2.0, 2.3, 2.6, 2.9]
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
output:
  dir: out/battery-fatigue
  objective: seat_acc_wk_rms_m_s2
