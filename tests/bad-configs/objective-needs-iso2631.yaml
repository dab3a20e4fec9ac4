vehicle: {battery: {position_m: [0.5, 1.5]}}
output: {objective: seat_acc_wk_rms_m_s2}
