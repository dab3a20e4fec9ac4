road: {kind: iso8608, class: C, band_min_cycles_per_m: 1, band_max_cycles_per_m: 0.5}
