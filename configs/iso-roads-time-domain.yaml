# The random-road study of iso-roads.yaml in the time domain, nonlinear: each class one 1 km
# realisation (seed 1), Dormand–Prince at rtol 1e-6 — 36 positions × 11 speeds × 5 classes = 1980 cases.
#
# Set against iso-roads.yaml (the same study from the spectrum, linearised), it shows how much the
# nonlinear springs and dampers change the answer on random roads; the README's "What it found".
vehicle:
  battery:
    position_m: { from: -0.4, to: 3.1, step: 0.1 }
model:
  seat_offset: signed
  motor_unbalance: true
road:
  kind: iso8608
  class: [A, B, C, D, E]
  length_m: 1000
speed_kmh: { from: 20, to: 120, step: 10 }
solver:
  method: dopri5
  rtol: 1.0e-6
metrics:
  iso2631: true
output:
  dir: out/iso-roads-time-domain
