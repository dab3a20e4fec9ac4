# Where the battery should sit, and how the in-wheel motors' isolators should be tuned, for a duty
# cycle rather than one road: `halfcar optimize --config configs/design-duty-cycle.yaml`.
#
# The duty cycle (zip: each road at its own speed, weights: its share of the driving):
#   city     speed humps (4 × 7.5 cm over 16 m, then flat; 100 m) at 30 km/h,  40 %
#   rural    ISO 8608 class C (300 m)                                at 60 km/h,  35 %
#   highway  ISO 8608 class B (500 m)                                at 100 km/h, 25 %
# Nonlinear time domain (Dormand–Prince), motor unbalance on, signed seat geometry.
#
# The design: the battery position and the front and rear isolators' linear stiffness and damping
# (tuning the isolator as a dynamic absorber is the in-wheel-motor literature's lever), minimising
# the ISO 2631-1 weighted seat acceleration and the front tyre's dynamic load (road holding), each
# the duty cycle's weighted mean, with the suspension travel within 10 cm on every road.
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
design:
  variables:
    vehicle.battery.position_m: { min: -0.4, max: 3.1 }
    vehicle.front.motor.isolator.spring.linear: { min: 1.0e4, max: 1.0e5 }
    vehicle.rear.motor.isolator.spring.linear: { min: 1.0e4, max: 1.0e5 }
    vehicle.front.motor.isolator.damper.linear: { min: 200, max: 4000 }
    vehicle.rear.motor.isolator.damper.linear: { min: 200, max: 4000 }
  objectives: [seat_acc_wk_rms_m_s2, front_tire_load_rms_ratio]
  aggregate: mean
  constraints:
    front_suspension_travel_max_m: { max: 0.10 }
    rear_suspension_travel_max_m: { max: 0.10 }
  seed: 1
  population: 40
  generations: 25
output:
  dir: out/design-duty-cycle
