road: {kind: iso8608, band_max_cycles_per_m: 80}
