frf: {input: sideways}
