frf:
  points: 1.5
