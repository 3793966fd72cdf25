# A study that runs in seconds: the paper's optimizers on three analytic functions in 5 dimensions.
#   junction study examples/analytic-study.yaml && junction report results/analytic
name: analytic
description: RADES and DE baselines on sphere, rosenbrock and rastrigin (5-D), 400 evaluations, 10 runs.
problems: ['sphere:dim=5', 'rosenbrock:dim=5', 'rastrigin:dim=5']
optimizers:
  - {label: RADES, name: rades}
  - {label: RBDE, name: rbde}
  - {label: DERAND, name: derand}
  - random-search
runs: 10
budget: 400
seed: 1
