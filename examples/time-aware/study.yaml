# The time-aware objectives on the paper's nine instances (docs/planning.md, "Objectives"): every
# instance with objective=length (the paper's sum of path lengths, spelled as the paper's study does,
# so its cells are the paper's), makespan, flowtime, delay and weighted (length + 0.5 * flowtime), each
# optimized by RADES and by DERAND (the time objectives seeded with PP by the default seed=auto).
# Every record holds every measure (sum_length, makespan, flowtime,
# delay, waits, min_clearance), so the report can rank by any of them:
#
#   junction study examples/time-aware/study.yaml --jobs 2
#   junction report results/time-aware --out results/time-aware/report
#   junction report results/time-aware --measure makespan --out results/time-aware/by-makespan
name: time-aware
description: >-
  The paper's nine instances under each objective (length, makespan, flowtime, delay, weighted with
  w = 0.5), RADES against DERAND, NP = 10, F = 0.7, CR = 0.5, 300 evaluations, 5 runs.
problems:
  - lattice:scenario=paper-1
  - lattice:scenario=paper-2
  - lattice:scenario=paper-3
  - lattice:scenario=paper-4
  - lattice:scenario=paper-5
  - lattice:scenario=paper-6
  - lattice:scenario=paper-7
  - lattice:scenario=paper-8
  - lattice:scenario=paper-9
  - lattice:scenario=paper-1,objective=makespan
  - lattice:scenario=paper-2,objective=makespan
  - lattice:scenario=paper-3,objective=makespan
  - lattice:scenario=paper-4,objective=makespan
  - lattice:scenario=paper-5,objective=makespan
  - lattice:scenario=paper-6,objective=makespan
  - lattice:scenario=paper-7,objective=makespan
  - lattice:scenario=paper-8,objective=makespan
  - lattice:scenario=paper-9,objective=makespan
  - lattice:scenario=paper-1,objective=flowtime
  - lattice:scenario=paper-2,objective=flowtime
  - lattice:scenario=paper-3,objective=flowtime
  - lattice:scenario=paper-4,objective=flowtime
  - lattice:scenario=paper-5,objective=flowtime
  - lattice:scenario=paper-6,objective=flowtime
  - lattice:scenario=paper-7,objective=flowtime
  - lattice:scenario=paper-8,objective=flowtime
  - lattice:scenario=paper-9,objective=flowtime
  - lattice:scenario=paper-1,objective=delay
  - lattice:scenario=paper-2,objective=delay
  - lattice:scenario=paper-3,objective=delay
  - lattice:scenario=paper-4,objective=delay
  - lattice:scenario=paper-5,objective=delay
  - lattice:scenario=paper-6,objective=delay
  - lattice:scenario=paper-7,objective=delay
  - lattice:scenario=paper-8,objective=delay
  - lattice:scenario=paper-9,objective=delay
  - lattice:scenario=paper-1,objective=weighted,w=0.5
  - lattice:scenario=paper-2,objective=weighted,w=0.5
  - lattice:scenario=paper-3,objective=weighted,w=0.5
  - lattice:scenario=paper-4,objective=weighted,w=0.5
  - lattice:scenario=paper-5,objective=weighted,w=0.5
  - lattice:scenario=paper-6,objective=weighted,w=0.5
  - lattice:scenario=paper-7,objective=weighted,w=0.5
  - lattice:scenario=paper-8,objective=weighted,w=0.5
  - lattice:scenario=paper-9,objective=weighted,w=0.5
optimizers:
  - {label: RADES, name: rades, NP: 10, F: 0.7, CR: 0.5, Q: 128, beta: 2}
  - {label: DERAND, name: derand, NP: 10, F: 0.7, CR: 0.5}
runs: 5
budget: 300
seed: 20241202
output: results/time-aware
