road: {count: 1, obstacle_length_m: 1, length_m: 1.0e-300}
