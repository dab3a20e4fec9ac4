road: {count: 2.5}
