road: {kind: iso8608, class: C, length_m: 100}
solver: {method: spectral}
output: {objective: seat_acc_peak_m_s2}
