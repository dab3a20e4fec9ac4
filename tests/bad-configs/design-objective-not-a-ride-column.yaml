speed_kmh: [30, 60]
design:
  variables: {vehicle.battery.position_m: {min: -0.4, max: 3.1}}
  objectives: [seat_acc_rms_m_s2, battery_position_m]
