vehicle:
  front:
    suspension:
      spring: {linear: 61000, cubic: -200000}
