road: {kind: iso8608, class: C, length_m: 200}
solver: {method: spectral}
control: {law: add}
