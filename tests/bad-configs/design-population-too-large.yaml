design:
  variables: {vehicle.battery.position_m: {min: 0.5, max: 1.5}}
  objectives: [seat_acc_rms_m_s2, front_tire_load_rms_ratio]
  population: 20000
  generations: 1
