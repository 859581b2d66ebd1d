#!/usr/bin/env python3
"""The README's markdown table from one compare run's ratios.csv: per row the
reference (fmt_pff) median cost, then each other series' median and, in
brackets, other / fmt_pff (bold when < 1); "—" = no median yet.

  md_table.py DIR/ratios.csv
"""
import csv, sys


def fmt_t(t):
    return "%.2g" % t if t >= 0.01 else "%.4f" % t


def main(path):
    rows = list(csv.DictReader(open(path)))
    names = [k[:-len("_median_cost")] for k in rows[0] if k.endswith("_median_cost")]
    ref, others = names[0], names[1:]
    print("| t [s] | " + " | ".join("`%s`" % n for n in names) + " |")
    print("|" + " --- |" * (len(names) + 1))
    for r in rows:
        cells = [fmt_t(float(r["time_s"])), "%.2f" % float(r[ref + "_median_cost"])
                 if r[ref + "_median_cost"] else "—"]
        for o in others:
            c, q = r[o + "_median_cost"], r["%s_over_%s" % (o, ref)]
            if not c:
                cells.append("—")
            elif not q:
                cells.append("%.2f" % float(c))
            else:
                q = float(q)
                cells.append("%.2f (%s)" % (float(c), "**%.3f**" % q if q < 1 else "%.3f" % q))
        print("| " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main(sys.argv[1])
