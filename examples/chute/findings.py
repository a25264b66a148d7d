"""The sweep's decision rules of doc/validation.md, applied to result rows
(sweep.py's, or its results.csv read back): a flow-rate maximum, lubrication
at the maximum, dilation at the maximum, a <phi> minimum. Each comparison is
a difference in combined standard errors; only runs with steady = yes take
part, and a run that is not steady breaks each comparison it is in. With a
realization spread {quantity: r} (amendment B6b), a run's error in that
quantity is sqrt(se^2 + (r x)^2) for its value x."""

import math

# "by more than 2 combined standard errors" (doc/validation.md, sweep rules)
LIMIT = 2.0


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
    are steady and it does not, ('broken', nan) if either is not steady."""
    if not (steady(a) and steady(b)):
        return "broken", float("nan")
    se = math.hypot(error(a, key, spread), error(b, key, spread))
    z = sign * (num(a, key) - num(b, key)) / se if se > 0 else float("nan")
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


def series_of(rows, cohesive):
    """The cohesive (or dry) series sorted by N_r; the run without lubricant
    belongs to both (cohesion acts only between bulk and lubricant)."""
    picked = {}
    for r in rows:
        nr = num(r, "Nr")
        if nr == 0 or int(num(r, "cohesion")) == int(cohesive):
            if nr not in picked or int(num(r, "cohesion")) == int(cohesive):
                picked[nr] = r
    return [picked[k] for k in sorted(picked)]


def judge(rows, spread=None):
    """The four findings: a list of (finding, verdict, lines of evidence)."""
    coh = series_of(rows, True)
    dry = {num(r, "Nr"): r for r in series_of(rows, False)}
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
        if not items:
            found.append((name, "no maximum", []))
        else:
            found.append((name, overall([dict(status=s) for s, _ in items]), [t for _, t in items]))

    found.append(extremum_finding("<phi> minimum", extrema(coh, "phi_mix", -1.0, spread), "undercuts"))
    return found


def report(rows, spread=None):
    """judge(rows, spread) as text: a line per finding, its evidence indented."""
    used = ", ".join("{} {:g}".format(k, v) for k, v in sorted((spread or {}).items()) if v)
    lines = ["Findings by the sweep rules of doc/validation.md: margins in combined errors ({}), "
             "more than {:g} required\n(positive: above the other run for a maximum or lubrication, "
             "below it for a minimum):".format("block standard errors" if not used else
                                              "block standard errors and realization spreads of {} of each "
                                              "value, amendment B6b".format(used), LIMIT)]
    for name, verdict, evidence in judge(rows, spread):
        lines.append("  {}: {}".format(name, verdict))
        lines += ["      " + e for e in evidence]
    return "\n".join(lines)
