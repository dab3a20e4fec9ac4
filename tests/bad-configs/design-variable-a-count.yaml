road:
  count: 2
design:
  variables:
    road.count: {min: 1, max: 4}
  objectives: [seat_acc_rms_m_s2]
