vehicle:
  front:
    suspension:
      bump_stop: {clearance_m: 0.07}
