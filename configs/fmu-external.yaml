# The thesis' car as an FMU whose road is the importer's: `halfcar fmu --config
# configs/fmu-external.yaml --out halfcar-rig.fmu`. The inputs u_front_m, u_rear_m,
# u_front_rate_m_s and u_rear_rate_m_s give the road under each tyre (a test rig, a road model
# of the importer's own); front_force_n and rear_force_n push between each body corner and its
# wheel. `halfcar run` refuses this road: it has none to drive.
vehicle:
  battery: {position_m: 1.1}
speed_kmh: 30
road: {kind: external}
solver: {method: rk4, step_s: 0.0001}
