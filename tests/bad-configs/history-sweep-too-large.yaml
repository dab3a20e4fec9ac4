# Every case of a sweep would keep its Dormand–Prince step budget of rows: refused before it runs,
# with the interval that would fit.
vehicle: {battery: {position_m: {from: -0.4, to: 3.1, step: 0.05}}}
speed_kmh: [30, 60]
solver: {method: dopri5}
output: {time_history: true}
