#!/usr/bin/python3
"""Amendment D2 of doc/validation.md for one sweep: every finished point run
with the old decks that rain_check.py finds `braked` (and every point named
with --restart, whose old-decks flow is dropped unfinished, D3) is moved to
results/campaign/superseded/<sweep>-braked/ and run again with D1's decks
from its own prepared.restart (the same with both decks), with the sweep's
own settings. Prints what it does; --dry-run only prints. Rerun to resume.

    doc/validation/campaign/d2_rerun.py [--dry-run] [--campaign DIR] [--restart POINT ...] -- SWEEP_ARGS...

SWEEP_ARGS are the sweep's sweep.py options other than --Nr, --Nr-dry,
--cohesion and --parallel (min_blocks and max_blocks included); with `--S 5`
among them it works on the S = 5 sweep.
"""
import os
import shutil
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(HERE))), "examples", "chute"))
import rain_check  # noqa: E402
from layout import SCALES, run_name, run_sweep_point, scale  # noqa: E402

RAIN_D = "chute-90f630b-prep76596ce-rainD"


def main(argv):
    if "--" not in argv:
        print(__doc__.strip())
        return 2
    k = argv.index("--")
    own, sweep_args = argv[:k], argv[k + 1:]
    dry = "--dry-run" in own
    campaign = own[own.index("--campaign") + 1] if "--campaign" in own else os.path.join("results", "campaign")
    restart = []
    if "--restart" in own:
        for word in own[own.index("--restart") + 1:]:
            if word.startswith("--"):
                break
            restart.append(word)
    S = scale(sweep_args, remove=False)
    if S is None:
        print("d2_rerun.py: --S takes 10 or 5")
        return 2
    sweep = os.path.join(campaign, SCALES[S]["sweep"])
    braked_dir = os.path.join(campaign, "superseded", SCALES[S]["sweep"] + "-braked")
    points = [(n, 1) for n in SCALES[S]["cohesive"]] + [(n, 0) for n in SCALES[S]["dry"]]
    for nr, coh in points:
        point = run_name(S, nr, coh)
        run, old = os.path.join(sweep, point), os.path.join(braked_dir, point)
        if not os.path.isdir(old):
            if not os.path.isdir(run) or rain_check.decks_of(run).rstrip("/").endswith("-rainD"):
                continue
            if point in restart:
                why = "its old-decks flow is dropped (D3)"
            elif os.path.exists(os.path.join(run, "analysis.done")):
                c = rain_check.check(run)
                print("d2_rerun.py: {}: B = {:.4f} +- {:.4f}: {}".format(point, c.get("brake", 0.0),
                                                                        c.get("brake_se", 0.0), c.get("verdict", "stands")))
                if c.get("verdict") != "braked":
                    continue
                why = "braked"
            else:
                continue
            if not os.path.exists(os.path.join(run, "prepared.restart")):
                print("d2_rerun.py: {} has no prepared.restart".format(point))
                return 1
            print("d2_rerun.py: {} ({}): moved to {}, run again with {}".format(point, why, braked_dir, RAIN_D))
            if dry:
                continue
            os.makedirs(braked_dir, exist_ok=True)
            os.rename(run, old)
        if not os.path.isdir(run) and not dry:
            os.makedirs(run)
            shutil.copy2(os.path.join(old, "prepared.restart"), run)
        cmd = [sys.executable, os.path.join(campaign, RAIN_D, "sweep.py"), "--preset", "validation", "--np", "1",
               "--Nr", "{:g}".format(nr), "--cohesion", str(coh), "--out", sweep] + sweep_args
        print("  " + " ".join(cmd), flush=True)
        if dry:
            continue
        log_path = os.path.join(campaign, "d2_{}.log".format(SCALES[S]["sweep"]))
        rc = run_sweep_point("d2_rerun.py", point, cmd, log_path)
        if rc != 0:
            return rc
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
