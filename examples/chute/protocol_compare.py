#!/usr/bin/python3
"""Before/after evidence for the chute-protocol fixes of issue 14 on one case:
an OLD run directory (decks of acd925b: tall z-periodic cell, norm sample
layer means, v_s of the mixture, KE/h steady test) and a NEW one (bounded
rain, count-weighted layer sums, v_s of the bulk, flux-trend and mu steady
test), both from sweep.py.

    examples/chute/protocol_compare.py OLD_RUNDIR NEW_RUNDIR [--plot PNG] [--json FILE]

Reads the production snapshots dump/prod.<step>.txt (id x y z vx vy vz; ids
1..25 base, then nbulk bulk spheres, then the lubricant; bulk diameters from
the decks' golden-ratio rule, lubricant d = 1/S with S from params.json), the
block histories steady.txt (and, for the old run, steady_mu.txt: the stress
sums per block, a diagnostic added to the old in.flow, see
doc/validation/protocol_before_after.md) and prints:

1. rain, per run: the share of the lubricant more than 1 d_p above the
   highest bulk sphere (free-fall fraction), the mean -v_z of the downward
   moving lubricant between the highest bulk sphere and 1 d_p above it
   (landing speed), the mean |v| in the free-fall zone, and the lubricant and
   bulk volume fraction profiles against the height above the highest bulk
   sphere (--plot draws them with the lubricant's mean v_z);
2. layer averages on the NEW run's snapshots, both ways: the mean over
   snapshots of per-snapshot layer means with an empty layer counted as 0
   (fix ave/chunk norm sample ave running, the old in.analysis) and the
   count-weighted mean (the new one), per layer, with h and <v_x - v_s> as
   aggregate.py defines them;
3. v_s from the first layer above the base (z in [1, 2)): the mixture's
   (old) and the bulk spheres' (new);
4. the old steady-state test (block KE within ke_tol of its running mean
   over `window` blocks and h within h_tol) and the new one (bulk-flux trend
   below 2 standard errors over non-overlapping windows, |sum P_xz|/sum P_zz
   within mu_band of tan(angle)) applied to both block histories, with
   mu_cell at each block.

Units: lengths d_p, velocities sqrt(g d_p). stdlib + numpy (+ matplotlib for
--plot).
"""

import argparse
import glob
import json
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import aggregate  # noqa: E402  (flowing_layer, layer_weights: the definitions of h and the weights)

NBASE = 25
TAN24 = math.tan(math.radians(24.0))


# ---------------------------------------------------------------- reading
def read_dump(path):
    with open(path) as f:
        lines = f.readlines()
    step = int(lines[1])
    box = np.array([[float(x) for x in lines[5 + k].split()[:2]] for k in range(3)])
    data = np.loadtxt(lines[9:])
    data = data[np.argsort(data[:, 0])]
    return step, box, data


def run_info(rundir):
    info = {}
    p = os.path.join(rundir, "params.json")
    if os.path.exists(p):
        info = json.load(open(p))
    words = open(os.path.join(rundir, "system.txt")).read().split()
    for k in range(0, len(words) - 1, 2):
        info.setdefault("sys_" + words[k], words[k + 1])
    return info


def find_value(info, key, default=None):
    """A value from params.json, whatever its nesting (old and new drivers differ)."""
    if key in info:
        return info[key]
    for v in info.values():
        if isinstance(v, dict):
            r = find_value(v, key)
            if r is not None:
                return r
    return default


def snapshots(rundir, skip_first=True):
    files = sorted(glob.glob(os.path.join(rundir, "dump", "prod.*.txt")),
                   key=lambda p: int(os.path.basename(p).split(".")[1]))
    if skip_first:
        files = files[1:]
    return [read_dump(p) for p in files]


def species(ids, nbulk):
    kind = np.full(len(ids), 2)
    kind[ids <= NBASE] = 3
    kind[(ids > NBASE) & (ids <= NBASE + nbulk)] = 1
    return kind


def volumes(ids, kind, S):
    golden = (ids * 0.6180339887498949) % 1.0
    d = np.where(kind == 1, 0.85 + 0.30 * golden, np.where(kind == 2, 1.0 / S, 1.0))
    return math.pi / 6.0 * d ** 3


# ---------------------------------------------------------------- 1. rain
def rain(snaps, nbulk, S, rel_edges):
    ff, land, land_fast, vff, vz_ff, arrive, low = [], [], [], [], [], [], []
    nrel = len(rel_edges) - 1
    vl_hist = np.zeros(nrel)
    vb_hist = np.zeros(nrel)
    n_hist = np.zeros(nrel)
    vz_hist = np.zeros(nrel)
    area = None
    zb_list, top_list = [], []
    for step, box, d in snaps:
        ids, z, v = d[:, 0].astype(int), d[:, 3], d[:, 4:7]
        kind = species(ids, nbulk)
        vol = volumes(ids, kind, S)
        area = (box[0, 1] - box[0, 0]) * (box[1, 1] - box[1, 0])
        lube = kind == 2
        zb = z[kind == 1].max()
        zb_list.append(zb)
        top_list.append(box[2, 1])
        free = lube & (z > zb + 1.0)
        ff.append(free.sum() / lube.sum())
        low.append(z[free].min() - zb if free.any() else float("nan"))
        if free.any():
            vff.append(np.linalg.norm(v[free], axis=1).mean())
            vz_ff.append(-v[free, 2].mean())
        slab = lube & (z > zb) & (z <= zb + 1.0) & (v[:, 2] < 0)
        if slab.any():
            land.append(-v[slab, 2].mean())
            land_fast.append(np.percentile(-v[slab, 2], 90))
        entry = lube & (z > zb + 1.0) & (z <= zb + 2.0) & (v[:, 2] < 0)
        if entry.any():
            arrive.append(-v[entry, 2].mean())
        rel = z - zb
        for sel, hist, w in ((lube, vl_hist, vol), (kind == 1, vb_hist, vol)):
            h, _ = np.histogram(rel[sel], bins=rel_edges, weights=w[sel])
            hist += h
        c, _ = np.histogram(rel[lube], bins=rel_edges)
        n_hist += c
        s, _ = np.histogram(rel[lube], bins=rel_edges, weights=v[lube, 2])
        vz_hist += s
    ns = len(snaps)
    dbin = np.diff(rel_edges)
    nan = float("nan")
    out = dict(
        snapshots=ns,
        cell_top_minus_zb=float(np.mean(np.array(top_list) - np.array(zb_list))),
        zb=float(np.mean(zb_list)),
        free_fall_fraction=float(np.mean(ff)),
        free_fall_fraction_err=float(np.std(ff, ddof=1) / math.sqrt(ns)) if ns > 1 else nan,
        free_fall_fraction_first=float(ff[0]), free_fall_fraction_last=float(ff[-1]),
        lowest_rain_first=float(low[0]), lowest_rain_last=float(low[-1]),
        landing_speed=float(np.mean(land)) if land else nan,
        landing_speed_p90=float(np.mean(land_fast)) if land_fast else nan,
        arrival_speed=float(np.mean(arrive)) if arrive else nan,
        free_fall_speed=float(np.mean(vff)) if vff else nan,
        free_fall_vz_down=float(np.mean(vz_ff)) if vz_ff else nan,
    )
    prof = dict(rel=0.5 * (rel_edges[1:] + rel_edges[:-1]),
                phi_lube=vl_hist / (ns * area * dbin),
                phi_bulk=vb_hist / (ns * area * dbin),
                vz_lube=np.where(n_hist > 0, vz_hist / np.maximum(n_hist, 1), np.nan),
                n_lube=n_hist / ns)
    # a lubricant-only top layer: lubricant volume above the bulk's reach
    # (more than 0.75 d_p above the highest bulk centre: 0.575 radius + 0.2 coating)
    above = prof["rel"] > 0.75
    out["lube_thickness_above"] = float(np.sum(prof["phi_lube"][above] * dbin[above]))
    band = (prof["rel"] > 0.75) & (prof["rel"] < 2.0)
    out["phi_lube_0.75_2"] = float(np.mean(prof["phi_lube"][band]))
    return out, prof


# ---------------------------------------------------------------- 2./3. layers
def layer_stats(snaps, nbulk, S, dz=1.0):
    """Per snapshot and layer: count, sum vx, sum vx^2+..., volume; per species."""
    nz = int(math.ceil(max(b[2, 1] for _, b, _ in snaps) / dz))
    names = ("bulk", "lube", "mix")
    cnt = {s: np.zeros((len(snaps), nz)) for s in names}
    svx = {s: np.zeros((len(snaps), nz)) for s in names}
    sv2 = {s: np.zeros((len(snaps), nz, 3)) for s in names}
    svk = {s: np.zeros((len(snaps), nz, 3)) for s in names}
    vol = {s: np.zeros((len(snaps), nz)) for s in names}
    area = None
    for i, (step, box, d) in enumerate(snaps):
        area = (box[0, 1] - box[0, 0]) * (box[1, 1] - box[1, 0])
        ids, z, v = d[:, 0].astype(int), d[:, 3], d[:, 4:7]
        kind = species(ids, nbulk)
        V = volumes(ids, kind, S)
        k = np.clip((z / dz).astype(int), 0, nz - 1)
        for s, sel in (("bulk", kind == 1), ("lube", kind == 2), ("mix", kind != 3)):
            cnt[s][i] = np.bincount(k[sel], minlength=nz)
            svx[s][i] = np.bincount(k[sel], weights=v[sel, 0], minlength=nz)
            vol[s][i] = np.bincount(k[sel], weights=V[sel], minlength=nz)
            for c in range(3):
                svk[s][i, :, c] = np.bincount(k[sel], weights=v[sel, c], minlength=nz)
                sv2[s][i, :, c] = np.bincount(k[sel], weights=v[sel, c] ** 2, minlength=nz)
    z = (np.arange(nz) + 0.5) * dz
    return dict(z=z, cnt=cnt, svx=svx, svk=svk, sv2=sv2, vol=vol, area=area, dz=dz)


def averaged(L, s, how):
    """Layer means of v_x, and u^2 terms, over snapshots: 'sample' (empty = 0) or 'count'."""
    c = L["cnt"][s]
    with np.errstate(invalid="ignore", divide="ignore"):
        if how == "sample":
            m = np.where(c > 0, L["svx"][s] / np.maximum(c, 1), 0.0).mean(axis=0)
            mk = np.where(c[..., None] > 0, L["svk"][s] / np.maximum(c, 1)[..., None], 0.0).mean(axis=0)
            m2 = np.where(c[..., None] > 0, L["sv2"][s] / np.maximum(c, 1)[..., None], 0.0).mean(axis=0)
        else:
            tot = c.sum(axis=0)
            m = np.where(tot > 0, L["svx"][s].sum(axis=0) / np.maximum(tot, 1), np.nan)
            mk = L["svk"][s].sum(axis=0) / np.maximum(tot, 1)[:, None]
            m2 = L["sv2"][s].sum(axis=0) / np.maximum(tot, 1)[:, None]
    var = np.sum(m2 - mk ** 2, axis=1)
    return m, var


def flow_quantities(L, how, slip_species):
    base, dz = 1.0, L["dz"]
    z = L["z"]
    vbin = L["area"] * dz
    phi = {s: L["vol"][s].mean(axis=0) / vbin for s in ("bulk", "lube", "mix")}
    h = aggregate.flowing_layer(z, phi["mix"], base, dz)
    w = aggregate.layer_weights(z, base, h, dz)
    first = int(np.argmin(np.abs(z - (base + 0.5 * dz))))
    vx = {s: averaged(L, s, how) for s in ("bulk", "lube", "mix")}
    v_s = vx[slip_species][0][first]
    out = dict(h=h, v_s=float(v_s))
    for s in ("bulk", "mix"):
        m, var = vx[s]
        count = L["cnt"][s].mean(axis=0)
        occupied = count > 0
        ww = w * occupied
        out["dv_" + s] = float(np.nansum(ww * (m - v_s)) / max(np.sum(ww), 1e-300))
        cw = ww * count
        out["u_" + s] = float(math.sqrt(max(np.nansum(cw * var) / max(np.sum(cw), 1e-300), 0.0)))
        out["phi_" + s] = float(np.sum(w * phi[s]) / max(np.sum(w), 1e-300))
        out["Q_" + s] = out["phi_" + s] * L["area"] ** 0.5 * h * out["dv_" + s]
    return out, w


# ---------------------------------------------------------------- 4. steady
def read_rows(path):
    rows = []
    for line in open(path):
        if line.strip() and not line.startswith("#"):
            rows.append([float(x) for x in line.split()])
    return np.array(rows)


def history(rundir):
    """Per block: ke, h, q (bulk flux or bulk speed; the trend test is scale-free), mu."""
    st = read_rows(os.path.join(rundir, "steady.txt"))
    mu_file = os.path.join(rundir, "steady_mu.txt")
    if os.path.exists(mu_file):                      # old in.flow: step ke h vx_bulk
        mu = read_rows(mu_file)                      # step sum_Sxz sum_Szz vx_bulk rain
        n = min(len(st), len(mu))
        return dict(block=np.arange(1, n + 1), ke=st[:n, 1], h=st[:n, 2], q=st[:n, 3],
                    v=st[:n, 3], mu=np.abs(mu[:n, 1]) / np.abs(mu[:n, 2]), num=mu[:n, 1],
                    den=mu[:n, 2], rain=mu[:n, 4], q_is="vx_bulk")
    last = {int(r[0]): r for r in st}                # new: block step ke h q_bulk mu v_bulk rain
    st = np.array([last[k] for k in sorted(last)])
    return dict(block=st[:, 0].astype(int), ke=st[:, 2], h=st[:, 3], q=st[:, 4], v=st[:, 6],
                mu=st[:, 5], num=None, den=None, rain=st[:, 7], q_is="q_bulk")


def production_mu(rundir):
    """|sum P_xz| / sum P_zz over the cell and the production snapshots."""
    old = os.path.join(rundir, "profile_stress.txt")    # old in.flow: running mean, last block
    if os.path.exists(old):
        st = aggregate_last_block(old)
        return float(abs(st[:, 7].sum()) / abs(st[:, 5].sum()))
    state = aggregate.cd.read_state(rundir)             # new: one profile per snapshot
    _, snaps = aggregate.stress_snapshots(rundir, int(float(state["segsteps"])), int(float(state["prod_end"])))
    arr = np.sum([snaps[k] for k in sorted(snaps)], axis=0)
    names, _ = aggregate.cd.read_blocks(sorted(glob.glob(os.path.join(rundir, "stress", "seg.*.txt")))[0])
    col = {n: k for k, n in enumerate(names)}
    return float(abs(arr[:, col["c_stress[5]"]].sum()) / abs(arr[:, col["c_stress[3]"]].sum()))


def aggregate_last_block(path):
    rows, block = [], []
    for line in open(path):
        if line.startswith("#"):
            continue
        parts = line.split()
        if len(parts) == 3:
            if block:
                rows = block
            block = []
        else:
            block.append([float(x) for x in parts])
    return np.array(block if block else rows)


def old_test(H, window=3, min_blocks=4, ke_tol=0.01, h_tol=0.02):
    """First block at which the old in.flow test passes (None if never)."""
    for i in range(len(H["ke"])):
        b = i + 1
        lo = max(0, i - window + 1)
        ke_m, h_m = H["ke"][lo:i + 1].mean(), H["h"][lo:i + 1].mean()
        dke = abs(H["ke"][i] - ke_m) / ke_m
        dh = abs(H["h"][i] - h_m) / h_m
        if b >= min_blocks and b > window and dke < ke_tol and dh < h_tol:
            return b, dke, dh
    return None


def new_test(H, window=4, min_blocks=4, mu_band=0.025, v_arrest=1e-3):
    """Windows of the new in.flow test: (last block, trend, se, mu_window, verdict)."""
    res = []
    n = len(H["q"])
    for start in range(0, n - window + 1, window):
        q = H["q"][start:start + window]
        t = np.arange(1, window + 1)
        sxx = window * (window * window - 1) / 12.0
        trend = (np.sum(t * q) - (window + 1) / 2.0 * q.sum()) / sxx
        resid = np.sum(q * q) - q.sum() ** 2 / window - trend * trend * sxx
        se = math.sqrt(max(resid, 0.0) / (window - 2) / sxx)
        if H["num"] is not None:
            muw = abs(H["num"][start:start + window].sum()) / abs(H["den"][start:start + window].sum())
        else:   # the new steady.txt has the block ratio; the blocks' denominators are alike
            muw = float(np.mean(H["mu"][start:start + window]))
        vw = float(np.mean(H["v"][start:start + window]))
        last = start + window
        if last >= min_blocks and abs(vw) < v_arrest:
            verdict = "arrested"
        elif last >= min_blocks and abs(trend) < 2 * se and abs(muw - TAN24) < mu_band:
            verdict = "yes"
        else:
            verdict = "no"
        res.append((last, trend, se, muw, verdict))
    return res


# ---------------------------------------------------------------- main
def main(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("old")
    p.add_argument("new")
    p.add_argument("--plot", help="PNG: lubricant volume fraction and v_z against height above the bulk")
    p.add_argument("--json", help="write every number as JSON")
    a = p.parse_args(argv)
    result = {}
    rel_edges = np.arange(-6.0, 40.0 + 1e-9, 0.25)
    profs = {}
    snaps_by = {}
    for tag, d in (("old", a.old), ("new", a.new)):
        info = run_info(d)
        S = float(find_value(info, "S", 5))
        nbulk = int(float(info.get("sys_nbulk")))
        snaps = snapshots(d)
        snaps_by[tag] = (snaps, nbulk, S)
        r, prof = rain(snaps, nbulk, S, rel_edges)
        result["rain_" + tag] = r
        profs[tag] = prof

    print("== 1. rain (lengths d_p, speeds sqrt(g d_p)) ==")
    keys = ["snapshots", "zb", "cell_top_minus_zb", "free_fall_fraction", "free_fall_fraction_err",
            "free_fall_fraction_first", "free_fall_fraction_last", "lowest_rain_first", "lowest_rain_last",
            "landing_speed", "landing_speed_p90", "arrival_speed", "free_fall_speed",
            "free_fall_vz_down", "lube_thickness_above", "phi_lube_0.75_2"]
    print("{:>24s} {:>12s} {:>12s}".format("", "old", "new"))
    for k in keys:
        print("{:>24s} {:12.4g} {:12.4g}".format(k, result["rain_old"][k], result["rain_new"][k]))
    print("  phi_lube / phi_bulk / lube v_z vs height above the highest bulk sphere (0.5 d_p bins):")
    for lo in np.arange(-3.0, 8.0, 0.5):
        sel = (profs["old"]["rel"] > lo) & (profs["old"]["rel"] < lo + 0.5)
        row = [lo + 0.25]
        for tag in ("old", "new"):
            pr = profs[tag]
            row += [pr["phi_lube"][sel].mean(), pr["phi_bulk"][sel].mean(), np.nanmean(pr["vz_lube"][sel])
                    if np.isfinite(pr["vz_lube"][sel]).any() else float("nan")]
        print("  {:6.2f}  old {:7.4f} {:7.4f} {:7.3f}   new {:7.4f} {:7.4f} {:7.3f}".format(*row))

    print("\n== 2./3. layer averages and v_s on the NEW run's snapshots ==")
    snaps, nbulk, S = snaps_by["new"]
    L = layer_stats(snaps, nbulk, S)
    combos = {"old: norm sample, v_s mix": ("sample", "mix"),
              "norm sample, v_s bulk": ("sample", "bulk"),
              "count-weighted, v_s mix": ("count", "mix"),
              "new: count-weighted, v_s bulk": ("count", "bulk")}
    result["layers"] = {}
    for name, (how, sl) in combos.items():
        q, w = flow_quantities(L, how, sl)
        result["layers"][name] = q
        print("  {:32s} ".format(name) + " ".join("{} {:.4g}".format(k, v) for k, v in q.items()))
    occ = (L["cnt"]["mix"] > 0).mean(axis=0)
    print("  per layer (z centre, share of snapshots occupied, v_x norm sample vs count-weighted, ratio):")
    result["layer_table"] = []
    hnew = result["layers"]["new: count-weighted, v_s bulk"]["h"]
    for s in ("mix", "bulk", "lube"):
        ms, _ = averaged(L, s, "sample")
        mc, _ = averaged(L, s, "count")
        occ_s = (L["cnt"][s] > 0).mean(axis=0)
        for k, zc in enumerate(L["z"]):
            if zc < 1.0 or occ_s[k] == 0:
                continue
            if zc > 1.0 + hnew + 2.5:
                continue
            row = dict(species=s, z=float(zc), occupied=float(occ_s[k]), n_mean=float(L["cnt"][s][:, k].mean()),
                       vx_sample=float(ms[k]), vx_count=float(mc[k]))
            result["layer_table"].append(row)
            print("   {:4s} z {:5.1f} occ {:5.3f} n {:8.2f} vx {:8.4f} {:8.4f} ratio {:6.3f}".format(
                s, zc, occ_s[k], row["n_mean"], ms[k], mc[k], ms[k] / mc[k] if mc[k] else float("nan")))
    first = 1
    vs = {}
    for s in ("bulk", "mix", "lube"):
        c = L["cnt"][s][:, first].sum()
        vs[s] = float(L["svx"][s][:, first].sum() / c) if c else float("nan")
    result["v_s_new_snapshots"] = vs
    print("  v_s (count-weighted, z in [1, 2)): bulk {bulk:.4f}  mixture {mix:.4f}  lubricant {lube:.4f}".format(**vs))
    print("  lubricant share of the first layer's spheres: {:.3f}".format(
        L["cnt"]["lube"][:, first].sum() / L["cnt"]["mix"][:, first].sum()))
    snaps_o, nbulk_o, S_o = snaps_by["old"]
    Lo = layer_stats(snaps_o, nbulk_o, S_o)
    vs_o = {}
    for s in ("bulk", "mix", "lube"):
        c = Lo["cnt"][s][:, first].sum()
        vs_o[s] = float(Lo["svx"][s][:, first].sum() / c) if c else float("nan")
    result["v_s_old_snapshots"] = vs_o
    print("  old run's snapshots: v_s bulk {bulk:.4f}  mixture {mix:.4f}  lubricant {lube:.4f}".format(**vs_o))
    result["layers_old_snapshots"] = {}
    for name, (how, sl) in combos.items():
        q, w = flow_quantities(Lo, how, sl)
        result["layers_old_snapshots"][name] = q
        print("  old snaps {:32s} ".format(name) + " ".join("{} {:.4g}".format(k, v) for k, v in q.items()))

    print("\n== 4. steady-state tests on the block histories ==")
    for tag, d in (("old", a.old), ("new", a.new)):
        H = history(d)
        print("  {} run ({} blocks; q = {}):".format(tag, len(H["ke"]), H["q_is"]))
        for i in range(len(H["ke"])):
            lo = max(0, i - 2)
            dke = abs(H["ke"][i] - H["ke"][lo:i + 1].mean()) / H["ke"][lo:i + 1].mean()
            dh = abs(H["h"][i] - H["h"][lo:i + 1].mean()) / H["h"][lo:i + 1].mean()
            print("    block {:2d} KE {:9.4g} dKE {:6.3f} h {:6.3f} dh {:6.4f} q {:8.4g} v {:7.4f} mu {:6.4f} rain {:6.4f}".format(
                i + 1, H["ke"][i], dke, H["h"][i], dh, H["q"][i], H["v"][i], H["mu"][i], H["rain"][i]))
        o = old_test(H)
        nw = new_test(H)
        result["steady_" + tag] = dict(
            blocks=len(H["ke"]), old_fires=o[0] if o else None,
            mu_at_old=float(H["mu"][o[0] - 1]) if o else None,
            new_windows=[dict(last=w[0], trend=w[1], se=w[2], mu=w[3], verdict=w[4]) for w in nw],
            mu=[float(x) for x in H["mu"]], v=[float(x) for x in H["v"]])
        logf = os.path.join(d, "sweep.log")
        for line in open(logf if os.path.exists(logf) else os.path.join(d, "log.flow.lammps")):
            if line.startswith("in.flow: window of") or line.startswith("WARNING: no steady") \
                    or line.startswith("in.flow: steady after") or line.startswith("WARNING: not steady"):
                print("    deck log: " + line.rstrip())
        mp = production_mu(d)
        result["steady_" + tag + "_mu_cell_production"] = mp
        print("    mu_cell over production: {:.4f}".format(mp))
        print("    old test fires at block {}".format(
            "{} (dKE {:.4f}, dh {:.4f}; mu_cell there {:.4f})".format(o[0], o[1], o[2], H["mu"][o[0] - 1])
            if o else "never"))
        for w in nw:
            print("    new test, window to block {:2d}: trend {:+.4g} +- {:.3g}, mu {:.4f} -> {}".format(*w))

    if a.json:
        with open(a.json, "w") as f:
            json.dump(result, f, indent=1, default=float)
    if a.plot:
        with open(os.path.join(a.new, "params.json")) as f:
            rain_speed = float(json.load(f)["deck"]["rain_speed"])
        plot(a.plot, profs, snaps_by, rain_speed)


def plot(path, profs, snaps_by, rain_speed):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, 2, figsize=(10, 5.2), sharey=True)
    colors = {"old": "tab:red", "new": "tab:blue"}
    label = {"old": "before (acd925b: tall z-periodic cell)", "new": "after (cell top + drag zone)"}
    for tag, pr in profs.items():
        axes[0].plot(pr["phi_lube"], pr["rel"], color=colors[tag], label="lubricant, " + label[tag])
        axes[0].plot(pr["phi_bulk"], pr["rel"], color=colors[tag], ls=":", label="bulk, " + label[tag])
        axes[1].plot(pr["vz_lube"], pr["rel"], color=colors[tag], label=label[tag])
    for ax in axes:
        ax.axhline(0.0, color="k", lw=0.6)
        ax.axhline(1.0, color="gray", lw=0.6, ls="--")
        ax.grid(alpha=0.3)
    axes[0].set_xscale("symlog", linthresh=1e-4)
    axes[0].set_xlim(0, 1.5)
    axes[0].set_xlabel("volume fraction (per 0.25 d_p bin)")
    axes[0].set_ylabel("height above the highest bulk sphere centre, z - z_top,bulk / d_p")
    axes[0].legend(fontsize=7, loc="upper left")
    axes[1].set_xlabel("mean v_z of the lubricant / sqrt(g d_p)")
    vt = -rain_speed * math.cos(math.radians(24.0))
    axes[1].axvline(vt, color="tab:blue", lw=0.6, ls="--")
    axes[1].text(vt - 0.1, 20, "drag terminal v_z\n= -{:g} cos 24".format(rain_speed), fontsize=7,
                 color="tab:blue", ha="right")
    axes[1].text(0.02, 0.25, "free-fall zone: > 1 d_p above the highest bulk sphere", fontsize=7,
                 color="gray", transform=axes[1].get_yaxis_transform())
    axes[1].legend(fontsize=7, loc="upper left")
    top = max(float(np.nanmax(np.where(pr["n_lube"] > 0, pr["rel"], np.nan))) for pr in profs.values())
    axes[0].set_ylim(-5, top + 1)
    S = snaps_by["new"][2]
    fig.suptitle("Rain before/after: S = {:g}, N_r = 25, C = 4e4, tangential_reduce yes, 100 bulk spheres "
                 "(production snapshots)".format(S), fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=110)


if __name__ == "__main__":
    main(sys.argv[1:])
