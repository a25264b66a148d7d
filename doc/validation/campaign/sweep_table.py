#!/usr/bin/python3
"""The S = 10 sweep's table in doc/validation.md, from a published CSV
(harvest.py --collect ... --publish): one row per point, block errors, the
flux against N_r = 0, and the hours.

    doc/validation/campaign/sweep_table.py CSV [--without-references]

--without-references leaves out N_r = 0 and the dry points (amendment E's
table: they are the main sweep's, E2).
"""
import csv
import math
import sys

HEADER = ("| point | window test (block) | production trend, mu (SE) | verdict | Qflux_mix | x N_r = 0 | "
          "Qflux_bulk | h | <phi> | coverage | Z_p | mu_cell | rain fraction | wall-h | core-h |")


def lines(rows, references=True):
    zero = next(r for r in rows if float(r["Nr"]) == 0)
    q0, e0 = float(zero["Qflux_mix"]), float(zero["Qflux_mix_err"])
    out = [HEADER, "|" + "---|" * (HEADER.count("|") - 1)]
    # N_r = 0, the cohesive points, then the dry ones, each by N_r
    for r in sorted(rows, key=lambda r: (float(r["Nr"]) > 0, -int(r["cohesion"]), float(r["Nr"]))):
        f = lambda k: float(r[k])  # noqa: E731
        dry = f("Nr") > 0 and not int(r["cohesion"])
        if not references and (f("Nr") == 0 or dry):
            continue
        q, e = f("Qflux_mix"), f("Qflux_mix_err")
        ratio = "-" if f("Nr") == 0 else "{:.2f} +- {:.2f}".format(q / q0, q / q0 * math.hypot(e / q, e0 / q0))
        out.append("| N_r = {:g}{} | {} ({}) | {:+.1f}, {:+.1f} | {} | {:.2f} +- {:.2f} | {} | {:.2f} +- {:.2f} | "
                   "{:.2f} +- {:.2f} | {:.3f} | {:.2f} | {:.1f} | {:.3f} +- {:.3f} | {:.2f} | {:.2f} | {:.2f} |".format(
                       f("Nr"), ", dry" if dry else "", r["steady_window"], r["flow_blocks"], f("prod_trend_t"),
                       f("prod_mu_t"), r["steady"], q, e, ratio, f("Qflux_bulk"), f("Qflux_bulk_err"), f("h"),
                       f("h_err"), f("phi_mix"), f("sigma"), f("Z_p"), f("mu_cell"), f("mu_cell_err"),
                       f("rain_fraction"), f("wall_hours"), f("core_hours")))
    return out


def main(argv):
    if not argv or argv[0].startswith("-"):
        print(__doc__.strip())
        return 2
    with open(argv[0]) as f:
        rows = list(csv.DictReader(f))
    print("\n".join(lines(rows, "--without-references" not in argv[1:])))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
