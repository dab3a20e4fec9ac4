road: {kind: iso8608, harmonics: 200}
