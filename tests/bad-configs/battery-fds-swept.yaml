metrics: {battery_fds: {q: [5, 10]}}
