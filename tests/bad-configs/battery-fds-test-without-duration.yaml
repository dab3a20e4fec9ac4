metrics: {battery_fds: {test: {file: navmat.csv}}}
