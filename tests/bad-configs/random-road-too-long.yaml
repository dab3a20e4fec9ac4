road: {kind: iso8608, length_m: 1.0e9}
