output: {dir: ~}
