road: { kind: crg, v_m: 0.5 }
