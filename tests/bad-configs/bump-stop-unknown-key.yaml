vehicle:
  rear:
    suspension:
      bump_stop: {clearance_m: 0.08, stiffness: 200000}
