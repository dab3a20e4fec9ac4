design:
  variables: {vehicle.battery.position_m: {min: 0.0, max: 2.7}}
  objectives: [seat_acc_rms_m_s2]
  robust: {samples: 16, statistic: p99}
  uncertain: {vehicle.chassis.mass_kg: {distribution: normal, mean: 725, sd: 25}}
