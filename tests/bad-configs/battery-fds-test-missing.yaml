metrics: {battery_fds: {test: {file: no-such-test.csv, duration_h: 8}}}
