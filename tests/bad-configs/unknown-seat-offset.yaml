model: {seat_offset: mirrored}
