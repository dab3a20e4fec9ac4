road: {kind: sine, wavelength_m: 0.01}
speed_kmh: 120
