#!/usr/bin/python3
"""Turns the files in.analysis and in.flow write into the study's quantities
(one dict per run, profiles as CSV) and draws the plots. Used by sweep.py;
also runs alone:  examples/chute/aggregate.py RUNDIR [RUNDIR ...]

Definitions (doc/chute.md): layers 1 d_p thick; the base top is z = 1; the
flowing layer runs from the base top to the height where the mixture volume
fraction falls below half its maximum (linear interpolation between layers);
v_s is the mixture velocity in the first layer above the base; <phi> and
<v_x - v_s> are averages over the flowing layer; <Q> = <phi> W h <v_x - v_s>
in units of d_p^2 sqrt(g d_p); u = sqrt(sum_k <c_k^2> - <c_k>^2).
"""

import csv
import math
import os
import sys

import numpy as np

RHO_BULK = 6.0 / math.pi    # mass 1 for d_p = 1


def read_chunks(path):
    """Last block of a fix ave/chunk file: array of rows (chunk, coord, count, values...)."""
    rows, block = [], []
    with open(path) as f:
        for line in f:
            if line.startswith("#"):
                continue
            parts = line.split()
            if len(parts) == 3:    # block header: step nchunks total
                if block:
                    rows = block
                block = []
            else:
                block.append([float(x) for x in parts])
    if block:
        rows = block
    return np.array(rows)


def read_last_row(path):
    last = None
    with open(path) as f:
        for line in f:
            if line.strip() and not line.startswith("#"):
                last = [float(x) for x in line.split()]
    return last


def read_system(path):
    words = open(path).read().split()
    return {words[i]: float(words[i + 1]) for i in range(0, len(words) - 1, 2)}


def flowing_layer(z, phi, base_top, dz):
    """Thickness above the base where phi drops below half its maximum."""
    above = z > base_top
    zs, ps = z[above], phi[above]
    if len(ps) == 0 or ps.max() <= 0:
        return 0.0
    cut = 0.5 * ps.max()
    top = int(np.argmax(ps))
    for k in range(top, len(ps) - 1):
        if ps[k + 1] < cut:
            frac = (ps[k] - cut) / (ps[k] - ps[k + 1])
            return zs[k] + frac * dz - base_top
    return zs[-1] + 0.5 * dz - base_top


def layer_weights(z, base_top, h, dz):
    """Fraction of each layer [z - dz/2, z + dz/2] inside the flowing layer."""
    lo = np.clip(z - 0.5 * dz, base_top, base_top + h)
    hi = np.clip(z + 0.5 * dz, base_top, base_top + h)
    return (hi - lo) / dz


def analyze(rundir):
    sysinfo = read_system(os.path.join(rundir, "system.txt"))
    lx, ly, dz, base = sysinfo["Lx"], sysinfo["Ly"], sysinfo["dz"], sysinfo["base_top"]
    vbin = lx * ly * dz
    prof = {s: read_chunks(os.path.join(rundir, "profile_{}.txt".format(s))) for s in ("bulk", "lube", "mix")}
    sums = {s: read_chunks(os.path.join(rundir, "sums_{}.txt".format(s))) for s in ("bulk", "lube", "mix")}
    z = sums["mix"][:, 1]
    phi = {s: sums[s][:, 3] / vbin for s in sums}
    h = flowing_layer(z, phi["mix"], base, dz)
    w = layer_weights(z, base, h, dz)
    first = int(np.argmin(np.abs(z - (base + 0.5 * dz))))
    v_slip = prof["mix"][first, 3]
    out = dict(h=h, v_slip=v_slip, nbulk=int(sysinfo["nbulk"]), nlube=int(sysinfo["nlube"]))
    profile_cols = {"z": z}
    for s in ("bulk", "lube", "mix"):
        p = prof[s]
        count, vx = p[:, 2], p[:, 3]
        var = sum(p[:, 6 + k] - p[:, 3 + k] ** 2 for k in range(3))
        occupied = count > 0
        ww = w * occupied
        mean_phi = float(np.sum(w * phi[s]) / max(np.sum(w), 1e-300))
        mean_dv = float(np.sum(ww * (vx - v_slip)) / max(np.sum(ww), 1e-300))
        cw = ww * count
        u = float(math.sqrt(max(np.sum(cw * var) / max(np.sum(cw), 1e-300), 0.0)))
        flux = sums[s][:, 4] / vbin - phi[s] * v_slip
        out["phi_" + s] = mean_phi
        out["dv_" + s] = mean_dv
        out["Q_" + s] = mean_phi * ly * h * mean_dv
        out["Qflux_" + s] = float(np.sum(w * flux) * dz * ly)
        out["u_" + s] = u
        profile_cols["phi_" + s] = phi[s]
        profile_cols["vx_" + s] = np.where(occupied, vx, np.nan)
        profile_cols["dvx_" + s] = np.where(occupied, vx - v_slip, np.nan)

    g = read_last_row(os.path.join(rundir, "global.txt"))
    sigma, sigma2 = g[1], g[2]
    out.update(sigma=sigma, sigma_std=math.sqrt(max(sigma2 - sigma * sigma, 0.0)),
               n_pp=g[3], n_pl=g[4], n_ll=g[5], Z_p=g[6], Z_l=g[7], sumZ=g[8], contacts=g[9])

    # stress from the production run: P_ab = -(sum of stress*volume)/V_layer
    stress_file = os.path.join(rundir, "profile_stress.txt")
    if os.path.exists(stress_file):
        st = read_chunks(stress_file)
        pzz = -st[:, 5] / vbin
        pxz = -st[:, 7] / vbin
        vxm = np.nan_to_num(profile_cols["vx_mix"])
        gamma = np.gradient(vxm, z)
        with np.errstate(divide="ignore", invalid="ignore"):
            mu = np.where(pzz > 0, np.abs(pxz) / pzz, np.nan)
            inertial = np.where(pzz > 0, np.abs(gamma) * 1.0 / np.sqrt(pzz / RHO_BULK), np.nan)
        profile_cols.update(P_zz=pzz, P_xz=pxz, gamma_dot=gamma, mu=mu, I=inertial)
        inside = (w > 0.99) & np.isfinite(mu)
        out["mu_layer"] = float(np.nanmean(mu[inside])) if inside.any() else float("nan")
        out["I_layer"] = float(np.nanmean(inertial[inside])) if inside.any() else float("nan")

    with open(os.path.join(rundir, "profiles.csv"), "w", newline="") as f:
        wr = csv.writer(f)
        keys = list(profile_cols.keys())
        wr.writerow(keys)
        for k in range(len(z)):
            wr.writerow(["{:.6g}".format(profile_cols[c][k]) for c in keys])

    histo = os.path.join(rundir, "sigma_histo.txt")
    if os.path.exists(histo):
        out["sigma_histo"] = os.path.relpath(histo, rundir)
    return out


TABLE_COLUMNS = ["Nr", "Nr_per_saturation", "Q_mix", "Q_bulk", "Q_lube", "Qflux_mix", "h", "v_slip",
                 "phi_mix", "phi_bulk", "phi_lube", "u_mix", "u_bulk", "sigma", "n_pp", "n_pl", "n_ll",
                 "Z_p"]


def table(results):
    """The main columns of results.csv as a Markdown table, cohesive runs first."""
    lines = ["| cohesion | " + " | ".join(TABLE_COLUMNS) + " |",
             "|---" * (len(TABLE_COLUMNS) + 1) + "|"]
    for r in sorted(results, key=lambda r: (-r["cohesion"], r["Nr"])):
        cells = ["yes" if r["cohesion"] else "no"] + ["{:.3g}".format(r[k]) for k in TABLE_COLUMNS]
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def plot(outdir, results):
    """The paper's figures against N_r and N_r/(4 S^2); returns the PNG paths."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    pdir = os.path.join(outdir, "plots")
    os.makedirs(pdir, exist_ok=True)
    made = []
    series = {}
    for r in results:
        series.setdefault(r["cohesion"], []).append(r)
    figures = [
        ("flow_rate", "<Q> / d_p^2 sqrt(g d_p)", ["Q_bulk", "Q_lube", "Q_mix"]),
        ("layer_thickness", "flowing layer h / d_p", ["h"]),
        ("volume_fraction", "<phi>", ["phi_bulk", "phi_lube", "phi_mix"]),
        ("rms_velocity", "u / sqrt(g d_p)", ["u_bulk", "u_lube", "u_mix"]),
        ("coverage", "<sigma>", ["sigma"]),
        ("contacts", "contacts", ["n_pp", "n_pl", "n_ll"]),
        ("coordination", "coordination", ["Z_p", "Z_l"]),
    ]
    for xkey, xlabel in (("Nr", "N_r"), ("Nr_per_saturation", "N_r / (4 S^2)")):
        for name, ylabel, keys in figures:
            fig, ax = plt.subplots(figsize=(5, 3.6))
            for coh, rows in sorted(series.items()):
                rows = sorted(rows, key=lambda r: r["Nr"])
                x = [r[xkey] for r in rows]
                for k in keys:
                    y = [r[k] for r in rows]
                    style = "-o" if coh else "--s"
                    ax.plot(x, y, style, label="{} ({})".format(k, "cohesion" if coh else "no cohesion"))
            ax.set_xlabel(xlabel)
            ax.set_ylabel(ylabel)
            ax.legend(fontsize=7)
            fig.tight_layout()
            path = os.path.join(pdir, "{}_vs_{}.png".format(name, xkey))
            fig.savefig(path, dpi=110)
            plt.close(fig)
            made.append(path)
    # per-run profiles, one panel per series (cohesion, no cohesion), cut at the
    # top of the thickest flowing layer (the cell above holds only falling lubricant)
    ztop = max(r["h"] for r in results) + 2.0
    profiles = [("velocity_profiles", "(v_x - v_s) / sqrt(g d_p)", lambda q: q["dvx_mix"]),
                ("lube_phi_profiles", "phi (lubricant)", lambda q: q["phi_lube"]),
                ("lube_fraction_profiles", "lubricant share of the sphere volume",
                 lambda q: q["phi_lube"] / q["phi_mix"] if q["phi_mix"] > 0 else float("nan")),
                ("mu_of_I", "mu = |P_xz| / P_zz", None)]
    for name, label, value in profiles:
        panels = sorted(series.items(), reverse=True)
        fig, axes = plt.subplots(1, len(panels), figsize=(4.2 * len(panels), 3.8), squeeze=False)
        for ax, (coh, rows) in zip(axes[0], panels):
            for r in sorted(rows, key=lambda r: r["Nr"]):
                prof = [{k: float(v) for k, v in q.items()}
                        for q in csv.DictReader(open(os.path.join(outdir, r["run"], "profiles.csv")))]
                tag = "N_r = {:g}".format(r["Nr"])
                if value is None:
                    ax.plot([q["I"] for q in prof], [q["mu"] for q in prof], "o", ms=3, label=tag)
                    ax.set_xscale("log")
                    ax.set_xlabel("I")
                    ax.set_ylabel(label)
                else:
                    prof = [q for q in prof if q["z"] - 1.0 <= ztop]
                    ax.plot([value(q) for q in prof], [q["z"] - 1.0 for q in prof], "-o", ms=3, label=tag)
                    ax.set_xlabel(label)
                    ax.set_ylabel("z above base / d_p")
            ax.set_title("cohesion" if coh else "no cohesion", fontsize=9)
            ax.legend(fontsize=7)
        fig.tight_layout()
        path = os.path.join(pdir, name + ".png")
        fig.savefig(path, dpi=110)
        plt.close(fig)
        made.append(path)
    return made


if __name__ == "__main__":
    for d in sys.argv[1:]:
        res = analyze(d)
        for k, v in res.items():
            print("{:>14s} {}".format(k, v))
