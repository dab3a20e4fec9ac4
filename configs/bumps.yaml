# The thesis' obstacle study over speed bumps, in the physically right (signed) seat geometry.
#
# Reproduces: the bumps half of the obstacle study (model spec §10): 19 battery positions × 10 speeds
# = 190 cases, RK4 at a fixed 0.1 ms step, in-wheel motor unbalance on.
#
# ASSUMPTION: the thesis' speed-bump profile (its Figure 2.3) is not given numerically anywhere in its
# text (spec §6), so these numbers are chosen, not recovered, and the results will not match the
# thesis' bumps table. Typical speed bumps are about 0.1 m high and 0.3–0.9 m long; with the
# sine-squared profile each obstacle is L_o / N long, so N = 100 obstacles over L_o = 70 m gives
# 0.7 m bumps of height h = 0.1 m, back to back, then 70 m of flat road.
vehicle:
  battery:
    position_m: [3.1, 2.9, 2.7, 2.5, 2.3, 2.1, 1.9, 1.7, 1.5, 1.3, 1.1, 0.9, 0.7, 0.5, 0.3, 0.1, 0.0, -0.2, -0.4]
model:
  seat_offset: signed
  motor_unbalance: true
road:
  kind: sine_squared
  height_m: 0.1            # assumed: typical speed-bump height
  count: 100               # assumed: 0.7 m per bump over the 70 m section
  obstacle_length_m: 70
  length_m: 140
speed_kmh: { from: 30, to: 120, step: 10 }
solver:
  method: rk4
  step_s: 1.0e-4
output:
  dir: out/bumps
