output: {dir: [a, b]}
