"""The sweep's plots: the study's quantities against N_r and N_r/(4 S^2) with
standard errors, per-run profiles cut at the base and at h, the steady-state
history and the coverage histogram. One colour per quantity, one line style
per series (solid with cohesion, dashed without); every figure names S, C and
the Coulomb settings."""

import csv
import math
import os

import numpy as np

import chute_driver as cd

COLOURS = {"bulk": "tab:blue", "lube": "tab:orange", "mix": "tab:green", "h": "tab:purple",
           "sigma": "tab:red", "n_pp": "tab:blue", "n_pl": "tab:green", "n_ll": "tab:orange",
           "Z_p": "tab:blue", "Z_l": "tab:orange", "ke": "tab:red", "mu": "tab:brown"}
SERIES = {1: dict(ls="-", marker="o", label="with cohesion"), 0: dict(ls="--", marker="s", label="no cohesion")}
NAMES = {"bulk": "bulk", "lube": "lubricant", "mix": "mixture"}

# name, y label, [(column, colour key, legend)], log y
FIGURES = [
    ("flow_rate", r"$\langle Q\rangle\ /\ d_p^2\sqrt{g d_p}$",
     [("Qflux_mix", "mix", "mixture (flux)"), ("Q_bulk", "bulk", "bulk"), ("Q_lube", "lube", "lubricant")], False),
    ("layer_thickness", r"$h\ /\ d_p$", [("h", "h", "flowing layer")], False),
    ("volume_fraction", r"$\langle\phi\rangle$",
     [("phi_mix", "mix", "mixture"), ("phi_bulk", "bulk", "bulk"), ("phi_lube", "lube", "lubricant")], False),
    ("rms_velocity", r"$u\ /\ \sqrt{g d_p}$",
     [("u_mix", "mix", "mixture"), ("u_bulk", "bulk", "bulk"), ("u_lube", "lube", "lubricant")], False),
    ("coverage", r"$\langle\sigma\rangle$", [("sigma", "sigma", "coverage")], False),
    ("contacts", "contacts in the cell",
     [("n_pp", "n_pp", "bulk-bulk"), ("n_pl", "n_pl", "bulk-lubricant"), ("n_ll", "n_ll", "lubricant-lubricant")], True),
    ("coordination", "mean coordination", [("Z_p", "Z_p", r"$Z_p$ (bulk)"), ("Z_l", "Z_l", r"$Z_l$ (lubricant)")], False),
    ("friction", r"$|P_{xz}|/P_{zz}$ (cell)", [("mu_cell", "mu", r"$\mu$ of the cell")], False),
]


def settings(results):
    r = results[0]
    cs = sorted({r["C"] for r in results if r["cohesion"] and r["Nr"] > 0})
    c = ", ".join("{:g}".format(x) for x in cs) or "0"
    return "S = {:g}, C = {} $m_p g/d_p^2$, tangential_reduce {}, coulomb {}".format(
        r["S"], c, r["tangential_reduce"], r["coulomb"])


def num(r, k):
    v = r.get(k, float("nan"))
    try:
        return float(v)
    except (TypeError, ValueError):
        return float("nan")


def sweep_plots(outdir, results, spread=None):
    """With spread {column: r} (doc/validation.md, B6b and C), those columns get a
    thin outer whisker of sqrt(se^2 + (r x)^2) around the block error."""
    spread = spread or {}
    plt = cd.plot_setup()
    pdir = os.path.join(outdir, "plots")
    os.makedirs(pdir, exist_ok=True)
    made = []
    series = {}
    for r in results:
        series.setdefault(r["cohesion"], []).append(r)
    title = settings(results)
    for xkey, xlabel in (("Nr", r"$N_r$"), ("Nr_per_saturation", r"$N_r\,/\,4S^2$")):
        for name, ylabel, cols, logy in FIGURES:
            fig, ax = plt.subplots(figsize=(7.6, 4.0))
            for coh, rows in sorted(series.items(), reverse=True):
                rows = sorted(rows, key=lambda r: r["Nr"])
                x = np.array([r[xkey] for r in rows])
                for col, ckey, legend in cols:
                    y = np.array([num(r, col) for r in rows])
                    err = np.array([num(r, col + "_err") for r in rows])
                    st = SERIES[coh]
                    if spread.get(col):
                        wide = np.hypot(np.where(np.isfinite(err), err, 0), spread[col] * y)
                        ax.errorbar(x, y, yerr=wide, color=COLOURS[ckey], ls="none", elinewidth=0.6,
                                    alpha=0.6, capsize=0)
                    ax.errorbar(x, y, yerr=np.where(np.isfinite(err), err, 0), color=COLOURS[ckey],
                                ls=st["ls"], marker=st["marker"], ms=4, capsize=3,
                                label="{}, {}".format(legend, st["label"]))
                    # runs that never became steady: open markers, not a flow rate
                    bad = [k for k, r in enumerate(rows) if r.get("steady") not in ("yes", None)]
                    if bad:
                        ax.plot(x[bad], y[bad], st["marker"], ms=10, mfc="none", color="k")
            tans = {round(num(r, "tan_angle"), 12) for r in results if math.isfinite(num(r, "tan_angle"))}
            if name == "friction" and len(tans) == 1:
                # a steady layer's |P_xz|/P_zz; below it a layer still accelerates
                ax.axhline(tans.pop(), color="k", ls=":", lw=0.8, label=r"tan(angle), steady flow")
            ax.set_xlabel(xlabel)
            ax.set_ylabel(ylabel)
            if logy:
                ax.set_yscale("symlog", linthresh=1.0)
            ax.set_title(title, fontsize=7)
            widened = [legend for col, _, legend in cols if spread.get(col)]
            # beside the axes: inside, it hid points wherever it went
            ax.legend(title="ringed: not steady" + (
                "\nthin whiskers ({}): with the spread\nbetween preparations".format(", ".join(widened)) if widened else ""),
                title_fontsize=6, fontsize=7, loc="upper left", bbox_to_anchor=(1.02, 1.0), borderaxespad=0.0)
            fig.tight_layout()
            path = os.path.join(pdir, "{}_vs_{}.png".format(name, xkey))
            fig.savefig(path)
            plt.close(fig)
            made.append(path)
    made += profile_plots(plt, outdir, series, title)
    made += steady_plots(plt, outdir, results, title)
    made += histogram_plots(plt, outdir, results, title)
    made += snapshot_plots(plt, outdir, results)
    return made


def snapshot_plots(plt, outdir, results):
    """Each run's end-of-production side views (by species; by v_x) with a
    caption: S, N_r, C, Coulomb settings and the production time."""
    rows = [r for r in sorted(results, key=lambda r: (-r["cohesion"], r["Nr"]))
            if os.path.exists(os.path.join(outdir, r["run"], "snapshot.png"))]
    rows = list({r["run"]: r for r in rows}.values())
    if not rows:
        return []
    fig, axes = plt.subplots(len(rows), 2, figsize=(8, 3.1 * len(rows)), squeeze=False)
    for ax_row, r in zip(axes, rows):
        t = r.get("prod_steps", 0) * r.get("dt", 0)
        for ax, name, what in zip(ax_row, ("snapshot.png", "snapshot_vx.png"),
                                  ("bulk blue, lubricant yellow, base gray", "v_x: blue slow, red fast")):
            path = os.path.join(outdir, r["run"], name)
            ax.axis("off")
            if os.path.exists(path):
                ax.imshow(plt.imread(path))
            coh = "no lubricant" if r["Nr"] == 0 else "C = {:g}".format(r["C"] if r["cohesion"] else 0)
            ax.set_title("S = {:g}, $N_r$ = {:g}, {}, tangential_reduce {}, {}\n"
                         "end of {:.3g} time units of production; {}".format(
                             r["S"], r["Nr"], coh, r["tangential_reduce"], r["coulomb"], t, what), fontsize=7)
    fig.tight_layout()
    path = os.path.join(outdir, "plots", "snapshots.png")
    fig.savefig(path)
    plt.close(fig)
    # rendered spheres: 64 colours look the same at a fifth of the file size
    # (PIL comes with matplotlib)
    from PIL import Image
    Image.open(path).convert("RGB").quantize(colors=64).save(path, optimize=True)
    return [path]


def read_csv(path):
    with open(path) as f:
        return [{k: float(v) for k, v in row.items()} for row in csv.DictReader(f)]


def profile_plots(plt, outdir, series, title):
    """Per-run profiles against the height above the base, from the base to
    h + 1 d_p, with h marked."""
    made = []
    profiles = [("velocity_profiles", r"$(v_x - v_s)\ /\ \sqrt{g d_p}$", "dvx_mix", "vx_mix_err"),
                ("bulk_velocity_profiles", r"bulk $(v_x - v_s)\ /\ \sqrt{g d_p}$", "dvx_bulk", "vx_bulk_err"),
                ("lube_phi_profiles", r"$\phi$ (lubricant)", "phi_lube", "phi_lube_err"),
                ("phi_profiles", r"$\phi$ (mixture)", "phi_mix", "phi_mix_err")]
    cmap = plt.get_cmap("viridis")
    for name, label, key, errkey in profiles:
        panels = sorted(series.items(), reverse=True)
        fig, axes = plt.subplots(1, len(panels), figsize=(4.4 * len(panels), 4.0), squeeze=False, sharey=True)
        for ax, (coh, rows) in zip(axes[0], panels):
            rows = sorted(rows, key=lambda r: r["Nr"])
            for k, r in enumerate(rows):
                prof = read_csv(os.path.join(outdir, r["run"], "profiles.csv"))
                colour = cmap(k / max(len(rows) - 1, 1))
                keep = [q for q in prof if 0.0 < q["z"] - 1.0 <= r["h"] + 1.0]
                y = [q["z"] - 1.0 for q in keep]
                x = [q[key] for q in keep]
                xerr = [q.get(errkey, 0.0) if math.isfinite(q.get(errkey, 0.0)) else 0.0 for q in keep]
                ax.errorbar(x, y, xerr=xerr, color=colour, marker="o", ms=3, capsize=2,
                            label=r"$N_r$ = {:g}".format(r["Nr"]))
                ax.axhline(r["h"], color=colour, ls=":", lw=0.8)
            ax.set_xlabel(label)
            ax.set_title("{} (dotted: h)".format(SERIES[coh]["label"]), fontsize=8)
            ax.legend()
        axes[0][0].set_ylabel(r"height above the base $/\ d_p$")
        fig.suptitle(title, fontsize=7)
        fig.tight_layout()
        path = os.path.join(outdir, "plots", name + ".png")
        fig.savefig(path)
        plt.close(fig)
        made.append(path)
    # mu(I) from the production stress
    fig, ax = plt.subplots(figsize=(5.6, 4.0))
    for coh, rows in sorted(series.items(), reverse=True):
        for k, r in enumerate(sorted(rows, key=lambda r: r["Nr"])):
            prof = read_csv(os.path.join(outdir, r["run"], "profiles.csv"))
            if "mu" not in prof[0]:
                continue
            keep = [q for q in prof if 1.0 < q["z"] - 1.0 < r["h"] and math.isfinite(q["mu"]) and q["I"] > 0]
            ax.plot([q["I"] for q in keep], [q["mu"] for q in keep], SERIES[coh]["marker"], ms=4,
                    color=cmap(k / max(len(rows) - 1, 1)), mfc="none" if not coh else None,
                    label=r"$N_r$ = {:g}, {}".format(r["Nr"], SERIES[coh]["label"]))
    ax.axhline(math.tan(math.radians(24)), color="k", ls=":", lw=0.8, label=r"$\tan 24°$")
    ax.set_xscale("log")
    ax.set_xlabel(r"inertial number $I$")
    ax.set_ylabel(r"$\mu = |P_{xz}|/P_{zz}$")
    made.append(finish(plt, fig, ax, title, os.path.join(outdir, "plots", "mu_of_I.png")))
    return made


def finish(plt, fig, ax, title, path):
    """Title, a legend where there is something to name, and the file."""
    ax.set_title(title, fontsize=7)
    if ax.get_legend_handles_labels()[0]:
        ax.legend(fontsize=6)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)
    return path


def steady_curves(results):
    """(row, legend label) for each run's block means, the cohesive series first;
    the run without lubricant starts both series but is one curve."""
    curves, seen = [], set()
    for r in sorted(results, key=lambda r: (-r["cohesion"], r["Nr"])):
        if r["run"] in seen:
            continue
        seen.add(r["run"])
        what = SERIES[r["cohesion"]]["label"] if r["Nr"] else "no lubricant"
        curves.append((r, r"$N_r$ = {:g}, {} ({})".format(r["Nr"], what, r.get("steady", "?"))))
    return curves


def steady_plots(plt, outdir, results, title):
    """Block means of the flow before production: KE, h, bulk flux, mu."""
    fig, axes = plt.subplots(2, 2, figsize=(9, 6), sharex=True)
    cmap = plt.get_cmap("viridis")
    curves = steady_curves(results)
    for k, (r, legend) in enumerate(curves):
        path = os.path.join(outdir, r["run"], "steady.txt")
        if not os.path.exists(path):
            continue
        names, data = cd.read_table(path)
        last = {int(row[0]): row for row in data}
        data = np.array([last[b] for b in sorted(last)])
        if len(data) == 0:
            continue
        col = {n: i for i, n in enumerate(names)}
        st = SERIES[r["cohesion"]]
        kw = dict(color=cmap(k / max(len(curves) - 1, 1)), ls=st["ls"], marker=".", label=legend)
        for ax, key, label in zip(axes.flat, ("ke", "h", "q_bulk", "mu"),
                                  ("kinetic energy", r"$h$ estimate $/\ d_p$",
                                   r"bulk flux $/\ d_p\sqrt{g d_p}$", r"$|\Sigma P_{xz}|/\Sigma P_{zz}$")):
            ax.plot(data[:, col["block"]], data[:, col[key]], **kw)
            ax.set_ylabel(label)
    axes[1][1].axhline(math.tan(math.radians(24)), color="k", ls=":", lw=0.8)
    for ax in axes[1]:
        ax.set_xlabel("block")
    axes[0][0].legend(fontsize=6)
    fig.suptitle("block means before production (in the legend: the steady-state verdict)\n" + title, fontsize=7)
    fig.tight_layout()
    path = os.path.join(outdir, "plots", "steady_state.png")
    fig.savefig(path)
    plt.close(fig)
    return [path]


def histogram_plots(plt, outdir, results, title):
    """Distribution of the bulk spheres' coverage, per cohesive run."""
    fig, ax = plt.subplots(figsize=(5.6, 4.0))
    cmap = plt.get_cmap("viridis")
    rows = sorted([r for r in results if r["Nr"] > 0], key=lambda r: (-r["cohesion"], r["Nr"]))
    for k, r in enumerate(rows):
        path = os.path.join(outdir, r["run"], "sigma_histo.txt")
        if not os.path.exists(path):
            continue
        bins = []
        with open(path) as f:
            for line in f:
                if line.startswith("#"):
                    continue
                parts = line.split()
                if len(parts) == 5:
                    bins = []
                elif len(parts) == 4:
                    bins.append([float(x) for x in parts])
        if not bins:
            continue
        b = np.array(bins)
        st = SERIES[r["cohesion"]]
        ax.plot(b[:, 1], b[:, 3], color=cmap(k / max(len(rows) - 1, 1)), ls=st["ls"],
                label=r"$N_r$ = {:g}, {}".format(r["Nr"], st["label"]))
    ax.set_xlabel(r"coverage $\sigma$ of a bulk sphere")
    ax.set_ylabel("fraction of bulk spheres")
    return [finish(plt, fig, ax, title, os.path.join(outdir, "plots", "sigma_histogram.png"))]
