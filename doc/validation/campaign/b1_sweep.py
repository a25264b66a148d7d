#!/usr/bin/python3
"""Amendment B2's reruns of the sweep, with B4: once the sweep's own call has
ended and every point is finished, each point that main's aggregate.py finds
`unbalanced` is moved to results/campaign/superseded/sweep-first/ and run
once more from where its production began (b1_continue.py), with min_blocks
20 blocks after that start (at least 80) and max_blocks 40 more. By
amendment H a point that ends `accelerating` is continued the same way, with
min_blocks 20 after that start and max_blocks 360. A rerun's result is final.
Prints what it does; --dry-run only prints. Rerun to resume.

    doc/validation/campaign/b1_sweep.py [--dry-run] [--campaign DIR] [--sweep NAME] SWEEP_ARGS...
    doc/validation/campaign/b1_sweep.py --first-pass-done [--campaign DIR] [--S 5 | --sweep NAME]
    doc/validation/campaign/b1_sweep.py --all-done [--campaign DIR] [--S 5 | --sweep NAME]
    doc/validation/campaign/b1_sweep.py --unfinished [--campaign DIR] [--S 5 | --sweep NAME]
    doc/validation/campaign/b1_sweep.py --next [--campaign DIR] [--S 5 | --sweep NAME]

--first-pass-done exits 0 once every point has its first run finished (in the
sweep or moved aside for its rerun), 1 before: then the sweep's own call must
not run again, since it refuses a directory that a rerun's min_blocks changed.
--all-done exits 0 once the sweep is complete: every point finished, and
every point that was `unbalanced` or `accelerating` rerun to its end; 1 before.
--unfinished prints the sweep.py options that name the points whose first
run has not finished (--Nr ... --Nr-dry ... --cohesion ...), and exits 1
if there are none: the sweep's call runs only those, since the frozen
sweep.py would prepare a run restored from git (harvest.py) again.
--next prints the same options for the cheapest of those points only (the
smallest N_r, with cohesion first), and exits 1 if there are none: on a
machine that may not outlive the session (amendment G5), the points that fit
in one run first.
A first run restored from git has no restart files: its rerun runs from
its preparation, which on one rank is the same trajectory as B4's start
from where its production began.

SWEEP_ARGS are the sweep's own (RESUME_SWEEP's) sweep.py options other than
--Nr, --Nr-dry, --cohesion, --parallel, min_blocks and max_blocks. With
`--S 5` among them it reruns the S = 5 sweep's points (results/campaign/sweepS5,
first runs in superseded/sweepS5-first/). `--sweep sweepC4e4` works on
amendment E's sweep (results/campaign/sweepC4e4, its cohesive points only).
"""
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(os.path.dirname(HERE)))
sys.path.insert(0, os.path.join(ROOT, "examples", "chute"))
import aggregate  # noqa: E402
from layout import SCALES, SECOND_SWEEPS, run_name, run_sweep_point, scale, second_sweep  # noqa: E402
import rain_check  # noqa: E402


def b2_blocks(start):
    lo = max(start + 20, 80)
    return lo, lo + 40


# the verdicts that get one rerun from the block where production began: (min_blocks, max_blocks)
# of B2 for `unbalanced`, of H for `accelerating` (it had B2's 120 blocks and gets F1's 360)
RERUN_BLOCKS = {"unbalanced": b2_blocks, "accelerating": lambda start: (start + 20, 360)}


def points(S, spec):
    return [run_name(S, n, 1) for n in spec["cohesive"]] + [run_name(S, n, 0) for n in spec["dry"]]


def main(argv):
    dry = "--dry-run" in argv
    first_pass = "--first-pass-done" in argv
    all_done = "--all-done" in argv
    unfinished = "--unfinished" in argv
    cheapest = "--next" in argv
    sweep_args = [a for a in argv if a not in ("--dry-run", "--first-pass-done", "--all-done", "--unfinished",
                                               "--next")]
    campaign = os.path.join("results", "campaign")
    if "--campaign" in sweep_args:
        k = sweep_args.index("--campaign")
        campaign = sweep_args[k + 1]
        del sweep_args[k:k + 2]
    name = second_sweep(sweep_args)
    if name == "":
        print("b1_sweep.py: --sweep takes {}".format(", ".join(SECOND_SWEEPS)))
        return 2
    # --S stays among the sweep's arguments
    S = scale(sweep_args, remove=False)
    if S is None or (name and SECOND_SWEEPS[name]["S"] != S):
        print("b1_sweep.py: --S takes 10 or 5" + (", and {} is an S = {} sweep".format(
            name, SECOND_SWEEPS[name]["S"]) if name else ""))
        return 2
    spec = SECOND_SWEEPS[name] if name else SCALES[S]
    name = name or SCALES[S]["sweep"]
    sweep = os.path.join(campaign, name)
    first_dir = os.path.join(campaign, "superseded", name + "-first")
    waiting = [p for p in points(S, spec) if not os.path.isdir(os.path.join(first_dir, p)) and
               not os.path.exists(os.path.join(sweep, p, "analysis.done"))]
    if cheapest and waiting:
        waiting = [min(waiting, key=lambda p: (float(p.split("_")[1][2:]), not p.endswith("coh1")))]
    if unfinished or cheapest:
        nr = [p.split("_")[1][2:] for p in waiting if p.endswith("coh1")]
        dry = [p.split("_")[1][2:] for p in waiting if p.endswith("coh0")]
        if not waiting:
            return 1
        print(" ".join((["--Nr"] + nr if nr else []) + (["--Nr-dry"] + dry if dry else []) +
                       ["--cohesion"] + (["1"] if nr else []) + (["0"] if dry else [])))
        return 0
    if first_pass:
        print("b1_sweep.py: " + ("every first run of {} has finished".format(sweep) if not waiting else
                                 "first runs not finished: " + ", ".join(waiting)))
        return 1 if waiting else 0
    if all_done:
        waiting = []
        for p in points(S, spec):
            run = os.path.join(sweep, p)
            if not os.path.exists(os.path.join(run, "analysis.done")) or (
                    not os.path.isdir(os.path.join(first_dir, p)) and aggregate.analyze(run)["steady"] in RERUN_BLOCKS):
                waiting.append(p)
        print("b1_sweep.py: " + ("{} is complete".format(sweep) if not waiting else
                                 "not complete: " + ", ".join(waiting)))
        return 1 if waiting else 0
    plugin = sweep_args[sweep_args.index("--plugin") + 1]
    lmp = sweep_args[sweep_args.index("--lmp") + 1]
    for point in points(S, spec):
        run, first = os.path.join(sweep, point), os.path.join(first_dir, point)
        if os.path.isdir(first):
            if os.path.exists(os.path.join(run, "analysis.done")):
                continue    # rerun finished (the frozen sweep.py would prepare a restored one again)
            result = aggregate.analyze(first)
        else:
            if not os.path.exists(os.path.join(run, "analysis.done")):
                print("b1_sweep.py: {} has not finished".format(point))
                return 1
            result = aggregate.analyze(run)
            print("b1_sweep.py: {}: {}".format(point, result["steady"]))
            if result["steady"] not in RERUN_BLOCKS:
                continue
            if not dry:
                os.makedirs(first_dir, exist_ok=True)
                os.rename(run, first)
        # the decks the first run flowed with (amendment D's points have D1's)
        decks = rain_check.decks_of(first if os.path.isdir(first) else run).rstrip("/") or os.path.join(
            campaign, "chute-90f630b-prep76596ce")
        start = result["flow_blocks"]
        lo, hi = RERUN_BLOCKS[result["steady"]](int(start))
        nr, coh = point.split("_")[1][2:], point.split("coh")[1]
        cmd = [sys.executable, os.path.join(decks, "sweep.py"), "--preset", "validation", "--np", "1", "--Nr", nr,
               "--cohesion", coh, "--out", sweep] + sweep_args + [
                   "--set", "min_blocks={}".format(lo), "--set", "max_blocks={}".format(hi)]
        print("b1_sweep.py: {} ({}) again from block {}, min_blocks {}, max_blocks {}".format(
            point, result["steady"], start, lo, hi))
        restored = not os.path.exists(os.path.join(first if os.path.isdir(first) else run, "production.restart"))
        if restored:
            print("b1_sweep.py: {} has no restart files (restored from git): again from its preparation".format(point))
        if dry:
            print("  " + " ".join(cmd))
            continue
        if not os.path.isdir(run) and not restored:
            subprocess.run([sys.executable, os.path.join(HERE, "b1_continue.py"), first, run, "--lmp", lmp,
                            "--plugin", plugin, "--decks", decks], check=True)
        log_path = os.path.join(campaign, "b1_{}.log".format(name))
        rc = run_sweep_point("b1_sweep.py", point, cmd, log_path)
        if rc != 0:
            return rc
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
