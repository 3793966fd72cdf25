"""The paper's +/=/- table from a study's records: for every problem, each optimizer against the
first one (RADES in the paper), '+' when the row optimizer is significantly better (Wilcoxon
rank-sum at 5%, the reports' own test through junction.compare_minimizing), '-' when worse, '='
otherwise, and a final row of the counts (docs/examples.md).
    PYTHONPATH=build/python python3 examples/python/paper_table.py RESULTS_DIR [REFERENCE_LABEL]"""

import sys

import junction


def table(records, reference=None):
    costs = {}
    for r in records:
        costs.setdefault(r["problem"], {}).setdefault(r["optimizer"], []).append(
            r["best_cost"] if r["best_cost"] is not None else float("inf"))
    optimizers = list(dict.fromkeys(r["optimizer"] for r in records))
    reference = reference or optimizers[0]
    others = [o for o in optimizers if o != reference]
    rows, totals = [], {o: {"+": 0, "=": 0, "-": 0} for o in others}
    for problem, by in costs.items():
        row = [problem]
        for o in others:
            verdict = junction.compare_minimizing(by[reference], by[o])  # the reference seen from its row
            totals[o][verdict] += 1
            row.append(verdict)
        rows.append(row)
    return reference, others, rows, totals


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    reference, others, rows, totals = table(junction.read_records(sys.argv[1]), sys.argv[2] if len(sys.argv) > 2 else None)
    width = max(len(r[0]) for r in rows + [["+/=/-"]])
    print(f"{reference} against:".ljust(width), *(o.rjust(10) for o in others))
    for row in rows:
        print(row[0].ljust(width), *(v.rjust(10) for v in row[1:]))
    print("+/=/-".ljust(width), *(f"{t['+']}/{t['=']}/{t['-']}".rjust(10) for t in totals.values()))


if __name__ == "__main__":
    main()
