frf:
  points: -1
