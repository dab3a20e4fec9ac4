vehicle: {battery: {position_m: [0.5, 1.5]}}
design:
  variables: {vehicle.battery.position_m: {min: -0.4, max: 3.1}}
  objectives: [seat_acc_rms_m_s2]
