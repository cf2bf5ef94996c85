#!/usr/bin/python3
"""Markdown tables of the real-trace section of docs/evaluation.md, from `evaluate --csv` files.

Usage: /usr/bin/python3 scripts/real_trace_tables.py table2 MAIN_CSV REAL_CSV MAIN_LABEL
           Table 2's readable rows: the thesis, the main run (MAIN_LABEL, e.g. synthetic) and the real
           trace, the means over the seeds of the four metrics of the four methods
       /usr/bin/python3 scripts/real_trace_tables.py variants LIST
           LIST: lines rule,epsilon,stable_from,csv (csv empty when the rule finds no stable part):
           row 7 and the mean accuracy over the readable rows for each variant
"""
import csv
import sys

METHODS = ["fused", "q", "average", "max"]
METRICS = ["acc", "prec", "rec", "spec"]


def load(path):
    """{Table 2 row: {method: csv row}}; method 'q' = the method with process noise."""
    out = {}
    with open(path) as f:
        for r in csv.DictReader(f):
            if r["section"] == "table2":
                key = "q" if r["method"] == "fused" and r["process_noise"] != "0" else r["method"]
                out.setdefault(int(r["row"]), {})[key] = r
    return out


def table2(main_path, real_path, main_label):
    main, real = load(main_path), load(real_path)
    qname = next(iter(real.values()))["q"]["process_noise"]
    print("| # | p | mu_s | sigma_s | theta | mu_p, sigma_p | W | | P | Ours Acc | Prec | Rec | Spec | "
          "Ours (q = %s) Acc | Prec | Rec | Spec | Average Acc | Prec | Rec | Spec | Max Acc | Prec | Rec | Spec |"
          % qname)
    print("|---|---|---|---|---|---|---|---|---|" + "---|" * 16)
    for row in sorted(real):
        r = real[row]["fused"]
        thesis = ["-" if m == "q" else (real[row][m]["thesis_" + k] or "-") for m in METHODS for k in METRICS]
        print("| %d | %s | %s | %s | %s | %s, %s | %s | thesis | | %s |" % (
            row, r["pattern"], r["mu_s"], r["sigma_s"], r["theta"], r["prior_mean"], r["prior_std"], r["window"],
            " | ".join(thesis)))
        for label, data in ((main_label, main.get(row)), ("real (vtest)", real[row])):
            if data is None:
                continue
            cells = ["%.2f" % float(data[m][k + "_mean"]) for m in METHODS for k in METRICS]
            print("| | | | | | | | %s | %s | %s |" % (label, data["fused"]["positives"], " | ".join(cells)))


def variants(list_path):
    with open(list_path) as f:
        rows = [line.strip().split(",") for line in f if line.strip()]
    first = next((load(p) for _, _, _, p in rows if p), None)
    r7 = first[7]["fused"] if first else None  # the headline cell, Table 2 row 7
    qname = first[7]["q"]["process_noise"] if first else "q"
    cell7 = tuple(r7[k] for k in ("pattern", "mu_s", "sigma_s", "theta", "window")) if r7 else ("?",) * 5
    print("| Labelling rule | epsilon | Stable from | Row 7 (p %s, %s/%s, theta %s, W %s): Ours (q = 0) "
          "Acc / Prec / Rec / Spec | Ours (q = %s) | Average | Max | Mean accuracy over the readable rows: "
          "Ours (q = 0) / Ours (q = %s) / Average / Max |" % (cell7 + (qname, qname)))
    print("|---|---|---|---|---|---|---|---|")
    for rule, eps, start, path in rows:
        if not path:
            print("| `%s` | %s | never | - | - | - | - | - |" % (rule, eps))
            continue
        data = load(path)

        def cell(r):
            return " / ".join("%.2f" % float(r[k + "_mean"]) for k in METRICS)

        def mean(key):
            return sum(float(v[key]["acc_mean"]) for v in data.values()) / len(data)

        print("| `%s` | %s | %s | %s | %s | %s | %s | %s |" % (
            rule, eps, start, cell(data[7]["fused"]), cell(data[7]["q"]), cell(data[7]["average"]),
            cell(data[7]["max"]), " / ".join("%.2f" % mean(k) for k in METHODS)))


def main():
    args = sys.argv[1:]
    if len(args) == 4 and args[0] == "table2":
        table2(*args[1:])
    elif len(args) == 2 and args[0] == "variants":
        variants(args[1])
    else:
        raise SystemExit(__doc__)


if __name__ == "__main__":
    main()
