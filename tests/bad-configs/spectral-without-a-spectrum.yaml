solver: {method: spectral}
