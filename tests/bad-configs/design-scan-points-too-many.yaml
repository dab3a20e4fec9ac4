design:
  variables: {vehicle.battery.position_m: {min: 0.5, max: 1.5}}
  objectives: [seat_acc_rms_m_s2]
  scan_points: 4294967295
