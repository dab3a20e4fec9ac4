vehicle: {battery: {position_m: {from: 1.0, to: 1.0000000000000002, step: 1.0e-17}}}
