# The thesis' sinusoid study (model spec §10): 6 amplitudes × 8 wavelengths × 3 speeds × 36 battery
# positions = 5184 cases over a 60 m sinusoidal road, without motor unbalance, physical (signed)
# seat geometry.
#
# Solver: Dormand–Prince 5(4) at rtol 1e-6, atol 1e-9 rather than the thesis' RK4 at 0.1 ms, which
# diverges on the harshest case (A = 0.1 m, λ = 0.2 m, 96 km/h). optimum.csv holds, per
# (amplitude, wavelength, speed), the best battery position and its RMS.
road:
  kind: sine
  amplitude_m: [0.01, 0.02, 0.03, 0.04, 0.05, 0.1]
  wavelength_m: [0.2, 0.5, 1, 5, 10, 15, 20, 30]
  length_m: 60
speed_kmh: [30, 50, 96]
vehicle:
  battery:
    position_m: { from: -0.4, to: 3.1, step: 0.1 }
model:
  seat_offset: signed
  motor_unbalance: false
solver:
  method: dopri5
  rtol: 1.0e-6
  atol: 1.0e-9
output:
  dir: out/sine-sweep
