#!/usr/bin/python3
"""Copy what the analysis reads of each finished campaign run into git's
tree, so that a finished point outlives the machine it ran on (amendment G):
from results/campaign/<sweep>/ and superseded/<sweep>-first/ into
doc/validation/runs/<sweep>/ and runs/<sweep>-first/. Restart files and dumps
stay behind; sweep.log keeps only the LAMMPS command lines (the decks),
the decks' own report lines (`in.flow: ...`: each block, window test and
the production, which validation.md quotes) and the loop-time and CPU-use
lines (the wall and core hours); the snapshots are saved in 64 colours. Each
copy is analysed again and must give the run's own row, or it is removed.

    doc/validation/campaign/harvest.py [--campaign DIR] [--into DIR] SWEEP...
    doc/validation/campaign/harvest.py --collect SWEEP [--into DIR] SWEEP_PY_ARGS...
    doc/validation/campaign/harvest.py --restore [--campaign DIR] [--into DIR]

A run already harvested is copied again only if its analysis.done is newer.
A kept run whose source has since been moved to superseded/<sweep>-first/
for its B2 rerun (and not finished again) is removed from runs/<sweep>/: its
copy is in runs/<sweep>-first/. --restore (SETUP.sh) puts each kept run
back into results/campaign/ where that has no run of that name, and had
none moved aside for a rerun before the call.
--collect runs examples/chute/sweep.py --collect with SWEEP_PY_ARGS (--spread,
--publish) on a temporary copy of runs/SWEEP (for amendment E's sweep with
the main sweep's N_r = 0 and dry runs, E2, those that are kept), so that the
kept copies stay as they are: the command that makes a sweep's published table.
"""
import argparse
import glob
import math
import re
import os
import shutil
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(os.path.dirname(HERE)))
sys.path.insert(0, os.path.join(ROOT, "examples", "chute"))
import aggregate  # noqa: E402
sys.path.insert(0, HERE)
from layout import SCALES, SECOND_SWEEPS, run_name  # noqa: E402

# what a deck prints of itself (in.prepare, in.flow, ...), as opposed to LAMMPS' thermo output
DECK_REPORT = re.compile(r"in\.\w+: ")
FILES = ("params.json", "flow.state", "system.txt", "profile_mix.txt", "profile_bulk.txt", "profile_lube.txt",
         "global.txt", "steady.txt", "sigma_histo.txt")
SNAPSHOTS = ("snapshot.png", "snapshot_vx.png")


def same(a, b):
    if isinstance(a, float) and isinstance(b, float):
        return a == b or (math.isnan(a) and math.isnan(b))
    return a == b


def analyze_copy(path):
    """aggregate.analyze of a copy, without the profiles.csv it writes (made again by a collect)."""
    result = aggregate.analyze(path)
    os.remove(os.path.join(path, "profiles.csv"))
    return result


def harvest_run(run, dest):
    tmp = dest + ".tmp"
    shutil.rmtree(tmp, ignore_errors=True)
    os.makedirs(os.path.join(tmp, "stress"))
    for name in FILES:
        if os.path.exists(os.path.join(run, name)):
            shutil.copy2(os.path.join(run, name), tmp)
    for path in glob.glob(os.path.join(run, "stress", "seg.*.txt")):
        shutil.copy2(path, os.path.join(tmp, "stress"))
    with open(os.path.join(run, "sweep.log"), errors="replace") as src, \
            open(os.path.join(tmp, "sweep.log"), "w") as out:
        out.write("# the LAMMPS command, deck report, loop-time and CPU-use lines of the run's sweep.log (harvest.py)\n")
        for line in src:
            # the command lines name the decks (rain_check.decks_of), the reports say what the
            # steady test saw, the others give the hours
            if aggregate.LOOP_TIME.match(line) or aggregate.CPU_USE.match(line) or DECK_REPORT.match(line) or (
                    line.startswith("# ") and " -in " in line):
                out.write(line)
    for name in SNAPSHOTS:
        if os.path.exists(os.path.join(run, name)):
            from PIL import Image
            Image.open(os.path.join(run, name)).convert("RGB").quantize(colors=64).save(
                os.path.join(tmp, name), optimize=True)
    shutil.copy2(os.path.join(run, "analysis.done"), tmp)
    try:
        want, got = aggregate.analyze(run), analyze_copy(tmp)
    except BaseException:
        shutil.rmtree(tmp)
        raise
    diff = [k for k in set(want) | set(got) if not same(want.get(k), got.get(k))]
    if diff:
        shutil.rmtree(tmp)
        raise RuntimeError("{}: the copy analyses differently in {}".format(run, ", ".join(sorted(diff))))
    shutil.rmtree(dest, ignore_errors=True)
    os.rename(tmp, dest)


def collect(into, sweep, sweep_args):
    """sweep.py --collect on a temporary copy of the kept runs of sweep."""
    runs = [os.path.join(into, sweep, r) for r in sorted(os.listdir(os.path.join(into, sweep)))]
    if sweep in SECOND_SWEEPS:
        S = SECOND_SWEEPS[sweep]["S"]
        main_sweep = os.path.join(into, SCALES[S]["sweep"])
        references = [os.path.join(main_sweep, run_name(S, n, 0 if n else 1)) for n in (0,) + SCALES[S]["dry"]]
        for run in references:
            # a reference the main sweep has not finished yet: sweep.py names it as not run
            if not os.path.exists(os.path.join(run, "analysis.done")):
                print("harvest.py: {} is not kept yet; left out".format(run))
        runs += [run for run in references if os.path.exists(os.path.join(run, "analysis.done"))]
    with tempfile.TemporaryDirectory() as tmp:
        for run in runs:
            if not os.path.exists(os.path.join(run, "analysis.done")):
                print("harvest.py: {} is not kept (not finished or not harvested)".format(run))
                return 1
            shutil.copytree(run, os.path.join(tmp, os.path.basename(run)))
        return subprocess.run([sys.executable, os.path.join(ROOT, "examples", "chute", "sweep.py"), "--collect",
                               "--out", tmp] + sweep_args).returncode


def restore(campaign, into):
    """Copy the kept runs into a campaign folder that lacks them."""
    # moved aside before this call: a rerun of that point is under way here
    moved = set(glob.glob(os.path.join(campaign, "superseded", "*-first", "S*_Nr*_coh*")))
    for kept in sorted(glob.glob(os.path.join(into, "*", "S*_Nr*_coh*", "analysis.done"))):
        kept = os.path.dirname(kept)
        sweep, name = os.path.basename(os.path.dirname(kept)), os.path.basename(kept)
        dest = os.path.join(campaign, "superseded", sweep, name) if sweep.endswith("-first") else \
            os.path.join(campaign, sweep, name)
        if os.path.exists(dest) or os.path.join(campaign, "superseded", sweep + "-first", name) in moved:
            continue
        os.makedirs(os.path.dirname(dest), exist_ok=True)
        shutil.copytree(kept, dest + ".tmp")
        os.rename(dest + ".tmp", dest)
        print("harvest.py: {} restored from {}".format(dest, os.path.relpath(kept, ROOT)))
    return 0


def main(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--campaign", default=os.path.join("results", "campaign"))
    p.add_argument("--into", default=os.path.join(ROOT, "doc", "validation", "runs"))
    p.add_argument("--collect", metavar="SWEEP")
    p.add_argument("--restore", action="store_true")
    args, rest = p.parse_known_args(argv)
    if args.collect:
        return collect(args.into, args.collect, rest)
    if args.restore:
        if rest:
            p.error("--restore takes --campaign and --into only")
        return restore(args.campaign, args.into)
    args.sweeps = rest
    if not rest or any(a.startswith("-") for a in rest):
        p.error("give the sweeps to harvest (folders of --campaign), and no other option")
    for sweep in args.sweeps:
        for dest in sorted(glob.glob(os.path.join(args.into, sweep, "S*_Nr*_coh*"))):
            run = os.path.join(args.campaign, sweep, os.path.basename(dest))
            moved = os.path.join(args.campaign, "superseded", sweep + "-first", os.path.basename(dest))
            if os.path.isdir(moved) and not os.path.exists(os.path.join(run, "analysis.done")):
                shutil.rmtree(dest)
                print("harvest.py: {} removed: moved to {} for its rerun".format(os.path.relpath(dest, ROOT), moved))
        for src, name in ((os.path.join(args.campaign, sweep), sweep),
                          (os.path.join(args.campaign, "superseded", sweep + "-first"), sweep + "-first")):
            for done in sorted(glob.glob(os.path.join(src, "S*_Nr*_coh*", "analysis.done"))):
                run = os.path.dirname(done)
                if os.path.islink(run):
                    continue
                dest = os.path.join(args.into, name, os.path.basename(run))
                mark = os.path.join(dest, "analysis.done")
                if os.path.exists(mark) and os.path.getmtime(mark) >= os.path.getmtime(done):
                    continue
                os.makedirs(os.path.dirname(dest), exist_ok=True)
                harvest_run(run, dest)
                r = analyze_copy(dest)
                print("harvest.py: {} -> {} ({}, Qflux_mix {:.2f} +- {:.2f})".format(
                    run, os.path.relpath(dest, ROOT), r["steady"], r["Qflux_mix"], r["Qflux_mix_err"]))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
