vehicle: {battery: {position_m: 100}}
