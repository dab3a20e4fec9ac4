road: {kind: iso8608, length_m: 10000, harmonics: 5000}
