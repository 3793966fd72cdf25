problems: [sphere]
optimizers:
  - {name: rades, [F]: 1}
