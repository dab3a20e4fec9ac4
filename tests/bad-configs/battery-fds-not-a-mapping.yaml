metrics: {battery_fds: 3}
