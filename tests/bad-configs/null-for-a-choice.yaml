model: {seat_offset: ~}
