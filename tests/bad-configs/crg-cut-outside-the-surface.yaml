# The sample surface spans v = -1 … 1 m; a cut 2 m left of its reference line misses it.
road: { kind: crg, file: ../data/crg/sine-LRFI.crg, v_m: 2.0 }
