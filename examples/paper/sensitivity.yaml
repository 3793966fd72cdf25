# Sensitivity of RADES to its stagnation threshold Q and its ranking bias beta on the paper's
# instances, everything else as in the paper's protocol (study.yaml): NP = 10, F = 0.7, CR = 0.5,
# 300 evaluations, 20 runs. Q = 128 with beta = 2 is the paper's setting (the control).
# beta must exceed 1 (linear ranking divides by beta - 1; beta -> 1 is uniform selection), and at
# NP = 10 RADES needs three reachable ranks (those below NP / (beta - 1)), so beta < 6.
#
#   junction study examples/paper/sensitivity.yaml --jobs 2
#   junction report results/paper-sensitivity
name: paper-sensitivity
description: >-
  RADES with Q in {2, 5, 10, 128} (beta = 2) and beta in {1.25, 1.5, 3, 5} (Q = 128) on paper-1..paper-9,
  300 evaluations, 20 runs.
suite: paper
optimizers:
  - {label: RADES, name: rades, NP: 10, F: 0.7, CR: 0.5, Q: 128, beta: 2}
  - {label: Q=2, name: rades, NP: 10, F: 0.7, CR: 0.5, Q: 2, beta: 2}
  - {label: Q=5, name: rades, NP: 10, F: 0.7, CR: 0.5, Q: 5, beta: 2}
  - {label: Q=10, name: rades, NP: 10, F: 0.7, CR: 0.5, Q: 10, beta: 2}
  - {label: beta=1.25, name: rades, NP: 10, F: 0.7, CR: 0.5, Q: 128, beta: 1.25}
  - {label: beta=1.5, name: rades, NP: 10, F: 0.7, CR: 0.5, Q: 128, beta: 1.5}
  - {label: beta=3, name: rades, NP: 10, F: 0.7, CR: 0.5, Q: 128, beta: 3}
  - {label: beta=5, name: rades, NP: 10, F: 0.7, CR: 0.5, Q: 128, beta: 5}
runs: 20
budget: 300
seed: 20241202
output: results/paper-sensitivity
