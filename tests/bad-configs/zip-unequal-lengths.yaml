vehicle:
  battery: {position_m: [0.5, 1.5]}
  front: {suspension: {spring: {linear: [20000, 30000, 40000]}}}
  rear: {suspension: {spring: {linear: [25000, 35000]}}}
zip: [[vehicle.front.suspension.spring.linear, vehicle.rear.suspension.spring.linear]]
