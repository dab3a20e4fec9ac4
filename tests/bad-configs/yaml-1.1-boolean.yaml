model: {allow_softening: no}
