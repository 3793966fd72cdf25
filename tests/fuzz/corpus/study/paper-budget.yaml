# The paper's comparison with five times its budget (1500 evaluations instead of 300): does the
# ranking of RADES and the seven DE baselines hold when they have time to converge? The seeds are
# those of study.yaml (they do not depend on the budget), so an optimizer whose moves do not depend
# on MaxFEs repeats the paper study's first 300 evaluations and goes on from there; DCMAEA and
# DESIM schedule by the fraction of the budget spent and do not.
#
#   junction study examples/paper/budget.yaml --jobs 2
#   junction report results/paper-budget
name: paper-budget
description: >-
  The paper's protocol with MaxFEs = 1500: 9 instances, RADES and seven DE baselines, NP = 10, F = 0.7,
  CR = 0.5, Q = 128, beta = 2, 20 runs.
suite: paper
optimizers:
  - {label: RADES, name: rades, NP: 10, F: 0.7, CR: 0.5, Q: 128, beta: 2}
  - {label: BETACODE, name: betacode, NP: 10, F: 0.7, CR: 0.5}
  - {label: DESIM, name: desim, NP: 10, F: 0.7, CR: 0.5}
  - {label: DERAND, name: derand, NP: 10, F: 0.7, CR: 0.5}
  - {label: RBDE, name: rbde, NP: 10, F: 0.7, CR: 0.5, beta: 2}
  - {label: DCMAEA, name: dcmaea, NP: 10, CR: 0.5}
  - {label: OBDE, name: obde, NP: 10, F: 0.7, CR: 0.5}
  - {label: UMS-SHADE, name: ums-shade, NP: 10, F: 0.7, CR: 0.5}
runs: 20
budget: 1500
seed: 20241202
output: results/paper-budget
