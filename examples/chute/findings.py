"""The sweep's decision rules of doc/validation.md, applied to result rows
(sweep.py's, or its results.csv read back): a flow-rate maximum, lubrication
at the maximum, dilation at the maximum, a <phi> minimum. Each comparison is
a difference in combined standard errors; only runs with steady = yes take
part, and a run that is not steady breaks each comparison it is in. With a
realization spread {quantity: r} (amendment B6b), a run's error in that
quantity is sqrt(se^2 + (r x)^2) for its value x. trends() judges the study's
other findings by amendment C: coverage, contacts, the rms velocity and the
dry series."""

import math
import re

# "by more than 2 combined standard errors" (doc/validation.md, sweep rules)
LIMIT = 2.0
# what the rules compare and amendment B6a's ensemble measures without lubricant
SPREAD_QUANTITIES = ("Qflux_mix", "h", "phi_mix", "u_mix", "u_bulk", "dv_bulk", "n_pp", "Z_p")


def num(r, k):
    try:
        return float(r[k])
    except (KeyError, TypeError, ValueError):
        return float("nan")


def steady(r):
    return r.get("steady") == "yes"


def label(r):
    return "N_r = {:g}{}".format(num(r, "Nr"), "" if steady(r) else " ({})".format(r.get("steady")))


def error(r, key, spread):
    return math.hypot(num(r, key + "_err"), (spread or {}).get(key, 0.0) * num(r, key))


def compare(a, b, key, sign=1.0, spread=None):
    """('yes', z) if sign*(a - b) exceeds LIMIT combined errors, ('no', z) if both
    are steady and it does not, ('broken', nan) if either is not steady or a
    value or error is missing."""
    if not (steady(a) and steady(b)):
        return "broken", float("nan")
    # a value or error that is missing decides nothing either way
    z = sign * step(b, a, key, spread)
    if math.isnan(z):
        return "broken", z
    return ("yes" if z > LIMIT else "no"), z


def extrema(series, key, sign, spread=None):
    """Every interior point of a series sorted by N_r, with 'yes' if it exceeds
    (sign +1) or undercuts (sign -1) both neighbours, 'no' if a steady
    comparison rules that out, 'undecided' if only a broken one is left."""
    out = []
    for k in range(1, len(series) - 1):
        left = compare(series[k], series[k - 1], key, sign, spread)
        right = compare(series[k], series[k + 1], key, sign, spread)
        results = (left[0], right[0])
        status = "no" if "no" in results else "yes" if results == ("yes", "yes") else "undecided"
        out.append(dict(row=series[k], status=status, z=(left[1], right[1]),
                        neighbours=(series[k - 1], series[k + 1])))
    return out


def overall(cands):
    for status in ("yes", "undecided"):
        if any(c["status"] == status for c in cands):
            return status
    return "no"


def margin_text(z):
    return "{:+.1f}".format(z) if math.isfinite(z) else "not comparable"


def describe(c, what):
    lo, hi = c["neighbours"]
    zs = ", ".join(margin_text(z) for z in c["z"])
    return "{} {} against {} and {}: {} SE".format(label(c["row"]), what, label(lo), label(hi), zs)


def extremum_finding(name, cands, what):
    """A maximum or minimum finding from extrema(): verdict and evidence."""
    if not cands:
        return name, "undecided", ["fewer than three cohesive N_r"]
    return name, overall(cands), [describe(c, what if c["status"] == "yes" else "is compared") for c in cands]


def pairwise(a, b, key, spread, text):
    """One comparison at a maximum as (status, evidence); broken is undecided."""
    s, z = compare(a, b, key, spread=spread)
    return ("undecided" if s == "broken" else s), "{}: {}".format(text, margin_text(z) + (
        " SE" if math.isfinite(z) else ""))


def series_of(rows, cohesive, planned=None):
    """The cohesive (or dry) series sorted by N_r; the run without lubricant
    belongs to both (cohesion acts only between bulk and lubricant). With
    planned = {"cohesive": [N_r...], "dry": [N_r...]}, a planned N_r without a
    row is in the series as a run that is not steady ('missing'), so that it
    breaks the comparisons it would be in instead of moving its neighbours."""
    picked = {}
    for r in rows:
        nr = num(r, "Nr")
        if nr == 0 or int(num(r, "cohesion")) == int(cohesive):
            if nr not in picked or int(num(r, "cohesion")) == int(cohesive):
                picked[nr] = r
    for nr in (planned or {}).get("cohesive" if cohesive else "dry", []):
        if float(nr) not in picked:
            picked[float(nr)] = dict(Nr=str(nr), cohesion=str(int(cohesive)), steady="missing")
    return [picked[k] for k in sorted(picked)]


def judge(rows, spread=None, planned=None):
    """The four findings: a list of (finding, verdict, lines of evidence)."""
    coh = series_of(rows, True, planned)
    dry = {num(r, "Nr"): r for r in series_of(rows, False, planned)}
    zero = next((r for r in coh if num(r, "Nr") == 0), None)
    found = []

    maxima = extrema(coh, "Qflux_mix", +1.0, spread)
    found.append(extremum_finding("flow-rate maximum", maxima, "exceeds"))
    at = [c["row"] for c in maxima if c["status"] == "yes"]

    lub, dil = [], []
    for r in at:
        ref = dry.get(num(r, "Nr"))
        if ref is None:
            lub.append(("undecided", "no dry run at N_r = {:g}".format(num(r, "Nr"))))
        else:
            lub.append(pairwise(r, ref, "Qflux_mix", spread, "{} against the dry {}".format(label(r), label(ref))))
        if zero is None:
            dil.append(("undecided", "no N_r = 0 run"))
        else:
            dil.append(pairwise(r, zero, "h", spread, "h at {} against N_r = 0".format(label(r))))
    for name, items in (("lubrication at the maximum", lub), ("dilation at the maximum", dil)):
        if not items and overall(maxima) == "undecided":
            found.append((name, "undecided", ["the flow-rate maximum is undecided"]))
        elif not items:
            found.append((name, "no maximum", []))
        else:
            found.append((name, overall([dict(status=s) for s, _ in items]), [t for _, t in items]))

    found.append(extremum_finding("<phi> minimum", extrema(coh, "phi_mix", -1.0, spread), "undercuts"))
    return found


def step(a, b, key, spread=None):
    """(b - a) of one consecutive step of a series in combined errors; nan if an
    error is missing. Equal values with zero errors are no change."""
    diff = num(b, key) - num(a, key)
    se = math.hypot(error(a, key, spread), error(b, key, spread))
    if not math.isfinite(se):
        return float("nan")
    return diff / se if se > 0 else (0.0 if diff == 0 else math.copysign(float("inf"), diff))


def slope_change(series, key, spread=None):
    """(slope over the last interval - slope over the first) in combined errors,
    each slope per unit N_r with the errors of its two ends (amendment C)."""
    def slope(a, b):
        dn = num(b, "Nr") - num(a, "Nr")
        return ((num(b, key) - num(a, key)) / dn,
                math.hypot(error(a, key, spread), error(b, key, spread)) / dn)
    (s1, e1), (s2, e2) = slope(series[0], series[1]), slope(series[-2], series[-1])
    se = math.hypot(e1, e2)
    return (s2 - s1) / se if se > 0 else float("nan")


def monotonic(series, key, sign, spread=None):
    """Amendment C's "rises" (sign +1) or "falls" (-1) over a series of steady runs:
    no consecutive step goes the other way by more than LIMIT combined errors, and
    the last point is beyond the first by more than LIMIT. (status, evidence)."""
    if len(series) < 2:
        return "undecided", "{}: fewer than two steady N_r".format(key)
    zs = [sign * step(a, b, key, spread) for a, b in zip(series, series[1:])]
    end = sign * step(series[0], series[-1], key, spread)
    if any(math.isnan(z) for z in zs + [end]):
        status = "undecided"
    elif any(z < -LIMIT for z in zs) or not end > LIMIT:
        status = "no"
    else:
        status = "yes"
    return status, "{} {} from N_r = {:g} to {:g}: steps {} SE, end to end {}".format(
        key, "rises" if sign > 0 else "falls", num(series[0], "Nr"), num(series[-1], "Nr"),
        ", ".join(margin_text(z) for z in zs), margin_text(end))


def curvature(series, key, sign, what, spread=None):
    """sign -1: the slope over the last interval is below the first's by more than
    LIMIT (levels off); sign +1: above it (rises faster)."""
    if len(series) < 3:
        return "undecided", "{}: fewer than three steady N_r".format(key)
    z = sign * slope_change(series, key, spread)
    return ("yes" if z > LIMIT else "no" if math.isfinite(z) else "undecided"), \
        "{} {}: last slope against the first {} SE".format(key, what, margin_text(z))


# amendment C3: below this margin a trend of sigma, n_pl or n_ll (block errors only)
# would not survive a realization spread like B6b's
C3_MARGIN = 8.0


def _margins(text):
    """The margins that decide a trend in an evidence line: end to end, the
    change of slope, sigma below 1 (a step in the stated direction decides nothing)."""
    return re.findall(r"(?:end to end|against the first|below 1 by) ([+-]\d+\.\d+)", text)


def combined(name, parts):
    """A finding from its parts: no if a part is no, yes if all are yes."""
    statuses = [s for s, _ in parts]
    verdict = "no" if "no" in statuses else "yes" if all(s == "yes" for s in statuses) else "undecided"
    return name, verdict, [t for _, t in parts]


def trends(rows, spread=None, planned=None):
    """The study's other findings by amendment C (doc/validation.md): a list of
    (finding, verdict, lines of evidence). Trends use the steady runs only and
    name the others; the rms-velocity maximum uses the maximum rule."""
    coh_all, dry_all = series_of(rows, True, planned), series_of(rows, False, planned)
    coh, dry = [r for r in coh_all if steady(r)], [r for r in dry_all if steady(r)]
    left_out = lambda series: [label(r) for r in series if not steady(r)]
    found = []

    # the study's u of bulk, lubricant and mixture nearly coincide; here the light
    # lubricant rattles, so the bulk's and the mixture's are judged both
    flux_cands = extrema(coh_all, "Qflux_mix", +1.0, spread)
    flux_max = [c["row"] for c in flux_cands if c["status"] == "yes"]
    parts, anywhere = [], []
    for key in ("u_mix", "u_bulk"):
        u_max = extrema(coh_all, key, +1.0, spread)
        at = [c for c in u_max if c["row"] in flux_max]
        parts.append((overall(at) if at else "no", "; ".join(
            "{}: {}".format(key, describe(c, "exceeds" if c["status"] == "yes" else "is compared")) for c in at)))
        anywhere.append("{} maximum anywhere: {}".format(key, overall(u_max) if u_max else "undecided") + "".join(
            "; " + describe(c, "exceeds") for c in u_max if c["status"] == "yes"))
    if flux_max:
        found.append(combined("rms velocity maximum at the flow-rate maximum", parts))
    else:
        found.append(("rms velocity maximum at the flow-rate maximum",
                      "undecided" if overall(flux_cands) == "undecided" else "no maximum",
                      (["the flow-rate maximum is undecided"] if overall(flux_cands) == "undecided" else [])
                      + anywhere))

    lubricated = [r for r in coh if num(r, "Nr") > 0]
    below_one = ("undecided", "fewer than one steady lubricated N_r")
    if lubricated:
        top = max(lubricated, key=lambda r: num(r, "sigma"))
        z = (1.0 - num(top, "sigma")) / error(top, "sigma", spread) if error(top, "sigma", spread) > 0 else \
            float("nan")
        below_one = ("yes" if z > LIMIT else "no" if math.isfinite(z) else "undecided",
                     "largest sigma {:.3g} at {}: below 1 by {} SE".format(num(top, "sigma"), label(top),
                                                                       margin_text(z)))
    def c3(finding):
        """Amendment C3: sigma, n_pl and n_ll keep their block errors; a deciding
        margin of theirs below about 8 would not survive a spread like B6b's."""
        name, verdict, lines = finding
        small = [t for t in lines if any(abs(float(w)) < C3_MARGIN for w in _margins(t))]
        if verdict == "yes" and small:
            lines = lines + ["(C3: a margin below {:g} block errors, within a realization spread like "
                             "B6b's)".format(C3_MARGIN)]
        return name, verdict, lines

    def planned_all_run(finding, series):
        """A trend over a sweep with a planned N_r not run yet is undecided: that point is
        unknown, not a run that failed the steady test; the verdict so far is kept as evidence."""
        name, verdict, lines = finding
        gone = ["N_r = {:g}".format(num(r, "Nr")) for r in series if r.get("steady") == "missing"]
        if not gone:
            return finding
        return name, "undecided", lines + ["(so far {} over the N_r present; not run yet: {})".format(
            verdict, ", ".join(gone))]

    found.append(planned_all_run(c3(combined("sigma rises, levels off, stays below 1", [
        monotonic(coh, "sigma", +1.0, spread), curvature(coh, "sigma", -1.0, "levels off", spread), below_one])),
        coh_all))

    found.append(planned_all_run(combined("n_pp falls", [monotonic(coh, "n_pp", -1.0, spread)]), coh_all))
    found.append(planned_all_run(c3(combined("n_pl rises and levels off", [
        monotonic(coh, "n_pl", +1.0, spread), curvature(coh, "n_pl", -1.0, "levels off", spread)])), coh_all))
    found.append(planned_all_run(c3(combined("n_ll rises, faster at high N_r", [
        monotonic(coh, "n_ll", +1.0, spread), curvature(coh, "n_ll", +1.0, "rises faster", spread)])), coh_all))
    zp = combined("Z_p rises", [monotonic(coh, "Z_p", +1.0, spread)])
    if coh and math.isfinite(num(coh[-1], "S")):
        zp[2].append("Z_p at {}: {:.3g} of 4 S^2".format(label(coh[-1]), num(coh[-1], "Z_p") / (
            4 * num(coh[-1], "S") ** 2)))
    found.append(planned_all_run(zp, coh_all))

    found.append(planned_all_run(combined("without cohesion: flux, thickness and bulk velocity rise", [
        monotonic(dry, key, +1.0, spread) for key in ("Qflux_mix", "h", "dv_bulk")]), dry_all))
    for name, series in (("cohesive", coh_all), ("dry", dry_all)):
        if left_out(series):
            found.append(("(not steady, left out of the {} trends)".format(name), "-", left_out(series)))
    return found


def report(rows, spread=None, planned=None):
    """judge(rows, spread) as text: a line per finding, its evidence indented.
    planned: the sweep's N_r (series_of); a missing one is named."""
    used = ", ".join("{} {:g}".format(k, v) for k, v in sorted((spread or {}).items()) if v)
    lines = ["Findings by the sweep rules of doc/validation.md: margins in combined errors ({}), "
             "more than {:g} required\n(positive: above the other run for a maximum or lubrication, "
             "below it for a minimum):".format("block standard errors" if not used else
                                              "block standard errors and realization spreads of {} of each "
                                              "value, amendments B6b and C".format(used), LIMIT)]
    missing = ["{} N_r = {}".format(name, ", ".join("{:g}".format(num(r, "Nr")) for r in series_of(rows, c, planned)
                                                 if r.get("steady") == "missing"))
               for name, c in (("cohesive", True), ("dry", False))]
    missing = [m for m in missing if not m.endswith("= ")]
    if missing:
        lines.append("  not run or not finished: " + "; ".join(missing))
    for name, verdict, evidence in judge(rows, spread, planned):
        lines.append("  {}: {}".format(name, verdict))
        lines += ["      " + e for e in evidence]
    lines.append("The study's other findings by amendment C (trends over the steady runs, margins positive in "
                 "the stated direction;\na consecutive step the other way by more than {:g} fails):".format(LIMIT))
    for name, verdict, evidence in trends(rows, spread, planned):
        lines.append("  {}: {}".format(name, verdict))
        lines += ["      " + e for e in evidence]
    return "\n".join(lines)


def table(columns, spread=None):
    """One Markdown table of every finding's verdict in several sweeps:
    columns is a list of (heading, rows); the runs each sweep left out of its
    trends (not steady) are named in the last line."""
    judged = [(heading, judge(rows, spread) + trends(rows, spread)) for heading, rows in columns]
    names = [name for name, _, _ in judged[0][1] if not name.startswith("(")] if judged else []
    lines = ["| finding | " + " | ".join(h for h, _ in judged) + " |", "|---|" + "---|" * len(judged)]
    for name in names:
        lines.append("| {} | {} |".format(name, " | ".join(
            next(v for n, v, _ in found if n == name) for _, found in judged)))
    # N_r = 0 belongs to both series: named once
    left = [", ".join(dict.fromkeys(e for n, _, ev in found if n.startswith("(") for e in ev)) or "-"
            for _, found in judged]
    lines.append("| not steady (left out) | {} |".format(" | ".join(left)))
    return "\n".join(lines)


def main(argv):
    """findings.py [--spread NAME=R ...] HEADING=RESULTS.csv ...: the verdict table
    of several sweeps (each sweep.py --collect's results.csv)."""
    import csv
    spread, columns = {}, []
    k = 0
    while k < len(argv):
        if argv[k] == "--spread" and k + 1 < len(argv):
            name, _, value = argv[k + 1].partition("=")
            if name not in SPREAD_QUANTITIES:
                print("findings.py: --spread takes one of {}, got {}".format(", ".join(SPREAD_QUANTITIES), name))
                return 2
            spread[name] = float(value)
            k += 2
            continue
        heading, sep, path = argv[k].rpartition("=")
        if not sep:
            print(main.__doc__.strip())
            return 2
        with open(path, newline="") as f:
            columns.append((heading, list(csv.DictReader(f))))
        k += 1
    if not columns:
        print(main.__doc__.strip())
        return 2
    print(table(columns, spread))
    return 0


if __name__ == "__main__":
    import sys
    sys.exit(main(sys.argv[1:]))
