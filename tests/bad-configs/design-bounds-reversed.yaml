design:
  variables: {vehicle.front.motor.isolator.spring.linear: {min: 1.0e5, max: 1.0e4}}
  objectives: [seat_acc_rms_m_s2]
