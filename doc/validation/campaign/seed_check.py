#!/usr/bin/python3
"""The seed check of doc/validation.md: the sweep reruns the scan's
intermediate N_r (S = 10: 100, S = 5: 25) with another seed, cohesive at the
scan's choice and dry, and the two runs of each pair should differ by less
than 2 combined block errors (the rule written before the runs). Amendment
B6b adds that the same check with the spread between preparations (r = 0.185
for Qflux_mix, 0.026 for h, none for phi_mix) tests whether B6a's N_r = 0
spread holds at that N_r. Prints, per pair and quantity, both values, the
difference and the two margins. Both runs are analysed by main's
aggregate.py; a pair with a run that is not steady (`yes`) is not compared.

    doc/validation/campaign/seed_check.py [--S 5 | --sweep NAME] [results/campaign]

With `--sweep sweepC4e4`: amendment E's sweep, whose N_r = 100 repeats the
scan's C = 4e4 point (its dry run is the main sweep's, checked without it).
"""
import json
import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))
sys.path.insert(0, os.path.join(ROOT, "examples", "chute"))
import aggregate  # noqa: E402
import findings  # noqa: E402
from layout import SCALES, SECOND_SWEEPS, run_name, scale, second_sweep  # noqa: E402

SPREAD = {"Qflux_mix": 0.185, "h": 0.026, "phi_mix": 0.0}  # B6b


def scan_twin(scan, run):
    """The scan point that the sweep run repeats with another seed."""
    with open(os.path.join(run, "params.json")) as f:
        p = json.load(f)
    deck, coh = p["deck"], p["cohesion"]
    name = "Nr{:g}_C{:g}_tr{}_{}".format(float(deck["Nr"]), float(deck["C"]) if coh else 0.0,
                                         deck["tangential_reduce"] if coh else "no", deck["coulomb"])
    return os.path.join(scan, name, os.path.basename(run)), deck["seed"]


def main(argv):
    name = second_sweep(argv)
    if name == "" or (name and "--S" in argv):
        print("seed_check.py: --sweep takes {} (and no --S)".format(", ".join(SECOND_SWEEPS)))
        return 2
    S = SECOND_SWEEPS[name]["S"] if name else scale(argv)
    if S is None:
        print("seed_check.py: --S takes 10 or 5")
        return 2
    nr, sweep, scan = (SCALES[S][k] for k in ("scan_nr", "sweep", "scan"))
    spec = SECOND_SWEEPS[name] if name else SCALES[S]
    sweep = name or sweep
    campaign = argv[0] if argv else os.path.join("results", "campaign")
    status = 0
    for coh in [c for c, points in ((1, spec["cohesive"]), (0, spec["dry"])) if nr in points]:
        run = os.path.join(campaign, sweep, run_name(S, nr, coh))
        if not os.path.exists(os.path.join(run, "analysis.done")):
            print("seed_check.py: {} has not finished".format(run))
            status = 1
            continue
        twin, seed = scan_twin(os.path.join(campaign, scan), run)
        if not os.path.exists(os.path.join(twin, "analysis.done")):
            print("seed_check.py: its scan twin {} has not finished".format(twin))
            status = 1
            continue
        a, b = aggregate.analyze(twin), aggregate.analyze(run)
        print("{} (seed {}, {}) against {} ({}):".format(run, seed, b["steady"], twin, a["steady"]))
        if a["steady"] != "yes" or b["steady"] != "yes":
            print("  not compared: both runs must be steady")
            continue
        for q, r in SPREAD.items():
            # sweep minus scan, in combined errors without and with the spread
            m_block, m_spread = (findings.compare(b, a, q, spread=spread)[1] for spread in (None, {q: r}))
            print("  {}: scan {:.4g} +- {:.2g}, sweep {:.4g} +- {:.2g}; difference {:+.3g} = {:+.1f} block errors "
                  "({}){}".format(q, a[q], a[q + "_err"], b[q], b[q + "_err"], b[q] - a[q], m_block,
                                  "within 2" if abs(m_block) < 2 else "not within 2",
                                  ", {:+.1f} with B6b's spread".format(m_spread) if r else ""))
    return status


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
