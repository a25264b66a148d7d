#!/usr/bin/python3
"""Exit 0 when every point of the strict scan is final, so that R3 may be
applied to the whole scan (doc/validation.md): a point is final when its run
has finished and is steady by main's aggregate.py (amendment A1), or when it
is the B1 rerun of a first run that was not (whatever its verdict). Otherwise
it names the points that are not final and exits 1. With --liggghts it also
waits for what R4 needs: the coulomb liggghts point at R3's choice and the
liggghts N_r = 0 and dry references. --S 5 judges the S = 5 scan (plan "S = 5
under the final protocol": N_r = 25, C = 1e4, 2e4, 4e4; R4 not repeated).

    doc/validation/campaign/scan_final.py [--S 5] [--liggghts] [results/campaign]
"""
import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))
sys.path.insert(0, os.path.join(ROOT, "examples", "chute"))
import aggregate  # noqa: E402
import regime_scan  # noqa: E402
from layout import SCALES, run_name, scale  # noqa: E402


def main(argv):
    liggghts = "--liggghts" in argv
    argv = [a for a in argv if a != "--liggghts"]
    S = scale(argv)
    if S is None or (liggghts and S != "10"):
        print("scan_final.py: --S takes 10 or 5, and --liggghts only S = 10 (R4 is not repeated at S = 5)")
        return 2
    nr, bonds, scan, first = (SCALES[S][k] for k in ("scan_nr", "bonds", "scan", "scan_first"))
    campaign = argv[0] if argv else os.path.join("results", "campaign")
    points = ["Nr0_C0_trno_strict", "Nr{}_C0_trno_strict".format(nr)] + [
        "Nr{}_C{}_tr{}_strict".format(nr, c, tr) for tr in ("no", "yes") for c in bonds]
    waiting = not_final(campaign, S, scan, first, points)
    if liggghts and not waiting:
        rows = regime_scan.collect(os.path.join(campaign, scan), reanalyze=True)
        regime_scan.margins(rows)
        best = regime_scan.choose(rows)
        if best is None:
            waiting = ["R3's choice (none)"]
        else:
            twin = "Nr{}_C{:g}_tr{}_liggghts".format(nr, float(best["C"]), best["tangential_reduce"])
            waiting = not_final(campaign, S, scan, first,
                                ["Nr0_C0_trno_liggghts", "Nr{}_C0_trno_liggghts".format(nr), twin])
    if waiting:
        print("scan_final.py: not final: " + ", ".join(waiting))
        return 1
    print("scan_final.py: every {}S = {} scan point is final".format("" if liggghts else "strict ", S))
    return 0


def not_final(campaign, S, scan, first, points):
    waiting = []
    for p in points:
        run = os.path.join(campaign, scan, p, run_name(S, p.split("_")[0][2:], 0 if "_C0_" in p else 1))
        rerun = os.path.isdir(os.path.join(campaign, first, p))
        if not os.path.exists(os.path.join(campaign, scan, p, "results.csv")):
            waiting.append(p + (" (B1 rerun running)" if rerun else " (running)"))
            continue
        verdict = aggregate.analyze(run)["steady"]
        if verdict in ("accelerating", "unbalanced") and not rerun:
            waiting.append("{} ({}: B1 rerun due)".format(p, verdict))
    return waiting


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
