#!/usr/bin/python3
"""Amendment B6a of doc/validation.md: the spread between preparations of the
N_r = 0 cell. Analyses each run with main's aggregate.py and prints, for
Qflux_mix, h and phi_mix, every run, the mean and sample standard deviation
over the steady ones, the median block error, and whether B6b applies (SD
more than twice the median block error) with r = SD / mean; then the same
for the quantities of amendment C's trends that exist without lubricant.

    doc/validation/campaign/ensemble.py [results/campaign]
"""
import glob
import os
import statistics
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))
sys.path.insert(0, os.path.join(ROOT, "examples", "chute"))
import aggregate  # noqa: E402

QUANTITIES = ("Qflux_mix", "h", "phi_mix")
# amendment C's trend quantities that N_r = 0 has (sigma, n_pl, n_ll are zero there)
TREND_QUANTITIES = ("u_mix", "u_bulk", "dv_bulk", "n_pp", "Z_p")


def main(argv):
    campaign = argv[0] if argv else os.path.join("results", "campaign")
    runs = [("scan, seed 4928459", os.path.join(campaign, "scan", "Nr0_C0_trno_strict", "S10_Nr0_coh0")),
            ("S = 5 scan, seed 7241", os.path.join(campaign, "scanS5", "Nr0_C0_trno_strict", "S5_Nr0_coh0"))]
    for d in sorted(glob.glob(os.path.join(campaign, "seedsN0", "seed*")), key=lambda p: int(p.split("seed")[-1])):
        runs.append(("seed " + d.split("seed")[-1], os.path.join(d, "S10_Nr0_coh0")))
    rows = []
    print("| run | verdict (block) | " + " | ".join(QUANTITIES) + " | wall-h |")
    print("|---|---|" + "---|" * len(QUANTITIES) + "---|")
    for name, d in runs:
        if not os.path.exists(os.path.join(d, "analysis.done")):
            print("| {} | not finished | ".format(name) + " | ".join("-" for _ in QUANTITIES) + " | - |")
            continue
        a = aggregate.analyze(d)
        rows.append(a)
        print("| {} | {} ({}) | ".format(name, a["steady"], a["flow_blocks"]) + " | ".join(
            "{:.3f} +- {:.3f}".format(a[q], a[q + "_err"]) for q in QUANTITIES) + " | {:.3f} |".format(a["wall_hours"]))
    ok = [a for a in rows if a["steady"] == "yes"]
    print("\n{} runs, {} steady:\n".format(len(rows), len(ok)))
    if len(ok) < 2:
        return 1
    spreads(ok, QUANTITIES)
    print("\nAmendment C's trend quantities:\n")
    spreads(ok, TREND_QUANTITIES)
    return 0


def spreads(ok, quantities):
    for q in quantities:
        vals = [a[q] for a in ok]
        mean, sd = statistics.mean(vals), statistics.stdev(vals)
        med = statistics.median(a[q + "_err"] for a in ok)
        print("- {}: mean {:.4g}, SD {:.3g} ({:.1f}% of the mean), median block error {:.3g}: "
              "SD/error {:.1f} -> {}".format(q, mean, sd, 100 * sd / mean, med, sd / med,
            "B6b applies, r = {:.3f}".format(sd / mean) if sd > 2 * med else "block errors stand"))


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
