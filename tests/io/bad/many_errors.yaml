# Four problems in three sections: every one is reported at once, in file order.
material:
  densty: 2300
  vft:
    t0: 5000
physics:
  heat:
    model: sii
solver:
  steps: -5
