solver: {method: {rk4: 3}}
