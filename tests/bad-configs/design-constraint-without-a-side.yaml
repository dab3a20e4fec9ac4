design:
  variables: {vehicle.battery.position_m: {min: -0.4, max: 3.1}}
  objectives: [seat_acc_rms_m_s2]
  constraints: {front_suspension_travel_max_m: 0.08}
