output: {time_history: true, history_every_s: -0.01}
