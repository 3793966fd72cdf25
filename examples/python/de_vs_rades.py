"""A DE variant written in Python (pyde.py) compared with RADES in a small study: the Python optimizer
is registered once and the study runner uses it like any built-in (docs/python.md, docs/examples.md).
    PYTHONPATH=build/python:examples/python python3 examples/python/de_vs_rades.py [OUT_DIR [BUDGET [RUNS]]]"""

import os
import statistics
import sys

import junction
import pyde


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else "results/de-vs-rades"
    budget = int(sys.argv[2]) if len(sys.argv) > 2 else 400
    runs = int(sys.argv[3]) if len(sys.argv) > 3 else 5
    pyde.register()
    os.makedirs(out, exist_ok=True)
    study = os.path.join(out, "study.yaml")
    with open(study, "w") as f:
        f.write("name: de-vs-rades\n"
                "problems: ['sphere:dim=5', 'rosenbrock:dim=5', 'rastrigin:dim=5', 'lattice:scenario=paper-1']\n"
                "optimizers: [{label: RADES, name: rades}, {label: PyDE, spec: 'py.de:NP=10'}]\n"
                f"runs: {runs}\nbudget: {budget}\nseed: 1\n")
    summary = junction.run_study(study, out, jobs=1)
    print(f"{summary['completed']} runs done in {summary['seconds']:.1f} s ({summary['skipped']} already there)")
    records = junction.read_records(out)
    cells = {}
    for r in records:
        cells.setdefault((r["problem"], r["optimizer"]), []).append(r["best_cost"])
    print(f"{'problem':28} {'RADES median':>14} {'PyDE median':>14}")
    for problem in dict.fromkeys(r["problem"] for r in records):
        print(f"{problem:28} {statistics.median(cells[(problem, 'RADES')]):14.6g} "
              f"{statistics.median(cells[(problem, 'PyDE')]):14.6g}")


if __name__ == "__main__":
    main()
