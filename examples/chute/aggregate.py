#!/usr/bin/python3
"""Turns the files in.flow and in.analysis write into the study's quantities,
each with a standard error from block means (one dict per run, profiles as
CSV). Used by sweep.py; also runs alone:

    examples/chute/aggregate.py RUNDIR [RUNDIR ...]

Definitions (doc/chute.md): layers dz = 1 d_p thick; the base top is z = 1.
Per block of snapshots, per layer: means are count-weighted (every sphere in
every snapshot weighs the same). The flowing layer runs from the base top to
the height where the mixture volume fraction falls below half its maximum
(linear interpolation between layers); v_s is the bulk spheres' v_x in the
first layer above the base (v_s_mix: the mixture's); <phi> and <v_x - v_s> are
averages over the flowing layer; <Q> = <phi> W h <v_x - v_s> in units of
d_p^2 sqrt(g d_p); u = sqrt(sum_k <c_k^2> - <c_k>^2). Every quantity is
computed per block; the value is the mean over the blocks and its error the
standard error of that mean, std(blocks)/sqrt(n_blocks).
"""

import csv
import glob
import json
import math
import os
import re
import sys
import warnings

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import chute_driver as cd  # noqa: E402

RHO_BULK = 6.0 / math.pi    # mass 1 for d_p = 1
SPECIES = ("bulk", "lube", "mix")


def read_system(path):
    words = open(path).read().split()
    out = {}
    for k in range(0, len(words) - 1, 2):
        out[words[k]] = float(words[k + 1]) if cd.is_number(words[k + 1]) else words[k + 1]
    return out


def chunk_blocks(path):
    """fix ave/chunk file -> (steps, {column: array [block, layer]})."""
    names, blocks = cd.read_blocks(path)
    steps = [s for s, _ in blocks]
    data = np.array([rows for _, rows in blocks])
    return steps, {n: data[:, :, k] for k, n in enumerate(names)}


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


def ratio(num, den):
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(den > 0, num / np.where(den > 0, den, 1.0), np.nan)


def block_quantities(z, cols, lx, ly, dz, base):
    """The study's quantities for one block. cols[species][name] is a layer
    array of block-mean sums (Ncount, vx, ..., v_vol, v_volvx)."""
    vbin = lx * ly * dz
    phi = {s: cols[s]["v_vol"] / vbin for s in SPECIES}
    mean = {s: {k: ratio(cols[s][k], cols[s]["Ncount"]) for k in
                ("vx", "vy", "vz", "v_vx2", "v_vy2", "v_vz2")} for s in SPECIES}
    h = flowing_layer(z, phi["mix"], base, dz)
    w = layer_weights(z, base, h, dz)
    first = int(np.argmin(np.abs(z - (base + 0.5 * dz))))
    v_slip = mean["bulk"]["vx"][first]
    v_slip_mix = mean["mix"]["vx"][first]
    if not np.isfinite(v_slip):   # no bulk sphere in the first layer in this block
        v_slip = v_slip_mix
    q = dict(h=h, v_slip=v_slip, v_slip_mix=v_slip_mix)
    profile = {}
    for s in SPECIES:
        count = cols[s]["Ncount"]
        vx = mean[s]["vx"]
        var = sum(mean[s]["v_vx2" if k == 0 else "v_vy2" if k == 1 else "v_vz2"] -
                  mean[s][("vx", "vy", "vz")[k]] ** 2 for k in range(3))
        occupied = count > 0
        ww = w * occupied
        q["phi_" + s] = float(np.sum(w * phi[s]) / max(np.sum(w), 1e-300))
        q["dv_" + s] = float(np.nansum(ww * (vx - v_slip)) / max(np.sum(ww), 1e-300))
        cw = ww * count
        q["u_" + s] = float(math.sqrt(max(np.nansum(cw * var) / max(np.sum(cw), 1e-300), 0.0)))
        q["Q_" + s] = q["phi_" + s] * ly * h * q["dv_" + s]
        flux = cols[s]["v_volvx"] / vbin - phi[s] * v_slip
        q["Qflux_" + s] = float(np.sum(w * flux) * dz * ly)
        profile["phi_" + s] = phi[s]
        profile["vx_" + s] = vx
        profile["dvx_" + s] = vx - v_slip
    return q, profile, w


def stress_snapshots(rundir, segsteps, prod_end):
    """Per-snapshot stress profiles from in.flow's segment files: {step: rows}.
    Segment i covers (start_i, start_{i+1}]: its first step is computed in a
    run's setup and already belongs to the segment before. Only the segments
    of this production count (a flow started over may leave others)."""
    segments = sorted((int(os.path.basename(p).split(".")[1]), p)
                      for p in glob.glob(os.path.join(rundir, "stress", "seg.*.txt")))
    segments = [(start, p) for start, p in segments if start % segsteps == 0 and start < prod_end]
    starts = [start for start, _ in segments]
    files = [p for _, p in segments]
    names, snaps = None, {}
    for k, path in enumerate(files):
        end = starts[k + 1] if k + 1 < len(files) else float("inf")
        names, blocks = cd.read_blocks(path)
        for step, rows in blocks:
            if starts[k] < step <= end:
                snaps[step] = np.array(rows)
    return names, snaps


PRODUCTION_LIMIT = 3.0     # standard errors (doc/validation.md, amendment A1)


def judged_angle(rundir, state):
    """tan(angle) of the flow that was run: from flow.state, or for runs of
    older decks from the driver's params.json; None if neither records it."""
    if "tan_angle_used" in state:
        return float(state["tan_angle_used"])
    path = os.path.join(rundir, "params.json")
    if os.path.exists(path):
        with open(path) as f:
            deck = json.load(f).get("deck", {})
        if "angle" in deck:
            return math.tan(math.radians(float(deck["angle"])))
    return None


def trend_t(values):
    """Slope of a least-squares line through values (one per block) in units
    of its standard error (from the residuals, n - 2 degrees of freedom)."""
    y = np.asarray(values, dtype=float)
    if len(y) < 3 or not np.all(np.isfinite(y)):
        return float("nan")
    x = np.arange(len(y), dtype=float) - (len(y) - 1) / 2.0
    slope = np.dot(x, y) / np.dot(x, x)
    resid = y - y.mean() - slope * x
    se = math.sqrt(np.dot(resid, resid) / (len(y) - 2) / np.dot(x, x))
    return slope / se if se > 0 else (0.0 if slope == 0 else math.copysign(float("inf"), slope))


def production_verdict(window_verdict, trend, mu_dev, limit=PRODUCTION_LIMIT):
    """The steady-state verdict with the production's own check (amendment A1):
    a run that passed the window test is `unbalanced` if its production shows
    a bulk-flux trend, or a mean |sum P_xz| / sum P_zz different from
    tan(angle), by more than limit standard errors; both are zero in a steady
    flow."""
    if window_verdict != "yes":
        return window_verdict
    if math.isnan(trend) or math.isnan(mu_dev):
        return "unchecked"
    return "unbalanced" if abs(trend) > limit or abs(mu_dev) > limit else "yes"


def mean_se(values):
    v = np.array([x for x in values if np.isfinite(x)], dtype=float)
    if len(v) == 0:
        return float("nan"), float("nan")
    if len(v) == 1:
        return float(v[0]), float("nan")
    return float(v.mean()), float(v.std(ddof=1) / math.sqrt(len(v)))


def analyze(rundir):
    # layers that are empty in every block give NaN means, on purpose
    with warnings.catch_warnings(), np.errstate(invalid="ignore", divide="ignore"):
        warnings.simplefilter("ignore", RuntimeWarning)
        return _analyze(rundir)


LOOP_TIME = re.compile(r"^Loop time of (\S+) on (\d+) procs")
CPU_USE = re.compile(r"^(\S+)% CPU use with")


def lammps_hours(rundir):
    """(wall, core) hours of every LAMMPS run command in the run directory's
    sweep.log (all stages and calls): wall is the loop time, core the loop
    time x ranks x the CPU use LAMMPS reports (below 100% while runs share
    cores). A run killed before its end reports nothing. NaN without sweep.log."""
    path = os.path.join(rundir, "sweep.log")
    if not os.path.exists(path):
        return float("nan"), float("nan")
    wall = core = 0.0
    pending = None
    with open(path, errors="replace") as f:
        for line in f:
            m = LOOP_TIME.match(line)
            if m:
                pending = (float(m.group(1)), int(m.group(2)))
                wall += pending[0]
                continue
            m = CPU_USE.match(line)
            if m and pending:
                core += pending[0] * pending[1] * float(m.group(1)) / 100.0
                pending = None
    return wall / 3600.0, core / 3600.0


def _analyze(rundir):
    sysinfo = read_system(os.path.join(rundir, "system.txt"))
    lx, ly, dz, base = sysinfo["Lx"], sysinfo["Ly"], sysinfo["dz"], sysinfo["base_top"]
    state = cd.read_state(rundir)
    snapevery = int(float(state["snapevery"]))
    steps, cols = None, {}
    for s in SPECIES:
        steps, cols[s] = chunk_blocks(os.path.join(rundir, "profile_{}.txt".format(s)))
    nblocks = len(steps)
    z = cols["mix"]["Coord1"][0]
    per_block, profiles, weights = [], [], []
    for b in range(nblocks):
        q, prof, w = block_quantities(z, {s: {k: v[b] for k, v in cols[s].items()} for s in SPECIES},
                                      lx, ly, dz, base)
        per_block.append(q)
        profiles.append(prof)
        weights.append(w)

    gnames, grows = cd.read_table(os.path.join(rundir, "global.txt"))
    for b, row in enumerate(grows[:nblocks]):
        g = dict(zip(gnames, row))
        per_block[b].update(sigma=g["sigma"], sigma_std=math.sqrt(max(g["sigma2"] - g["sigma"] ** 2, 0.0)),
                            n_pp=g["n_pp"], n_pl=g["n_pl"], n_ll=g["n_ll"], Z_p=g["Z_p"], Z_l=g["Z_l"],
                            sumZ=g["sum_Z"], contacts=g["contacts"])

    # stress: per snapshot from in.flow, grouped into the analysis blocks
    snames, snaps = stress_snapshots(rundir, int(float(state["segsteps"])), int(float(state["prod_end"])))
    block_len = steps[0] if steps else 0
    stress_prof = []
    if snaps and block_len:
        col = {n: k for k, n in enumerate(snames)}
        vbin = lx * ly * dz
        for b in range(nblocks):
            rows = [snaps[st] for st in sorted(snaps) if b * block_len < st <= (b + 1) * block_len]
            if not rows:
                per_block[b].update(mu_layer=float("nan"), mu_cell=float("nan"), I_layer=float("nan"))
                stress_prof.append(None)
                continue
            arr = np.mean(rows, axis=0)
            nl = min(len(z), arr.shape[0])
            pzz = -arr[:nl, col["c_stress[3]"]] / vbin
            pxz = -arr[:nl, col["c_stress[5]"]] / vbin
            vx = np.nan_to_num(profiles[b]["vx_mix"][:nl])
            gamma = np.gradient(vx, z[:nl])
            with np.errstate(divide="ignore", invalid="ignore"):
                mu = np.where(pzz > 0, np.abs(pxz) / pzz, np.nan)
                inertial = np.where(pzz > 0, np.abs(gamma) / np.sqrt(pzz / RHO_BULK), np.nan)
            inside = (weights[b][:nl] > 0.99) & np.isfinite(mu)
            per_block[b]["mu_layer"] = float(np.nanmean(mu[inside])) if inside.any() else float("nan")
            per_block[b]["I_layer"] = float(np.nanmean(inertial[inside])) if inside.any() else float("nan")
            per_block[b]["mu_cell"] = float(abs(np.sum(pxz)) / np.sum(pzz))
            stress_prof.append(dict(P_zz=pzz, P_xz=pxz, gamma_dot=gamma, mu=mu, I=inertial))

    out = dict(nbulk=int(sysinfo["nbulk"]), nlube=int(sysinfo["nlube"]), blocks=nblocks,
               steady=state.get("steady", "unknown"), flow_blocks=int(float(state.get("nblock", 0))),
               snapevery=snapevery, prod_steps=int(float(state["prod_end"])))
    for key in per_block[0]:
        m, se = mean_se([q.get(key, float("nan")) for q in per_block])
        out[key] = m
        out[key + "_err"] = se
    # the production's own steadiness: bulk-flux trend and mu_cell - tan(angle), in standard errors
    out["prod_trend_t"] = trend_t([q.get("Qflux_bulk", float("nan")) for q in per_block])
    tan_angle = judged_angle(rundir, state)
    mu, mu_se = out.get("mu_cell", float("nan")), out.get("mu_cell_err", float("nan"))
    out["prod_mu_t"] = (mu - tan_angle) / mu_se if tan_angle is not None and mu_se > 0 else float("nan")
    out["tan_angle"] = tan_angle if tan_angle is not None else float("nan")
    out["steady_window"] = out["steady"]
    out["steady"] = production_verdict(out["steady"], out["prod_trend_t"], out["prod_mu_t"])

    # rain: the share of the lubricant in the free-fall zone, last flow window
    snames_f, srows = cd.read_table(os.path.join(rundir, "steady.txt"))
    if srows:
        last = {int(r[0]): r for r in srows}     # a block rerun after a kill appears twice
        rows = [last[k] for k in sorted(last)][-4:]
        out["rain_fraction"] = float(np.mean([r[snames_f.index("rain_fraction")] for r in rows]))

    # profiles: block means, with standard errors for v_x and phi
    profile_cols = {"z": z}
    for key in profiles[0]:
        stack = np.array([p[key] for p in profiles])
        with np.errstate(invalid="ignore"):
            profile_cols[key] = np.nanmean(stack, axis=0) if np.isfinite(stack).any() else stack[0]
            if nblocks > 1 and (key.startswith("vx_") or key.startswith("phi_")):
                n = np.sum(np.isfinite(stack), axis=0)
                profile_cols[key + "_err"] = np.where(n > 1, np.nanstd(stack, axis=0, ddof=1) /
                                                      np.sqrt(np.maximum(n, 1)), np.nan)
    valid = [p for p in stress_prof if p is not None]
    if valid:
        for key in valid[0]:
            profile_cols[key] = np.nanmean(np.array([p[key] for p in valid]), axis=0)
    n = len(z)
    with open(os.path.join(rundir, "profiles.csv"), "w", newline="") as f:
        wr = csv.writer(f)
        keys = list(profile_cols.keys())
        wr.writerow(keys)
        for k in range(n):
            wr.writerow(["{:.6g}".format(profile_cols[c][k]) if k < len(profile_cols[c]) else "nan"
                         for c in keys])
    out["wall_hours"], out["core_hours"] = lammps_hours(rundir)
    return out


TABLE_COLUMNS = ["Nr", "Nr_per_saturation", "steady", "Qflux_mix", "Q_mix", "Q_bulk", "h", "v_slip",
                 "phi_mix", "u_mix", "sigma", "n_pp", "n_pl", "n_ll", "Z_p", "mu_cell"]


def cell(r, k):
    v = r.get(k, "")
    if isinstance(v, str):
        return v
    err = r.get(k + "_err")
    if err is not None and isinstance(err, float) and math.isfinite(err):
        return "{:.3g} ± {:.2g}".format(v, err)
    return "{:.3g}".format(v)


def table(results):
    """The main columns of results.csv as a Markdown table, cohesive runs first."""
    lines = ["| cohesion | C | " + " | ".join(TABLE_COLUMNS) + " |",
             "|---" * (len(TABLE_COLUMNS) + 2) + "|"]
    for r in sorted(results, key=lambda r: (-r["cohesion"], r["Nr"])):
        cells = ["yes" if r["cohesion"] else "no", "{:g}".format(r["C"])] + [cell(r, k) for k in TABLE_COLUMNS]
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


if __name__ == "__main__":
    if len(sys.argv) < 2 or sys.argv[1] in ("-h", "--help"):
        print("usage: aggregate.py RUNDIR [RUNDIR ...]: the study's quantities of each analysed run, with errors")
        sys.exit(0 if len(sys.argv) > 1 else 2)
    for d in sys.argv[1:]:
        res = analyze(d)
        for k, v in res.items():
            print("{:>16s} {}".format(k, v))
