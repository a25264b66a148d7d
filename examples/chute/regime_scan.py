#!/usr/bin/python3
"""Regime scan for the chute: at one intermediate N_r, vary what the study
leaves loose (the cohesion energy density C, the Coulomb reference force with
cohesion: tangential_reduce, and the Coulomb semantics: coulomb strict or
liggghts), against the same N_r without cohesion and against N_r = 0, and
apply the choice rule of doc/validation.md to the result.

    examples/chute/regime_scan.py [--preset validation] [--parallel 2] [--out results/scan]
    examples/chute/regime_scan.py --coulomb liggghts --C 1e4 2e4 --tangential-reduce no
    examples/chute/regime_scan.py --collect --out results/scan    # the map again, from the run directories

Each point is a sweep.py run in a directory of its own (resumable: run the same
command again after a kill; SIGINT/SIGTERM stop every point). Writes
regime_map.csv (one row per point, with standard errors and the lubrication
margin m), regime_map.md (the same as the table of doc/validation.md) and
regime_map.png into --out, and with --publish DIR copies them there. The
choice rule, fixed before the runs (doc/validation.md): among the steady
cohesive points, the largest m = (Q - Q_dry) / sqrt(se^2 + se_dry^2),
Q = Qflux_mix, Q_dry the same N_r and Coulomb semantics without cohesion.
"""

import argparse
import concurrent.futures as cf
import csv
import glob
import math
import os
import shutil
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, HERE)
import aggregate  # noqa: E402
import chute_driver as cd  # noqa: E402


def point_name(nr, c, tr, coulomb):
    return "Nr{:g}_C{:g}_tr{}_{}".format(nr, c, tr, coulomb)


def run_point(stopper, args, nr, c, tr, coulomb):
    out = os.path.join(args.out, point_name(nr, c, tr, coulomb))
    cmd = [sys.executable, os.path.join(HERE, "sweep.py"), "--preset", args.preset, "--np", str(args.np),
           "--Nr", repr(nr), "--cohesion", "1" if c > 0 else "0", "--out", out,
           "--set", "tangential_reduce=" + tr, "--set", "coulomb=" + coulomb] + \
        (["--set", "C={:g}".format(c)] if c > 0 else []) + (["--plugin", args.plugin] if args.plugin else []) + \
        (["--lmp", args.lmp] if args.lmp else []) + (["--table", args.table] if args.table else [])
    for item in args.set:
        cmd += ["--set", item]
    log = os.path.join(args.out, point_name(nr, c, tr, coulomb) + ".log")
    with open(log, "a") as f:
        f.write("# " + " ".join(cmd) + "\n")
        f.flush()
        p = stopper.start(cmd, stdout=f, stderr=subprocess.STDOUT)
        if p is None:
            raise cd.Interrupted()
        rc = p.wait()
        stopper.done(p)
    if stopper.stopped:
        raise cd.Interrupted()
    if rc != 0:
        raise cd.RunFailed("point {} failed (exit {}); see {}".format(point_name(nr, c, tr, coulomb), rc, log))
    row = list(csv.DictReader(open(os.path.join(out, "results.csv"))))[0]
    row.update(point=point_name(nr, c, tr, coulomb))
    return row


def f(r, k):
    try:
        return float(r[k])
    except (KeyError, ValueError):
        return float("nan")


def margins(rows, spread=0.0):
    """m for every cohesive point, from the dry point of its N_r and semantics;
    `reference` is that point's verdict (a margin against a reference that is
    not steady is provisional: amendments A4, B3 of doc/validation.md).
    margin_spread adds a realization spread, a fraction of each flux, to both
    errors (amendment B6b); R3 uses margin."""
    dry = {(f(r, "Nr"), r["coulomb"]): r for r in rows if f(r, "C") == 0}
    for r in rows:
        ref = dry.get((f(r, "Nr"), r["coulomb"]))
        r["reference"] = ref.get("steady", "") if ref is not None and f(r, "C") > 0 else ""
        r["Q_over_dry"] = r["margin"] = r["margin_spread"] = float("nan")
        if f(r, "C") > 0 and ref is not None:
            diff = f(r, "Qflux_mix") - f(ref, "Qflux_mix")
            r["Q_over_dry"] = f(r, "Qflux_mix") / f(ref, "Qflux_mix")
            for key, extra in (("margin", 0.0), ("margin_spread", spread)):
                se = math.hypot(math.hypot(f(r, "Qflux_mix_err"), extra * f(r, "Qflux_mix")),
                                math.hypot(f(ref, "Qflux_mix_err"), extra * f(ref, "Qflux_mix")))
                r[key] = diff / se if se > 0 else float("nan")


def choose(rows, coulomb="strict"):
    """R1-R3: the steady cohesive point of one Coulomb semantics with the largest margin."""
    cands = [r for r in rows if f(r, "C") > 0 and r["coulomb"] == coulomb and r.get("steady") == "yes"
             and math.isfinite(r["margin"])]
    return max(cands, key=lambda r: r["margin"]) if cands else None


def coulomb_choice(rows, best):
    """R4 at R3's choice best: (mode, line), mode None while the liggghts point at
    the choice or its dry reference is missing. A liggghts point that is not
    steady has no margin: strict, the default; a reference that is not steady
    makes the margin provisional (B3). R4 is a rule of the S = 10 scan only;
    another scale uses its choice."""
    scale = f(best, "S")
    if math.isfinite(scale) and scale != 10:
        return None, "choice rule R4: not applied at S = {:g} (the S = 10 scan's Coulomb semantics hold, " \
            "doc/validation.md)".format(scale)
    twin = [r for r in rows if r["coulomb"] == "liggghts" and f(r, "C") == f(best, "C") and
            r["tangential_reduce"] == best["tangential_reduce"]]
    if not twin:
        return None, "choice rule R4: waiting for the liggghts point at C = {:g}, tangential_reduce {}".format(
            f(best, "C"), best["tangential_reduce"])
    t = twin[0]
    if t.get("steady") != "yes":
        return "strict", "choice rule R4: {} is {}, so it has no margin: the sweep uses coulomb strict".format(
            t["point"], t.get("steady"))
    if not math.isfinite(t["margin"]):
        return None, "choice rule R4: waiting for the liggghts dry reference at N_r = {:g}".format(f(t, "Nr"))
    mode = "liggghts" if t["margin"] > best["margin"] + 1 else "strict"
    note = "" if t["reference"] == "yes" else "provisional (B3: the liggghts dry reference is {}); ".format(
        t["reference"])
    return mode, "choice rule R4: {}m(liggghts) = {:.2f} against m(strict) = {:.2f}: the sweep uses coulomb {}".format(
        note, t["margin"], best["margin"], mode)


def collect(out, reanalyze=False):
    """Every finished point under out, whichever call ran it; with reanalyze,
    each run's quantities and verdict are computed again from its files by this
    aggregate.py (the run's own results.csv keeps the driver's row)."""
    rows = []
    for path in sorted(glob.glob(os.path.join(out, "Nr*_C*_tr*_*", "results.csv"))):
        row = list(csv.DictReader(open(path)))[0]
        row.update(point=os.path.basename(os.path.dirname(path)))
        if reanalyze:
            try:
                row.update(aggregate.analyze(os.path.join(os.path.dirname(path), row["run"])))
            except (OSError, KeyError, ValueError, IndexError) as err:
                print("regime_scan.py: {} left out, its run directory cannot be analysed: {}".format(
                    row["point"], err), file=sys.stderr)
                continue
        rows.append(row)
    return rows


def pm(r, k, digits=2):
    v, e = f(r, k), f(r, k + "_err")
    if not math.isfinite(v):
        return "-"
    return "{:.{d}f} +- {:.{d}f}".format(v, e, d=digits) if math.isfinite(e) else "{:.{d}f}".format(v, d=digits)


def signed(r, k, note=""):
    return "{:+.1f}{}".format(f(r, k), note) if math.isfinite(f(r, k)) else "-"


def markdown(rows):
    """The map as the table of doc/validation.md: one row per point, errors one standard error."""
    head = ["point", "window test (block)", "trend, mu (SE)", "verdict", "Qflux_mix", "m", "m (B6b)", "Qflux_bulk",
            "h", "v_s", "<phi>", "mu_cell", "rain fraction", "wall-h", "core-h"]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for r in rows:
        provisional = "" if r.get("reference") in ("yes", "") else " (B3)"
        lines.append("| " + " | ".join([
            r["point"], "{} ({})".format(r.get("steady_window", "?"), r.get("flow_blocks", "?")),
            "{:+.1f}, {:+.1f}".format(f(r, "prod_trend_t"), f(r, "prod_mu_t")), r.get("steady", "?"),
            pm(r, "Qflux_mix"), signed(r, "margin", provisional), signed(r, "margin_spread"), pm(r, "Qflux_bulk"), pm(r, "h"), pm(r, "v_slip"),
            "{:.3f}".format(f(r, "phi_mix")), pm(r, "mu_cell", 3), "{:.2f}".format(f(r, "rain_fraction")),
            "{:.2f}".format(f(r, "wall_hours")), "{:.2f}".format(f(r, "core_hours"))]) + " |")
    return "\n".join(lines) + "\n"


def plot(rows, path):
    plt = cd.plot_setup()
    fig, axes = plt.subplots(1, 2, figsize=(10, 4))
    styles = {("no", "strict"): ("tab:blue", "-o"), ("yes", "strict"): ("tab:orange", "--s"),
              ("no", "liggghts"): ("tab:green", "-^"), ("yes", "liggghts"): ("tab:red", "--v")}
    for ax, key, label in ((axes[0], "Qflux_mix", r"mixture flux $\langle Q\rangle\ /\ d_p^2\sqrt{g d_p}$"),
                           (axes[1], "v_slip", r"bulk slip velocity $v_s\ /\ \sqrt{g d_p}$")):
        for (tr, coulomb), (colour, style) in styles.items():
            pts = sorted((f(r, "C"), f(r, key), f(r, key + "_err"), r.get("steady")) for r in rows
                         if f(r, "C") > 0 and r["tangential_reduce"] == tr and r["coulomb"] == coulomb)
            if not pts:
                continue
            ax.errorbar([p[0] for p in pts], [p[1] for p in pts], yerr=[p[2] if math.isfinite(p[2]) else 0
                                                                      for p in pts],
                        fmt=style, color=colour, capsize=3, label="cohesive, tangential_reduce {}, {}".format(
                            tr, coulomb))
            bad = [p for p in pts if p[3] != "yes"]
            ax.plot([p[0] for p in bad], [p[1] for p in bad], "o", ms=11, mfc="none", color="k")
        for r in rows:
            if f(r, "C") == 0:
                ls = ":" if r["coulomb"] == "strict" else "-."
                colour = "k" if f(r, "Nr") > 0 else "gray"
                ax.axhline(f(r, key), color=colour, ls=ls, lw=1,
                           label=r"$N_r$ = {:g}, no cohesion, {}{} (band: $\pm$ SE)".format(
                               f(r, "Nr"), r["coulomb"], "" if r.get("steady") == "yes" else
                               ", " + str(r.get("steady"))))
                if math.isfinite(f(r, key + "_err")):
                    ax.axhspan(f(r, key) - f(r, key + "_err"), f(r, key) + f(r, key + "_err"), color=colour,
                               alpha=0.12, lw=0)
        ax.set_xscale("log")
        ax.set_xlabel(r"cohesion energy density $C\ /\ m_p g d_p^{-2}$")
        ax.set_ylabel(label)
        ax.legend(fontsize=6, title="open circle: not steady", title_fontsize=6)
    s = rows[0]
    fig.suptitle(r"regime scan, S = {:g}, $N_r$ = {:g}, {} bulk spheres".format(
        f(s, "S"), max(f(r, "Nr") for r in rows), s.get("nbulk_target", "?")), fontsize=8)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter,
                                 epilog=__doc__.split("\n\n", 1)[1])
    ap.add_argument("--preset", default="validation", choices=cd.presets(),
                    help="sweep.py preset (default %(default)s)")
    ap.add_argument("--Nr", type=float, default=100.0, help="the intermediate N_r (default %(default)g)")
    ap.add_argument("--C", type=float, nargs="+", default=[2e4, 4e4, 8e4],
                    help="cohesion energy densities (default %(default)s)")
    ap.add_argument("--tangential-reduce", nargs="+", default=["no", "yes"], choices=["no", "yes"],
                    help="Coulomb reference force (default: both)")
    ap.add_argument("--coulomb", nargs="+", default=["strict"], choices=["strict", "liggghts"],
                    help="Coulomb semantics (default strict)")
    ap.add_argument("--parallel", type=int, default=2, help="points side by side (default 2)")
    ap.add_argument("--np", type=int, default=1, help="MPI ranks per point (default 1)")
    ap.add_argument("--set", action="append", default=[], metavar="NAME=VALUE",
                    help="a deck variable for every point (sweep.py --set)")
    ap.add_argument("--plugin", help="granlube plugin for every point (default: sweep.py's, build/granlubeplugin.so)")
    ap.add_argument("--lmp", help="LAMMPS executable (default: sweep.py's, build/lmp)")
    ap.add_argument("--table", help="table file (default: sweep.py's, potentials/paper_table2.sjkr)")
    ap.add_argument("--out", default=os.path.join(ROOT, "results", "scan"), help="default results/scan")
    ap.add_argument("--publish", metavar="DIR", help="copy regime_map.csv, .md and .png into DIR")
    ap.add_argument("--spread", type=float, default=0.0, metavar="R",
                    help="realization spread of the flux as a fraction of it, for margin_spread (amendment B6b)")
    ap.add_argument("--collect", action="store_true",
                    help="run nothing: analyse every finished point under --out again (this aggregate.py), "
                         "write the map and apply the choice rule")
    args = ap.parse_args(argv)
    for item in args.set:
        if item.split("=")[0] in ("C", "tangential_reduce", "coulomb"):
            cd.die("regime_scan.py", "--set {}: the scan varies it; use --C, --tangential-reduce, --coulomb".format(item))
    if not (math.isfinite(args.spread) and args.spread >= 0):
        cd.die("regime_scan.py", "--spread must be a finite fraction >= 0, got {}".format(args.spread))
    if args.parallel < 1 or args.np < 1 or not math.isfinite(args.Nr) or args.Nr <= 0 or any(
            not math.isfinite(c) or c <= 0 for c in args.C):
        cd.die("regime_scan.py", "--parallel >= 1, --np >= 1, --Nr > 0 and every --C > 0 are required")
    os.makedirs(args.out, exist_ok=True)

    points = []
    for coulomb in args.coulomb:
        points += [(0.0, 0.0, "no", coulomb), (args.Nr, 0.0, "no", coulomb)]
        points += [(args.Nr, c, tr, coulomb) for tr in args.tangential_reduce for c in args.C]
    if args.collect:
        points = []
    stopper = cd.Stopper()
    stopper.install()
    rows = []
    with cf.ThreadPoolExecutor(max_workers=args.parallel) as pool:
        futures = {pool.submit(run_point, stopper, args, *pt): pt for pt in points}
        for k, fut in enumerate(cf.as_completed(futures), 1):
            try:
                row = fut.result()
            except cd.Interrupted:
                continue
            except cd.RunFailed as err:    # one failed point does not stop the scan
                print("[{}/{}] {}".format(k, len(points), err), flush=True)
                continue
            rows.append(row)
            print("[{}/{}] {}: Qflux_mix {:.4g} +- {:.2g}, steady {}, v_s {:.3g}, sigma {:.3g}".format(
                k, len(points), row["point"], f(row, "Qflux_mix"), f(row, "Qflux_mix_err"),
                row.get("steady"), f(row, "v_slip"), f(row, "sigma")), flush=True)
    if stopper.stopped:
        sys.stderr.write("regime_scan.py: stopped; run the same command again to resume\n")
        return 128 + stopper.signum
    rows = collect(args.out, reanalyze=args.collect)
    if not rows:
        return 1
    margins(rows, args.spread)
    rows.sort(key=lambda r: (r["coulomb"], f(r, "Nr"), r["tangential_reduce"], f(r, "C")))
    for r in rows:
        r["cohesion"] = 1 if f(r, "C") > 0 else 0
    keys = ["point", "S", "Nr", "cohesion", "C", "tangential_reduce", "coulomb", "steady", "steady_window", "prod_trend_t",
            "prod_mu_t", "Qflux_mix", "Qflux_mix_err", "Q_over_dry", "margin", "margin_spread", "reference", "Qflux_bulk",
            "Qflux_bulk_err", "Q_mix", "Q_mix_err", "Q_bulk", "Q_bulk_err", "h", "h_err", "v_slip",
            "v_slip_err", "phi_mix", "phi_mix_err", "u_mix", "u_mix_err", "sigma", "sigma_err", "n_pp", "n_pl", "n_ll",
            "Z_p", "mu_cell", "mu_cell_err", "rain_fraction", "flow_blocks", "wall_hours", "core_hours"]
    csv_path = os.path.join(args.out, "regime_map.csv")
    with open(csv_path, "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(keys)
        for r in rows:
            w.writerow([r.get(k, "") for k in keys])
    png_path = os.path.join(args.out, "regime_map.png")
    plot(rows, png_path)
    md_path = os.path.join(args.out, "regime_map.md")
    with open(md_path, "w") as fh:
        fh.write(markdown(rows))
    print("map: " + ", ".join((csv_path, md_path, png_path)))
    best = choose(rows)
    if best is None:
        steady = [r["point"] for r in rows if f(r, "C") > 0 and r["coulomb"] == "strict" and r.get("steady") == "yes"]
        print("choice rule R3: nothing to choose: " + (
            "no dry reference yet for the steady cohesive strict points ({})".format(", ".join(steady))
            if steady else "no steady cohesive strict point"))
    else:
        print("choice rule R3: {} (m = {:.2f}{}{})".format(
            best["point"], best["margin"], "" if best["margin"] >= 2 else "; below 2: no lubrication regime found",
            "" if best["reference"] == "yes" else
            "; provisional (B3): the dry reference is {}".format(best["reference"])))
        print(coulomb_choice(rows, best)[1])
    if args.publish:
        os.makedirs(args.publish, exist_ok=True)
        for p in (csv_path, md_path, png_path):
            shutil.copy(p, args.publish)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
