road: { kind: crg, file: no-such-road.crg, v_m: 0.0 }
