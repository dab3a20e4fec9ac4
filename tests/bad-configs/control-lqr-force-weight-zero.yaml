control:
  law: lqr
  lqr: {force_weight: 0}
