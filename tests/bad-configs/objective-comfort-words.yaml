metrics: {iso2631: true}
output: {objective: comfort}
