# The status is words, and solver_steps says nothing of the ride: neither is ranked.
vehicle: {battery: {position_m: [0.5, 1.5]}}
output: {objective: solver_steps}
