#!/usr/bin/python3
"""Sweep driver for the granlube chute: runs in.prepare, in.flow and in.analysis
for a list of lubricant number ratios N_r, with cohesion on and/or off, under
mpirun; resumable (finished stages are not repeated, a killed production run
continues from its last restart file); collects one CSV row per run and plots.

    examples/chute/sweep.py --preset demo
    examples/chute/sweep.py --preset paper --np 16 --out results/paper
    examples/chute/sweep.py --preset demo --Nr 0 10 25 50 --cohesion 1 0
    examples/chute/sweep.py --preset paper --cost     # estimated core-hours only

Python 3 with numpy and matplotlib from Debian (python3-numpy,
python3-matplotlib). See doc/chute.md for every quantity.
"""

import argparse
import concurrent.futures as cf
import csv
import math
import os
import re
import shutil
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, HERE)
import aggregate  # noqa: E402

# Values are passed to the decks as -var NAME VALUE; lists are swept.
PRESETS = {
    # CI-sized: a few seconds, checks the whole workflow end to end
    "test": dict(S=5, nbulk=32, Nr=[0, 4], cohesion=[1], dt=4e-5, dt_dry=6e-5,
                 settle_max=0.6, settle_block=0.2, settle_tol=1e-6, block=0.2,
                 min_blocks=2, max_blocks=3, window=2, travel=1.0, prod_max=1.0,
                 nsnap=5, nrestart=2, np=1),
    # tools/demo: one cohesive case with analysis and plots, ~10 min on 2 cores.
    # S = 5 and N_r = 25 give N_r/(4 S^2) = 0.25, the paper's N_r = 100 at S = 10.
    "demo": dict(S=5, nbulk=100, Nr=[25], cohesion=[1], dt=2e-5, dt_dry=6e-5,
                 settle_max=5.0, settle_block=0.5, settle_tol=1e-5, block=1.0,
                 min_blocks=4, max_blocks=12, window=3, travel=20.0, prod_max=8.0,
                 nsnap=80, nrestart=4, np=2),
    # the study: S = 10, ~200 bulk spheres (5 x 5 cell filled to ~7 d_p), its
    # time steps, >= 2000 d_p of travel and 1000 snapshots (cluster scale)
    "paper": dict(S=10, nbulk=200, Nr=[0, 100, 300, 600, 1000], cohesion=[1, 0],
                  dt=1e-5, dt_dry=6e-5, settle_max=40.0, settle_block=0.5,
                  settle_tol=1e-6, block=1.0, min_blocks=10, max_blocks=2000,
                  window=5, travel=2000.0, prod_max=1e9, nsnap=1000, nrestart=50,
                  np=4),
}
DECK_VARS = ["S", "nbulk", "settle_max", "settle_block", "settle_tol", "block",
             "min_blocks", "max_blocks", "window", "travel", "prod_max", "nsnap",
             "nrestart"]


def fail(msg):
    sys.stderr.write("sweep.py: error: " + msg + "\n")
    sys.exit(2)


def parse_args(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--preset", default="demo", help="test, demo or paper (default demo)")
    p.add_argument("--Nr", type=float, nargs="+", help="lubricant spheres per bulk sphere")
    p.add_argument("--Nr-dry", type=float, nargs="+", dest="Nr_dry",
                   help="N_r values of the runs without cohesion (default: those of --Nr)")
    p.add_argument("--cohesion", type=int, nargs="+", choices=[0, 1],
                   help="1: bulk-lubricant cohesion (C from the preset or --set C=...), 0: none")
    p.add_argument("--S", type=float, help="size ratio d_p/d_l")
    p.add_argument("--np", type=int, help="MPI ranks per run")
    p.add_argument("--set", action="append", default=[], metavar="NAME=VALUE",
                   help="override a preset value or pass any deck variable")
    p.add_argument("--parallel", type=int, default=1,
                   help="independent runs side by side (each with --np ranks)")
    p.add_argument("--out", help="results directory (default results/<preset>)")
    p.add_argument("--publish", metavar="DIR",
                   help="also copy results.csv and results.md (as DIR.csv, DIR.md) and the plots (into DIR/)")
    p.add_argument("--lmp", default=os.path.join(ROOT, "build", "lmp"))
    p.add_argument("--plugin", default=os.path.join(ROOT, "build", "granlubeplugin.so"))
    p.add_argument("--table", default=os.path.join(ROOT, "potentials", "paper_table2.sjkr"))
    p.add_argument("--movie", action="store_true", help="side-view movie (needs ffmpeg)")
    p.add_argument("--cost", action="store_true",
                   help="print the estimated cost from a measured throughput and stop")
    p.add_argument("--throughput", type=float, default=None,
                   help="atom-steps per core-second for --cost (default 6.5e6: the full-size N_r = 300 cell, doc/chute.md)")
    return p.parse_args(argv)


def build_config(args):
    if args.preset not in PRESETS:
        fail("unknown preset '{}' (choose from {})".format(args.preset, ", ".join(PRESETS)))
    cfg = dict(PRESETS[args.preset])
    if args.Nr is not None:
        cfg["Nr"] = args.Nr
    cfg["Nr_dry"] = args.Nr_dry if args.Nr_dry is not None else cfg["Nr"]
    if args.cohesion is not None:
        cfg["cohesion"] = args.cohesion
    if args.S is not None:
        cfg["S"] = args.S
    if args.np is not None:
        cfg["np"] = args.np
    extra = {}
    for item in args.set:
        if "=" not in item:
            fail("--set needs NAME=VALUE, got '{}'".format(item))
        k, v = item.split("=", 1)
        if k in cfg and not isinstance(cfg[k], list):
            cfg[k] = type(cfg[k])(float(v)) if isinstance(cfg[k], (int, float)) else v
        else:
            extra[k] = v
    cfg["extra"] = extra
    for nr in cfg["Nr"] + cfg["Nr_dry"]:
        if nr < 0 or not math.isfinite(nr):
            fail("N_r must be >= 0, got {}".format(nr))
    if cfg["S"] < 1:
        fail("size ratio S must be >= 1, got {}".format(cfg["S"]))
    if cfg["np"] < 1:
        fail("--np must be >= 1, got {}".format(cfg["np"]))
    if args.parallel < 1:
        fail("--parallel must be >= 1, got {}".format(args.parallel))
    if cfg["nbulk"] < 1:
        fail("nbulk must be >= 1, got {}".format(cfg["nbulk"]))
    return cfg


def run_name(S, nr, coh):
    return "S{:g}_Nr{:g}_coh{}".format(S, nr, coh)


def mpi_prefix(np_):
    if np_ <= 1:
        return []
    cmd = ["mpirun", "-np", str(np_), "--oversubscribe"]
    return cmd


def lammps_env():
    env = dict(os.environ)
    env.setdefault("OMP_NUM_THREADS", "1")
    if hasattr(os, "geteuid") and os.geteuid() == 0:
        env["OMPI_ALLOW_RUN_AS_ROOT"] = "1"
        env["OMPI_ALLOW_RUN_AS_ROOT_CONFIRM"] = "1"
    return env


THERMO = re.compile(r"^\s*(\d+)\s+[-+0-9.eE]")


def run_lammps(label, cmd, logfile, end_step=None):
    """Run LAMMPS, stream its screen output to a log, report progress."""
    t0 = time.time()
    last_report = 0.0
    first_step = None
    with open(logfile, "a") as log:
        log.write("# " + " ".join(cmd) + "\n")
        proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                                text=True, env=lammps_env(), bufsize=1)
        for line in proc.stdout:
            log.write(line)
            m = THERMO.match(line)
            if m:
                step = int(m.group(1))
                if first_step is None:
                    first_step = step
                now = time.time()
                if now - last_report > 20:
                    last_report = now
                    msg = "  {} step {}".format(label, step)
                    if end_step and step > first_step:
                        rate = (step - first_step) / (now - t0)
                        msg += " of {} (ETA {:.0f} s)".format(end_step, (end_step - step) / rate)
                    print(msg, flush=True)
            if line.startswith("ERROR") or "WARNING: no steady" in line or line.startswith("production"):
                print("  " + line.rstrip(), flush=True)
        rc = proc.wait()
    if rc != 0:
        fail("{} failed (exit {}); see {}".format(label, rc, logfile))
    return time.time() - t0


def read_vars(path):
    values = {}
    with open(path) as f:
        for line in f:
            parts = line.split()
            if len(parts) >= 4 and parts[0] == "variable":
                values[parts[1]] = parts[-1]
    return values


def run_one(cfg, args, outdir, nr, coh, index, total):
    name = run_name(cfg["S"], nr, coh)
    rundir = os.path.join(outdir, name)
    os.makedirs(rundir, exist_ok=True)
    log = os.path.join(rundir, "sweep.log")
    dt = cfg["dt_dry"] if nr == 0 else cfg["dt"]
    common = ["-var", "plugin", args.plugin, "-var", "deckdir", HERE, "-var", "out", rundir,
              "-var", "dt", repr(dt), "-log", os.path.join(rundir, "log.lammps")]
    base = mpi_prefix(cfg["np"]) + [args.lmp]
    print("[{}/{}] {} (np {})".format(index, total, name, cfg["np"]), flush=True)

    if not os.path.exists(os.path.join(rundir, "prepared.restart")):
        deck = ["-in", os.path.join(HERE, "in.prepare"), "-var", "Nr", repr(nr),
                "-var", "cohesion", str(coh), "-var", "table", args.table]
        for k in DECK_VARS:
            deck += ["-var", k, repr(cfg[k])]
        for k, v in cfg["extra"].items():
            deck += ["-var", k, v]
        t = run_lammps(name + " prepare", base + deck + common, log)
        print("  prepared in {:.0f} s".format(t), flush=True)

    if not os.path.exists(os.path.join(rundir, "final.restart")):
        deck = ["-in", os.path.join(HERE, "in.flow")]
        for k in DECK_VARS:
            deck += ["-var", k, repr(cfg[k])]
        for k, v in cfg["extra"].items():
            deck += ["-var", k, v]
        if args.movie:
            deck += ["-var", "movie", "1"]
        end = None
        vars_file = os.path.join(rundir, "production.vars")
        if os.path.exists(vars_file):
            end = int(float(read_vars(vars_file)["prod_end"]))
            candidates = [os.path.join(rundir, f) for f in ("resume.a.restart", "resume.b.restart")]
            candidates = [c for c in candidates if os.path.exists(c)]
            resume = max(candidates, key=lambda c: os.stat(c).st_mtime_ns) if candidates else \
                os.path.join(rundir, "production.restart")
            deck += ["-var", "resume", "1", "-var", "resume_file", resume]
            print("  resuming production from " + os.path.basename(resume), flush=True)
        t = run_lammps(name + " flow", base + deck + common, log, end)
        print("  flow and production in {:.0f} s".format(t), flush=True)

    if not os.path.exists(os.path.join(rundir, "global.txt")) or \
            os.path.getmtime(os.path.join(rundir, "global.txt")) < \
            os.path.getmtime(os.path.join(rundir, "final.restart")):
        deck = ["-in", os.path.join(HERE, "in.analysis")]
        for k, v in cfg["extra"].items():
            deck += ["-var", k, v]
        t = run_lammps(name + " analysis", base + deck + common, log)
        print("  analysis in {:.0f} s".format(t), flush=True)

    # identification first, then the deck variables given with --set, then the measurements
    result = dict(run=name, S=cfg["S"], Nr=nr, Nr_per_saturation=nr / (4 * cfg["S"] ** 2),
                  cohesion=coh, dt=dt, nbulk_target=cfg["nbulk"])
    result.update(cfg["extra"])
    if not coh and "C" in result:
        result["C"] = 0
    result.update(aggregate.analyze(rundir))
    return result


def estimate_cost(cfg, throughput):
    """Core-hours per run from atom count, steps and a measured throughput."""
    rows = []
    for nr in cfg["Nr"]:
        dt = cfg["dt_dry"] if nr == 0 else cfg["dt"]
        atoms = cfg["nbulk"] * (1 + nr) + 25
        # settling, steady-state search (assume 30 blocks), production at ~1 d_p/tau
        time_units = cfg["settle_max"] / 2 + 30 * cfg["block"] + min(cfg["travel"], cfg["prod_max"])
        steps = time_units / dt
        rows.append((nr, atoms, steps, atoms * steps / throughput / 3600.0))
    return rows


def main(argv):
    args = parse_args(argv)
    cfg = build_config(args)
    if args.cost:
        thr = args.throughput or 6.5e6
        print("# preset {}: N_r, atoms, steps, core-hours at {:.3g} atom-steps/core-s".format(
            args.preset, thr))
        for nr, atoms, steps, ch in estimate_cost(cfg, thr):
            print("{:8g} {:9d} {:12.3g} {:10.1f}".format(nr, atoms, steps, ch))
        return 0
    for path, what in ((args.lmp, "LAMMPS executable"), (args.plugin, "granlube plugin")):
        if not os.path.exists(path):
            fail("{} not found at {} (build with tools/demo or cmake --build build)".format(what, path))
    outdir = os.path.abspath(args.out or os.path.join(ROOT, "results", args.preset))
    os.makedirs(outdir, exist_ok=True)
    runs = [(nr, coh) for coh in cfg["cohesion"] for nr in (cfg["Nr"] if coh else cfg["Nr_dry"])]
    # without lubricant cohesion changes nothing: run N_r = 0 once, plot it in both series
    shared_zero = (0, 1) in runs and (0, 0) in runs
    if shared_zero:
        runs.remove((0, 0))
    with cf.ThreadPoolExecutor(max_workers=args.parallel) as pool:
        futures = [pool.submit(run_one, cfg, args, outdir, nr, coh, k, len(runs))
                   for k, (nr, coh) in enumerate(runs, 1)]
        results = [f.result() for f in futures]
    csv_path = os.path.join(outdir, "results.csv")
    keys = list(results[0].keys())
    with open(csv_path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=keys)
        w.writeheader()
        for r in results:
            w.writerow(r)
    md_path = os.path.join(outdir, "results.md")
    with open(md_path, "w") as f:
        f.write(aggregate.table(results))
    print("results: " + csv_path + ", " + md_path, flush=True)
    series = list(results)
    if shared_zero:
        series += [dict(r, cohesion=0) for r in results if r["Nr"] == 0 and r["cohesion"] == 1]
    plots = aggregate.plot(outdir, series)
    print("plots: " + ", ".join(os.path.relpath(p, outdir) for p in plots), flush=True)
    if args.publish:
        dest = os.path.abspath(args.publish)
        os.makedirs(dest, exist_ok=True)
        shutil.copy(csv_path, dest + ".csv")
        shutil.copy(md_path, dest + ".md")
        for p in plots:
            shutil.copy(p, dest)
        print("published: " + dest, flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
