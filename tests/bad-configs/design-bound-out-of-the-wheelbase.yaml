design:
  variables: {vehicle.battery.position_m: {min: -0.4, max: 9}}
  objectives: [seat_acc_rms_m_s2]
