metrics: {battery_fds: {qq: 10}}
