frf: {input: {front: 1, rear: 2}}
