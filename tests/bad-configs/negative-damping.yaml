vehicle:
  front:
    motor:
      isolator: {damper: {cubic: -1}}
