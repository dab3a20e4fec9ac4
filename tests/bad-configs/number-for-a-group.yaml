vehicle: {seat: {spring: 5}}
