road: {kind: iso8608, harmonics: 100000000}
