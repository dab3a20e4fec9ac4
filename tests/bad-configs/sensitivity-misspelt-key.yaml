sensitivity:
  factors: {vehicle.seat.mass_kg: {min: 80, max: 90}}
  outputs: [seat_acc_rms_m_s2]
  trajectory: 10
