road: {kind: iso8608, class: Q}
