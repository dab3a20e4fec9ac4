vehicle:
  battery: {position_m: [0.5, 1.5]}
  front: {suspension: {spring: {linear: [20000, 30000]}}}
speed_kmh: 40
zip: [[vehicle.front.suspension.spring.linear, speed_kmh]]
