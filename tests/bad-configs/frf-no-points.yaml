road: {kind: iso8608}
solver: {method: spectral}
frf: {points: 0}
