# The paper's experiment protocol (Parque, "A Hybrid Evolutionary Approach for Multi Robot
# Coordinated Planning at Intersections", Section III): the nine intersection instances, RADES
# against seven DE baselines, CR = 0.5, F = 0.7, Q = 128, NP = 10, beta = 2 (RADES and RBDE),
# MaxFEs = 300, 20 independent runs per instance; bounds b_i in [1, 6], h_i in [0.5, 5] are the
# lattice problem's defaults.
#
#   junction study examples/paper/study.yaml --jobs 2
#   junction report results/paper --out docs/results/paper
name: paper
description: >-
  The paper's protocol: 9 lattice-roadmap instances (paper-1..paper-9, 2 to 10 robots), RADES and
  seven DE baselines, NP = 10, F = 0.7, CR = 0.5, Q = 128, beta = 2, 300 evaluations, 20 runs.
suite: paper   # lattice:scenario=paper-1 ... lattice:scenario=paper-9
optimizers:    # the first one is the proposed method: per-problem tables compare it with the others
  - {label: RADES, name: rades, NP: 10, F: 0.7, CR: 0.5, Q: 128, beta: 2}
  - {label: BETACODE, name: betacode, NP: 10, F: 0.7, CR: 0.5}
  - {label: DESIM, name: desim, NP: 10, F: 0.7, CR: 0.5}
  - {label: DERAND, name: derand, NP: 10, F: 0.7, CR: 0.5}
  - {label: RBDE, name: rbde, NP: 10, F: 0.7, CR: 0.5, beta: 2}
  - {label: DCMAEA, name: dcmaea, NP: 10, CR: 0.5}   # draws F_i ~ U[0.5, 1); CR is the mean of CR_i
  - {label: OBDE, name: obde, NP: 10, F: 0.7, CR: 0.5}
  - {label: UMS-SHADE, name: ums-shade, NP: 10, F: 0.7, CR: 0.5}
runs: 20
budget: 300
seed: 20241202
output: results/paper
