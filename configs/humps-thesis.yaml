# The thesis' obstacle study over speed humps, in the thesis' own seat geometry: reproduces the published table.
#
# Reproduces: the humps half of the obstacle study (model spec §10): 19 battery positions × 10 speeds
# = 190 cases, RK4 at a fixed 0.1 ms step, in-wheel motor unbalance on.
# Road: 14 back-to-back sine-squared humps of height 0.12 m over 70 m, then 70 m of flat road
# (the thesis' Figure 2.4, recovered from its Table 3.2; spec §6).
# Seat: `thesis` (d_S = |x_seat − l_CG|, spec §9): the seat is mirrored ahead of the CG whenever the CG lies
# ahead of it (l_Bat > about 1.2 m). That is how the published tables were computed; it is not physical.
# For the physical geometry use humps.yaml.
vehicle:
  battery:
    # The thesis' positions, from the front of the wheelbase backwards (m from the rear axle).
    position_m: [3.1, 2.9, 2.7, 2.5, 2.3, 2.1, 1.9, 1.7, 1.5, 1.3, 1.1, 0.9, 0.7, 0.5, 0.3, 0.1, 0.0, -0.2, -0.4]
model:
  seat_offset: thesis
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
  dir: out/humps-thesis
