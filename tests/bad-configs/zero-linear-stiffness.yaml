vehicle:
  rear:
    tire: {spring: {linear: 0}}
