road:
  kind: iso8608
  class: C
  length_m: 100
  seed: 99999999999999999999999
