metrics: {battery_fds: {q: 0.3}}
