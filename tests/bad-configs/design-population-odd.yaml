design:
  variables: {vehicle.battery.position_m: {min: -0.4, max: 3.1}}
  objectives: [seat_acc_rms_m_s2, body_pitch_acc_rms_rad_s2]
  population: 41
