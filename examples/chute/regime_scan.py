#!/usr/bin/python3
"""Regime scan for the chute (issue: reproduce the study): at one intermediate
N_r and at N_r = 0, vary what the study leaves loose (cohesion energy density C,
the Coulomb reference force with cohesion: tangential_reduce) and map where the
cohesive lubricant speeds the flow up and where it jams it.

    examples/chute/regime_scan.py [--parallel 2] [--out results/scan]

Each point is a sweep.py run (demo scale unless --preset says otherwise),
resumable; independent points run side by side on one rank each (in the 5 d_p
cell two runs on one rank each beat one run on two ranks, doc/benchmarks.md).
Writes regime_map.csv and regime_map.png into --out and, with --publish, into
doc/validation/.
"""

import argparse
import concurrent.futures as cf
import csv
import os
import shutil
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))


def point_dir(out, nr, c, tr):
    return os.path.join(out, "Nr{:g}_C{:g}_tr{}".format(nr, c, tr))


def run_point(args, nr, c, tr):
    out = point_dir(args.out, nr, c, tr)
    cmd = [sys.executable, os.path.join(HERE, "sweep.py"), "--preset", args.preset, "--np", "1",
           "--Nr", repr(nr), "--cohesion", "1" if c > 0 else "0", "--out", out,
           "--set", "C={:g}".format(c), "--set", "tangential_reduce=" + tr]
    for item in args.set:
        cmd += ["--set", item]
    with open(os.path.join(args.out, "scan.log"), "a") as log:
        log.write("# " + " ".join(cmd) + "\n")
        log.flush()
        p = subprocess.run(cmd, stdout=log, stderr=subprocess.STDOUT)
    if p.returncode != 0:
        raise RuntimeError("point C={} tangential_reduce={} failed; see {}".format(c, tr, out))
    row = list(csv.DictReader(open(os.path.join(out, "results.csv"))))[0]
    row.update(C=c, tangential_reduce=tr)
    return row


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--preset", default="demo")
    ap.add_argument("--Nr", type=float, default=25.0, help="the intermediate N_r (default 25 at S = 5)")
    ap.add_argument("--C", type=float, nargs="+", default=[1e4, 2e4, 4e4, 8e4])
    ap.add_argument("--tangential-reduce", nargs="+", default=["no", "yes"])
    ap.add_argument("--parallel", type=int, default=2)
    ap.add_argument("--set", action="append", default=[], metavar="NAME=VALUE")
    ap.add_argument("--out", default=os.path.join(ROOT, "results", "scan"))
    ap.add_argument("--publish", action="store_true", help="copy the map into doc/validation/")
    args = ap.parse_args(argv)
    os.makedirs(args.out, exist_ok=True)

    # references: no lubricant, and lubricant without cohesion
    points = [(0.0, 0.0, "no"), (args.Nr, 0.0, "no")]
    points += [(args.Nr, c, tr) for tr in args.tangential_reduce for c in args.C]
    rows = []
    with cf.ThreadPoolExecutor(max_workers=args.parallel) as pool:
        futures = {pool.submit(run_point, args, nr, c, tr): (nr, c, tr) for nr, c, tr in points}
        for k, fut in enumerate(cf.as_completed(futures), 1):
            nr, c, tr = futures[fut]
            try:
                row = fut.result()
            except RuntimeError as err:    # one failed point does not stop the scan
                print("[{}/{}] {}".format(k, len(points), err), flush=True)
                continue
            rows.append(row)
            print("[{}/{}] N_r {:g} C {:g} tangential_reduce {}: Q_mix {:.4g}, bulk v_x - v_s {:.4g}, "
                  "v_s {:.4g}, sigma {:.3g}".format(k, len(points), nr, c, tr, float(row["Q_mix"]),
                                                     float(row["dv_bulk"]), float(row["v_slip"]),
                                                     float(row["sigma"])), flush=True)
    rows.sort(key=lambda r: (float(r["Nr"]), r["tangential_reduce"], float(r["C"])))
    keys = ["Nr", "C", "tangential_reduce", "S", "Q_mix", "Q_bulk", "Q_lube", "Qflux_mix", "h",
            "v_slip", "dv_bulk", "dv_mix", "phi_mix", "u_mix", "sigma", "n_pp", "n_pl", "Z_p"]
    csv_path = os.path.join(args.out, "regime_map.csv")
    with open(csv_path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(keys)
        for r in rows:
            w.writerow([r[k] for k in keys])
    png_path = os.path.join(args.out, "regime_map.png")
    plot(rows, png_path)
    print("map: " + csv_path + ", " + png_path)
    if args.publish:
        dest = os.path.join(ROOT, "doc", "validation")
        os.makedirs(dest, exist_ok=True)
        for p in (csv_path, png_path):
            shutil.copy(p, dest)
    return 0


def plot(rows, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 2, figsize=(9, 3.6))
    dry = [r for r in rows if float(r["C"]) == 0.0]
    for ax, key, label in ((axes[0], "Qflux_mix", "mixture flux <Q> / d_p^2 sqrt(g d_p)"),
                           (axes[1], "v_slip", "slip velocity v_s / sqrt(g d_p)")):
        for tr, style in (("no", "-o"), ("yes", "--s")):
            pts = sorted((float(r["C"]), float(r[key])) for r in rows
                         if float(r["C"]) > 0 and r["tangential_reduce"] == tr)
            if pts:
                ax.plot([p[0] for p in pts], [p[1] for p in pts], style,
                        label="cohesive, tangential_reduce " + tr)
        for r, color in zip(dry, ("k", "gray")):
            ax.axhline(float(r[key]), color=color, ls=":",
                       label="N_r = {:g}, no cohesion".format(float(r["Nr"])))
        ax.set_xscale("log")
        ax.set_xlabel("cohesion energy density C (m_p g / d_p^2)")
        ax.set_ylabel(label)
        ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
