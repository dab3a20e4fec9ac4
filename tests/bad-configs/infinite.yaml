vehicle:
  battery:
    position_m: .inf
