# The sinusoid study's short waves (λ = 0.2 and 0.5 m) with the thesis' point contact and under
# tyres that touch the road over a 15 cm contact patch (both tyres together, by `zip`):
# 2 contacts × 6 amplitudes × 2 wavelengths × 3 speeds × 36 battery positions = 2592 cases.
# Everything else is configs/sine-sweep.yaml, whose λ ≤ 0.5 m rows are the point-contact half.
#
# Each tyre feels the road's mean over its patch: a rectangular footprint of L = 0.15 m passes a
# wave of λ = 0.2 m with gain sinc(L/λ) = 0.30 and one of 0.5 m with 0.86 (docs/tyre-contact.md).
road:
  kind: sine
  amplitude_m: [0.01, 0.02, 0.03, 0.04, 0.05, 0.1]
  wavelength_m: [0.2, 0.5]
  length_m: 60
speed_kmh: [30, 50, 96]
vehicle:
  battery:
    position_m: { from: -0.4, to: 3.1, step: 0.1 }
  front:
    tire: { footprint_m: [0, 0.15], enveloping: average }
  rear:
    tire: { footprint_m: [0, 0.15], enveloping: average }
zip: [[vehicle.front.tire.footprint_m, vehicle.rear.tire.footprint_m]]
model:
  seat_offset: signed
  motor_unbalance: false
solver:
  method: dopri5
  rtol: 1.0e-6
  atol: 1.0e-9
output:
  dir: out/sine-footprint
