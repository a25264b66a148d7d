#!/usr/bin/python3
"""Amendment D2 of doc/validation.md: how much the rain zone's drag of the
campaign decks (fix viscous on all of v) braked a run. Over the production
snapshots after the first (dump/prod.*.txt), the lubricant more than 1 d_p
above the highest bulk sphere felt gamma v with gamma = m_l g / rain_speed;
beyond balancing its own weight (m_l g sin theta along x) that force brakes
the layer. Printed per run: the zone's share of the lubricant, its mean v_x
and v_z, the brake

    B = (sum_zone v_x / rain_speed - N_zone sin theta) / (W sin theta)

(W: the weight of bulk and lubricant in m_l g), its standard error over the
snapshots, the cell friction a steady flow has under that drag,
(W sin - D_x) / (W cos - D_z), and the verdict: `braked` if B > 0.01, else
`stands`. Runs whose flow ran with amendment D1's decks (the last in.flow
command in their sweep.log names a deck folder ending in -rainD) or with
main's decks from 1d48c21 on (their logs hold the line in.chute.common prints
then) have no such drag: B = 0.

    doc/validation/campaign/rain_check.py [--touching] RUN_DIR_OR_FOLDER...

A folder is searched for run directories (those with analysis.done). With
--touching, every tenth snapshot also gives the share of the zone's
lubricant within 1.02 d_l of another lubricant sphere (rain is dilute, a
packed layer is not) and the quartiles of its height above the highest bulk
sphere.
"""
import glob
import json
import math
import os
import sys

import numpy as np

LIMIT = 0.01


def runs_under(path):
    if os.path.exists(os.path.join(path, "analysis.done")):
        return [path]
    return sorted(os.path.dirname(p) for p in glob.glob(os.path.join(path, "**", "analysis.done"), recursive=True))


def decks_of(run):
    """The deck folder of the run's flow: its sweep.log's last in.flow command
    (a preparation interrupted and resumed with other decks names both), else
    its last command's."""
    flow = last = ""
    with open(os.path.join(run, "sweep.log")) as f:
        for line in f:
            words = line.split()
            if line.startswith("# ") and "deckdir" in words:
                last = words[words.index("deckdir") + 1]
                if "-in" in words and os.path.basename(words[words.index("-in") + 1]) == "in.flow":
                    flow = last
    return flow or last


NEW_DRAG = "rain zone drag on sinking faster than rain_speed/2 only"


def new_drag(run, decks):
    """Whether the run's flow felt amendment D's drag (no brake by construction)."""
    if decks.rstrip("/").endswith("-rainD"):
        return True
    for log in glob.glob(os.path.join(run, "log*.lammps")) + [os.path.join(run, "sweep.log")]:
        if os.path.exists(log):
            with open(log, errors="replace") as f:
                if any(NEW_DRAG in line for line in f):
                    return True
    return False


def snapshot(path, n_fixed):
    with open(path) as f:
        lines = f.readlines()
    box = np.array([[float(x) for x in line.split()] for line in lines[5:8]])
    a = np.loadtxt(lines[9:], ndmin=2)
    ids, v = a[:, 0].astype(int), a[:, 4:7]
    return ids > n_fixed, a[:, 1:4] - box[:, 0], v, box[:, 1] - box[:, 0]


def touching(pos, lube, zone, size, d_l):
    """Share of the zone's lubricant with another lubricant sphere within 1.02 d_l
    (periodic in x and y), and the quartiles of the zone's heights."""
    from scipy.spatial import cKDTree
    p = pos.copy()
    for k in (0, 1):
        p[:, k] = np.mod(p[:, k], size[k])
        p[p[:, k] >= size[k], k] = 0.0
    p[:, 2] = np.clip(p[:, 2], 0.0, size[2])
    tree = cKDTree(p, boxsize=[size[0], size[1], 2.0 * size[2] + 1.0])
    idx = np.where(zone)[0]
    near = sum(1 for i in idx if any(j != i and lube[j] for j in tree.query_ball_point(p[i], 1.02 * d_l)))
    return near / max(1, len(idx))


def check(run, with_touching=False):
    with open(os.path.join(run, "params.json")) as f:
        deck = json.load(f)["deck"]
    S, nbulk, W = float(deck["S"]), int(deck["nbulk"]), int(deck.get("W", 5))
    theta = math.radians(float(deck.get("angle", 24)))
    speed = float(deck.get("rain_speed", 1.0))
    n_fixed = W * W + nbulk          # base and bulk come first, the lubricant last
    decks = decks_of(run)
    files = sorted(glob.glob(os.path.join(run, "dump", "prod.*.txt")), key=lambda p: int(p.split(".")[-2]))[1:]
    rows, near, heights = [], [], []
    for k, path in enumerate(files):
        lube, pos, v, size = snapshot(path, n_fixed)
        z = pos[:, 2]
        if not lube.any():
            return dict(run=run, decks=decks, note="no lubricant")
        bulk_top = z[~lube].max()
        zone = lube & (z > bulk_top + 1.0)
        if with_touching and k % 10 == 0 and zone.any():
            near.append(touching(pos, lube, zone, size, 1.0 / S))
            heights.append(z[zone] - bulk_top)
        weight = nbulk * S ** 3 + lube.sum()
        dx, dz = v[zone, 0].sum() / speed, -v[zone, 2].sum() / speed
        rows.append((zone.sum() / lube.sum(), v[zone, 0].mean() if zone.any() else 0.0,
                     v[zone, 2].mean() if zone.any() else 0.0,
                     (dx - zone.sum() * math.sin(theta)) / (weight * math.sin(theta)),
                     (weight * math.sin(theta) - dx) / (weight * math.cos(theta) - dz)))
    r = np.array(rows)
    rain_d = new_drag(run, decks)
    brake, brake_se = (0.0, 0.0) if rain_d else (r[:, 3].mean(), r[:, 3].std(ddof=1) / math.sqrt(len(r)))
    out = dict(run=run, decks=os.path.basename(decks.rstrip("/")), zone=r[:, 0].mean(), vx=r[:, 1].mean(),
               vz=r[:, 2].mean(), brake=brake, brake_se=brake_se,
               mu=math.tan(theta) if rain_d else r[:, 4].mean(), snapshots=len(r),
               verdict="braked" if brake > LIMIT else "stands")
    if near:
        out.update(touching=float(np.mean(near)), height=np.percentile(np.concatenate(heights), [25, 50, 75]))
    return out


def main(argv):
    with_touching = "--touching" in argv
    argv = [a for a in argv if a != "--touching"]
    if not argv:
        print(__doc__.strip())
        return 2
    print("| run | decks | zone share of the lubricant | zone v_x | zone v_z | B | steady mu_cell with the drag | verdict |"
          + (" touching | height above the bulk (quartiles) |" if with_touching else ""))
    print("|---|---|---|---|---|---|---|---|" + ("---|---|" if with_touching else ""))
    for path in argv:
        for run in runs_under(path):
            c = check(run, with_touching)
            name = os.path.relpath(run)
            if "note" in c:
                print("| {} | {} | {} | - | - | 0 | - | stands |".format(name, os.path.basename(c["decks"]), c["note"]))
                continue
            line = "| {} | {} | {:.3f} | {:.2f} | {:.2f} | {:.4f} +- {:.4f} | {:.3f} | {} |".format(
                name, c["decks"], c["zone"], c["vx"], c["vz"], c["brake"], c["brake_se"], c["mu"], c["verdict"])
            if with_touching:
                line += " {} | {} |".format("{:.2f}".format(c["touching"]) if "touching" in c else "-",
                                            "{:.2f} {:.2f} {:.2f}".format(*c["height"]) if "height" in c else "-")
            print(line)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
