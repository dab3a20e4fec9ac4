vehicle:
  battery: {position_m: [0.5, 1.5]}
speed_kmh: [30, 60]
zip: [[speed_kmh, vehicle.battery.position_m]]
