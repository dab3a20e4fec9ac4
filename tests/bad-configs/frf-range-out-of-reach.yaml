frf: {min_hz: 5.0e-324, max_hz: 1.0e308}
