#!/usr/bin/python3
"""Copy what the analysis reads of each finished campaign run into git's
tree, so that a finished point outlives the machine it ran on (amendment G):
from results/campaign/<sweep>/ and superseded/<sweep>-first/ into
doc/validation/runs/<sweep>/ and runs/<sweep>-first/. Restart files and dumps
stay behind; sweep.log keeps only LAMMPS' loop-time and CPU-use lines (the
run's wall and core hours); the snapshots are saved in 64 colours. Each
copy is analysed again and must give the run's own row, or it is removed.

    doc/validation/campaign/harvest.py [--campaign DIR] [--into DIR] SWEEP...
    doc/validation/campaign/harvest.py --collect SWEEP [--into DIR] SWEEP_PY_ARGS...

A run already harvested is copied again only if its analysis.done is newer.
--collect runs examples/chute/sweep.py --collect with SWEEP_PY_ARGS (--spread,
--publish) on a temporary copy of runs/SWEEP (for amendment E's sweep with
the main sweep's N_r = 0 and dry runs, E2), so that the kept copies stay
as they are: the command that makes a sweep's published table.
"""
import argparse
import glob
import math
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
        out.write("# the loop-time and CPU-use lines of the run's sweep.log (harvest.py)\n")
        for line in src:
            if aggregate.LOOP_TIME.match(line) or aggregate.CPU_USE.match(line):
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
        runs += [os.path.join(main_sweep, run_name(S, n, 0 if n else 1)) for n in (0,) + SCALES[S]["dry"]]
    with tempfile.TemporaryDirectory() as tmp:
        for run in runs:
            if not os.path.exists(os.path.join(run, "analysis.done")):
                print("harvest.py: {} is not kept (not finished or not harvested)".format(run))
                return 1
            shutil.copytree(run, os.path.join(tmp, os.path.basename(run)))
        return subprocess.run([sys.executable, os.path.join(ROOT, "examples", "chute", "sweep.py"), "--collect",
                               "--out", tmp] + sweep_args).returncode


def main(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--campaign", default=os.path.join("results", "campaign"))
    p.add_argument("--into", default=os.path.join(ROOT, "doc", "validation", "runs"))
    p.add_argument("--collect", metavar="SWEEP")
    args, rest = p.parse_known_args(argv)
    if args.collect:
        return collect(args.into, args.collect, rest)
    args.sweeps = rest
    if not rest or any(a.startswith("-") for a in rest):
        p.error("give the sweeps to harvest (folders of --campaign), and no other option")
    for sweep in args.sweeps:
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
