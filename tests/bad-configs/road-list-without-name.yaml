road:
  - {kind: sine, amplitude_m: 0.01}
  - {name: b, kind: sine}
