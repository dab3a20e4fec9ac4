road:
  kind: sinus
