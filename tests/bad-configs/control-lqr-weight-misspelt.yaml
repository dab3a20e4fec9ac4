control:
  law: lqr
  lqr:
    weights: {seat_acc: 1, suspension_trvel: 1000}
