control:
  law: hybrid
  alpha: 1.5
