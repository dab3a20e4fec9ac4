# Where the battery should sit on random roads: ISO 8608 classes A to E, 20 to 120 km/h, from the
# road's spectrum (solver.method: spectral) — 36 positions × 11 speeds × 5 classes = 1980 cases.
#
# The spectral method linearises the model at its static equilibrium and integrates each output's
# PSD over the road's band (0.011–2.83 cycles/m, waviness 2, Gd(n0) the class's geometric mean);
# the motors' unbalance is added as its deterministic line. It gives every RMS column of
# results.csv; peaks, maxima, VDV, MTVV and lift-off need a time history and are left empty.
# The same study in the time domain, nonlinear: iso-roads-time-domain.yaml.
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
  method: spectral
metrics:
  iso2631: true
output:
  dir: out/iso-roads
