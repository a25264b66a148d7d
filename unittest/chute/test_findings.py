#!/usr/bin/python3
"""The sweep's decision rules (examples/chute/findings.py, doc/validation.md)
on hand-made rows whose margins are worked out below; no LAMMPS needed.

    test_findings.py
"""
import math
import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(ROOT, "examples", "chute"))
sys.path.insert(0, os.path.join(ROOT, "unittest"))
import findings  # noqa: E402
from checklist import Checklist  # noqa: E402


def row(nr, coh, q, q_err, h=4.0, h_err=0.05, phi=0.55, phi_err=0.005, steady="yes"):
    # strings, as results.csv gives them back
    return dict(Nr=str(nr), cohesion=str(coh), Qflux_mix=str(q), Qflux_mix_err=str(q_err), h=str(h),
                h_err=str(h_err), phi_mix=str(phi), phi_mix_err=str(phi_err), steady=steady)


def verdicts(rows):
    return {name: v for name, v, _ in findings.judge(rows)}


def changed(rows, index, **fields):
    """A copy of rows with one row's fields replaced (given as numbers or words)."""
    out = [dict(r) for r in rows]
    out[index].update({k: str(v) for k, v in fields.items()})
    return out


def main():
    check = Checklist()

    # a maximum at N_r = 100: (9 - 6)/hypot(0.2, 0.1) = 13.4 and (9 - 7)/hypot(0.2, 0.2) = 7.1;
    # N_r = 20 is below 100 and N_r = 300 below 100: neither is a maximum.
    # The dry N_r = 100 run: (9 - 7)/hypot(0.2, 0.2) = 7.1 (lubrication);
    # h 4.5 +- 0.05 against 4.0 +- 0.05: 7.1 (dilation);
    # phi 0.50 at N_r = 100 against 0.54 and 0.53 with 0.005 errors: 5.7 and 4.2 (a minimum)
    base = [row(0, 1, 5.0, 0.1, phi=0.55), row(20, 1, 6.0, 0.1, phi=0.54), row(100, 1, 9.0, 0.2, h=4.5, phi=0.50),
            row(300, 1, 7.0, 0.2, phi=0.53), row(600, 1, 4.0, 0.2, phi=0.56), row(100, 0, 7.0, 0.2)]
    found = findings.judge(base)
    v = {name: verdict for name, verdict, _ in found}
    check(v == {"flow-rate maximum": "yes", "lubrication at the maximum": "yes", "dilation at the maximum": "yes",
                "<phi> minimum": "yes"}, "a clear maximum, lubrication, dilation, phi minimum: all yes ({})".format(v))
    maxima = findings.extrema(findings.series_of(base, True), "Qflux_mix", +1.0)
    check([c["status"] for c in maxima] == ["no", "yes", "no"] and
          math.isclose(maxima[1]["z"][0], 3.0 / math.hypot(0.2, 0.1), rel_tol=1e-12) and
          math.isclose(maxima[1]["z"][1], 2.0 / math.hypot(0.2, 0.2), rel_tol=1e-12),
          "margins of N_r = 100 against 20 and 300: 13.4 and 7.1 ({})".format(maxima[1]["z"]))
    minima = findings.extrema(findings.series_of(base, True), "phi_mix", -1.0)
    check(math.isclose(minima[1]["z"][0], 0.04 / math.hypot(0.005, 0.005), rel_tol=1e-9) and
          [c["status"] for c in minima] == ["no", "yes", "no"],
          "a minimum counts phi below its neighbours as positive (5.7 at N_r = 100: {})".format(minima[1]["z"][0]))

    # "more than 2": at exactly 2 combined errors it is no. 1.25/hypot(0.375, 0.5) = 1.25/0.625 = 2 exactly
    edge = [row(0, 1, 5.0, 0.375), row(100, 1, 6.25, 0.5), row(300, 1, 5.0, 0.375)]
    check(verdicts(edge)["flow-rate maximum"] == "no", "2.0 combined errors exactly is not a maximum")
    edge[1]["Qflux_mix"] = "6.2501"
    check(verdicts(edge)["flow-rate maximum"] == "yes", "2.0002 combined errors is a maximum")

    # a neighbour that is not steady breaks its comparison: undecided; but a steady
    # neighbour above the candidate rules the maximum out all the same
    check(verdicts(changed(base, 3, steady="accelerating"))["flow-rate maximum"] == "undecided",
          "the maximum's neighbour accelerating: undecided")
    far = changed(base, 4, steady="accelerating")    # N_r = 600: 300 is still below its steady neighbour 100
    check([c["status"] for c in findings.extrema(findings.series_of(far, True), "Qflux_mix", +1.0)] ==
          ["no", "yes", "no"] and verdicts(far)["flow-rate maximum"] == "yes",
          "a steady neighbour above the candidate rules it out, whatever the other neighbour")
    check(verdicts(changed(base, 2, steady="unbalanced"))["flow-rate maximum"] == "undecided",
          "an unbalanced candidate gives no flow rate: undecided (amendment A4)")

    # lubrication needs the dry run at the maximum's N_r, steady
    nodry = base[:5]
    check(verdicts(nodry)["lubrication at the maximum"] == "undecided",
          "no dry run at the maximum's N_r: lubrication undecided")
    check(verdicts(changed(base, 5, steady="accelerating"))["lubrication at the maximum"] == "undecided", "the dry run accelerating: undecided")
    check(verdicts(changed(base, 5, Qflux_mix=8.8))["lubrication at the maximum"] == "no",
          "the dry run within 2 errors of the maximum (0.7 SE): no lubrication")
    # 0.1/hypot(0.05, 0.05) = 1.4
    check(verdicts(changed(base, 2, h=4.1))["dilation at the maximum"] == "no", "h within 2 errors of N_r = 0: no dilation")
    check(verdicts(changed(base, 2, Qflux_mix=6.5))["lubrication at the maximum"] == "no maximum", "without a maximum nothing to judge")

    # the run without lubricant belongs to both series, whichever cohesion it ran with
    shared = [row(0, 0, 5.0, 0.1)] + base[1:]
    s = findings.series_of(shared, True)
    check([float(r["Nr"]) for r in s] == [0, 20, 100, 300, 600] and verdicts(shared)["dilation at the maximum"]
          == "yes", "an N_r = 0 run without cohesion serves the cohesive series and dilation")
    check(verdicts(base[:2])["flow-rate maximum"] == "undecided", "two cohesive N_r: undecided")
    # amendment B6b, a realization spread of 0.1 of the flux: N_r = 100 against 300 is
    # 2/hypot(hypot(0.2, 0.9), hypot(0.2, 0.7)) = 1.70, no maximum; against 20 it is
    # 3/hypot(hypot(0.2, 0.9), hypot(0.1, 0.6)) = 2.72
    spread = {"Qflux_mix": 0.1}
    spread_max = findings.extrema(findings.series_of(base, True), "Qflux_mix", +1.0, spread)
    check(math.isclose(spread_max[1]["z"][1], 2.0 / math.hypot(math.hypot(0.2, 0.9), math.hypot(0.2, 0.7)),
                       rel_tol=1e-12) and math.isclose(spread_max[1]["z"][0], 3.0 / math.hypot(
                           math.hypot(0.2, 0.9), math.hypot(0.1, 0.6)), rel_tol=1e-12) and
          findings.judge(base, spread)[0][1] == "no",
          "a realization spread of 0.1 of the flux removes the maximum (margins {:.2f}, {:.2f})".format(
              *spread_max[1]["z"]))
    # h 4.5 against 4.0 with a spread of 0.01: 0.5/hypot(hypot(0.05, 0.045), hypot(0.05, 0.04)) = 5.4
    check({n: v for n, v, _ in findings.judge(base, {"h": 0.01})}["dilation at the maximum"] == "yes" and
          "realization spreads of h 0.01" in findings.report(base, {"h": 0.01}),
          "a spread applies to its own quantity only (h: dilation stays, the flux maximum too)")
    text = findings.report(base)
    check("flow-rate maximum: yes" in text and "N_r = 100 exceeds against N_r = 20 and N_r = 300: +13.4, +7.1 SE"
          in text, "the report names the margins")
    # the table of several sweeps: a column per sweep, a row per finding, the left-out runs last
    unsteady = changed(changed(base, 3, steady="unbalanced"), 0, steady="unbalanced")
    exact = [row(0, 1, 5.0, 0.375), row(100, 1, 6.25, 0.5), row(300, 1, 5.0, 0.375)]    # 2.0 exactly, above
    lines = findings.table([("A", base), ("B", exact), ("C", unsteady)]).splitlines()
    rows_of = {l.split(" | ")[0].lstrip("| "): [c.strip(" |") for c in l.split(" | ")[1:]] for l in lines[2:]}
    check(lines[0] == "| finding | A | B | C |" and rows_of["flow-rate maximum"] == ["yes", "no", "undecided"]
          and rows_of["lubrication at the maximum"] == ["yes", "no maximum", "undecided"],
          "table: the flux maximum yes / no (2.0 exactly) / undecided (N_r = 300 unbalanced) ({})".format(
              rows_of.get("flow-rate maximum")))
    check(rows_of["not steady (left out)"] == ["-", "-", "N_r = 0 (unbalanced), N_r = 300 (unbalanced)"]
          and len(lines) == 2 + 12,
          "table: 11 findings and the left-out runs, each named once ({})".format(rows_of.get("not steady (left out)")))
    # an undecided maximum leaves what is judged at the maximum undecided, not "no maximum"
    undecided = verdicts(changed(base, 3, steady="unbalanced"))
    check(undecided["flow-rate maximum"] == "undecided" and undecided["lubrication at the maximum"] == "undecided"
          and undecided["dilation at the maximum"] == "undecided",
          "N_r = 300 unbalanced: maximum, lubrication and dilation undecided ({})".format(undecided))
    rms = {n: v for n, v, _ in findings.trends(changed(base, 3, steady="unbalanced"))}
    check(rms["rms velocity maximum at the flow-rate maximum"] == "undecided",
          "and the rms-velocity maximum undecided ({})".format(rms["rms velocity maximum at the flow-rate maximum"]))
    # a planned N_r that has no row breaks the comparisons it would be in:
    # rising 5, 6, 7, 12 with N_r = 600 not finished is no maximum without the plan, undecided with it
    planned = {"cohesive": [0, 20, 100, 300, 600], "dry": [100, 300, 600]}
    rising = [row(0, 1, 5.0, 0.1), row(20, 1, 6.0, 0.1), row(100, 1, 7.0, 0.1), row(300, 1, 12.0, 0.2)]
    check(verdicts(rising)["flow-rate maximum"] == "no" and
          {n: v for n, v, _ in findings.judge(rising, None, planned)}["flow-rate maximum"] == "undecided",
          "N_r = 600 missing: an end of the series without the plan (no), undecided with it")
    # 9 at N_r = 100 with 300 missing: against 600 (4) it would be a maximum; with the plan, undecided
    gap = [row(0, 1, 5.0, 0.1), row(20, 1, 6.0, 0.1), row(100, 1, 9.0, 0.2), row(600, 1, 4.0, 0.2)]
    text = findings.report(gap, None, planned)
    check(verdicts(gap)["flow-rate maximum"] == "yes" and "flow-rate maximum: undecided" in text and
          "not run or not finished: cohesive N_r = 300; dry N_r = 100, 300, 600" in text,
          "N_r = 300 missing: its neighbours are not compared across it; the report names the missing runs")
    # a missing error decides nothing: undecided, not no
    nan_err = [row(0, 1, 5.0, 0.1), row(100, 1, 9.0, 0.2), row(300, 1, 7.0, float("nan"))]
    check(verdicts(nan_err)["flow-rate maximum"] == "undecided", "an error that is nan: undecided ({})".format(
        verdicts(nan_err)["flow-rate maximum"]))
    trend_checks(check)
    note_checks(check)
    legend_checks(check)
    return check.exit_status()


def legend_checks(check):
    """The steady-state plot has one curve per run: the run without lubricant, which a
    collect puts in both series (once as the dry series' start), is drawn once."""
    import plots
    n0 = dict(run="S10_Nr0_coh1", Nr=0.0, cohesion=1, steady="yes")
    rows = [dict(run="S10_Nr100_coh0", Nr=100.0, cohesion=0, steady="yes"), dict(n0, cohesion=0), n0,
            dict(run="S10_Nr100_coh1", Nr=100.0, cohesion=1, steady="unbalanced")]
    labels = [label for _, label in plots.steady_curves(rows)]
    check(labels == ["$N_r$ = 0, no lubricant (yes)", "$N_r$ = 100, with cohesion (unbalanced)",
                     "$N_r$ = 100, no cohesion (yes)"], "steady-state plot: one curve per run ({})".format(labels))


def note_checks(check):
    """The words for an `unbalanced` run follow the production test that fired (beyond 3 standard
    errors): a rising flux, or friction below tan(angle), is speeding up."""
    import sweep

    def way(t, m):
        return sweep.verdict_note(dict(steady="unbalanced", prod_trend_t=t, prod_mu_t=m)).split(" in production")[0]
    # the S = 10 sweep's N_r = 300: only the flux trend fired, and it falls
    check(way(-3.5, -0.8) == "slowing down", "a falling flux with friction within 3: slowing down ({})".format(
        way(-3.5, -0.8)))
    check(way(0.5, -3.7) == "still accelerating", "friction 3.7 below tan(angle): accelerating ({})".format(
        way(0.5, -3.7)))
    check(way(4.9, -3.7) == "still accelerating" and way(0.2, 3.5) == "slowing down",
          "both tests the same way: accelerating; friction above tan(angle): slowing down")
    check("disagree" in way(-4.0, -4.0), "a falling flux under a net downslope force: the note says they disagree")


def trow(nr, coh, steady="yes", **values):
    """A row for amendment C's trends: every quantity given as (value, error)."""
    r = dict(Nr=str(nr), cohesion=str(coh), S="10", steady=steady)
    for key, (value, err) in values.items():
        r[key], r[key + "_err"] = str(value), str(err)
    return r


def trend_verdicts(rows, spread=None):
    return {name: v for name, v, _ in findings.trends(rows, spread)}


def trend_checks(check):
    # the study's picture at S = 10, all steady: errors 0.01 on sigma, 1 on the counts
    def coh(nr, sigma, n_pp, n_pl, n_ll, z_p, **extra):
        return trow(nr, 1, sigma=(sigma, 0.01 if nr else 0.0), n_pp=(n_pp, 1.0), n_pl=(n_pl, 1.0),
                    n_ll=(n_ll, 1.0), Z_p=(z_p, 0.5), **extra)
    study = [coh(0, 0.0, 80, 0, 0, 2), coh(20, 0.2, 60, 400, 5, 60), coh(100, 0.5, 30, 1500, 20, 200),
             coh(300, 0.8, 10, 3000, 100, 330), coh(600, 0.9, 3, 3300, 2000, 380)]
    v = trend_verdicts(study)
    check(v["sigma rises, levels off, stays below 1"] == "yes" and v["n_pp falls"] == "yes" and
          v["n_pl rises and levels off"] == "yes" and v["n_ll rises, faster at high N_r"] == "yes" and
          v["Z_p rises"] == "yes", "the study's coverage and contact trends: all yes ({})".format(v))
    study_found = {n: lines for n, _, lines in findings.trends(study)}
    check(not any("C3" in l for lines in study_found.values() for l in lines),
          "no C3 note where every deciding margin is above 8 (steps of 3.5 decide nothing)")
    # n_pl with errors of 60: its levels-off margin (400/20 - 300/300)/hypot(60 sqrt 2/20,
    # 60 sqrt 2/300) = 4.5 decides yes, and is below C3's 8
    noisy = [dict(r, n_pl_err="60") for r in study]
    found = {n: (v, lines) for n, v, lines in findings.trends(noisy)}
    check(found["n_pl rises and levels off"][0] == "yes" and any("C3" in l for l in found["n_pl rises and levels off"][1])
          and not any("C3" in l for l in found["n_pp falls"][1]),
          "C3: n_pl's levels-off margin of 4.5 is flagged, n_pp's margins are not ({})".format(found["n_pl rises and levels off"][1]))
    # sigma's first slope 0.2/20 = 0.01 +- 0.01/20, its last 0.1/300 +- hypot(0.01, 0.01)/300:
    # (0.01 - 1/3000) / hypot(5e-4, 4.714e-5) = 19.25 combined errors of leveling off
    z = -findings.slope_change(findings.series_of(study, True), "sigma")
    check(math.isclose(z, (0.01 - 0.1 / 300) / math.hypot(0.01 / 20, math.hypot(0.01, 0.01) / 300), rel_tol=1e-12),
          "sigma levels off by 19.25 combined errors of the two slopes ({:.3f})".format(z))
    # a linear sigma does not level off; one that ends at 0.99 +- 0.01 is not below 1 by more than 2
    linear = [dict(r) for r in study]
    for r, s in zip(linear, (0.0, 0.02, 0.1, 0.3, 0.6)):
        r["sigma"] = str(s)
    check(trend_verdicts(linear)["sigma rises, levels off, stays below 1"] == "no", "sigma linear in N_r: no")
    check(trend_verdicts(changed(study, 4, sigma=0.99))["sigma rises, levels off, stays below 1"] == "no",
          "sigma 0.99 +- 0.01: not below 1 by more than 2")
    # a step the other way by exactly 2 combined errors is allowed, by a hair more it fails:
    # n_pp 30 +- 0.375 then 31.25 +- 0.5 is 1.25/0.625 = 2 exactly
    edge = changed(changed(study, 2, n_pp=30, n_pp_err=0.375), 3, n_pp=31.25, n_pp_err=0.5)
    check(trend_verdicts(edge)["n_pp falls"] == "yes", "n_pp rising by exactly 2 combined errors: still falls")
    check(trend_verdicts(changed(edge, 3, n_pp=31.2501))["n_pp falls"] == "no",
          "n_pp rising by 2.0002 combined errors: does not fall")
    # n_ll linear, or n_pl still accelerating, fail their curvature
    check(trend_verdicts(changed(study, 4, n_ll=200))["n_ll rises, faster at high N_r"] == "no" and
          trend_verdicts(changed(study, 4, n_pl=9000))["n_pl rises and levels off"] == "no",
          "n_ll that slows down and n_pl that speeds up fail")
    # a point that is not steady is left out of the trends and named: without the falling
    # step at N_r = 300, sigma rises again
    bad = changed(changed(study, 3, sigma=0.95), 3, steady="accelerating")
    found = findings.trends(bad)
    check(trend_verdicts(bad)["sigma rises, levels off, stays below 1"] == "yes" and
          any(n.startswith("(not steady") and e == ["N_r = 300 (accelerating)"] for n, _, e in found),
          "an accelerating point leaves the trends and is named")
    # a realization spread of 0.5 of n_pp (amendment C) makes 80 -> 3 still a fall, but 80 -> 60
    # is (80 - 60)/hypot(hypot(1, 40), hypot(1, 30)) = 0.40, and the end 77/hypot(40.0, 1.8) = 1.92 is no fall
    spread = {"n_pp": 0.5}
    short = study[:2] + [changed(study, 4, n_pp=3)[4]]
    check(trend_verdicts(short, spread)["n_pp falls"] == "no" and trend_verdicts(short)["n_pp falls"] == "yes",
          "the spread of n_pp turns a fall of 77 counts into no fall")
    # a spread enters the slopes too: with 0.4 of n_pl the first slope is 20 +- hypot(1, 160)/20 = 8.0,
    # the last 1 +- hypot(1200, 1320)/300 = 5.95, so it levels off by 19/9.97 = 1.91 only; the rise
    # itself still passes (end to end 3300/1320 = 2.5)
    check(trend_verdicts(study, {"n_pl": 0.4})["n_pl rises and levels off"] == "no",
          "a spread of 0.4 of n_pl leaves its leveling off within 2 combined errors")
    # Z_p's share of 4 S^2 is reported: 380 / 400
    zp = next(e for n, _, e in found if n == "Z_p rises")
    check(any("0.95 of 4 S^2" in line for line in zp), "Z_p against 4 S^2 ({})".format(zp))

    # the rms velocity maximum: at the flux maximum (N_r = 100) for both u, or not
    def flow(nr, coh, q, u_mix, u_bulk, steady="yes"):
        return trow(nr, coh, steady, Qflux_mix=(q, 0.1), u_mix=(u_mix, 0.01), u_bulk=(u_bulk, 0.01))
    peak = [flow(0, 1, 5, 0.3, 0.3), flow(20, 1, 6, 0.35, 0.33), flow(100, 1, 9, 0.5, 0.45), flow(300, 1, 7, 0.4, 0.4)]
    check(trend_verdicts(peak)["rms velocity maximum at the flow-rate maximum"] == "yes",
          "u_mix and u_bulk peak with the flux: yes")
    off = changed(peak, 1, u_bulk=0.6)    # u_bulk's maximum moves to N_r = 20
    check(trend_verdicts(off)["rms velocity maximum at the flow-rate maximum"] == "no",
          "u_bulk peaking at another N_r: no")
    flat = changed(peak, 2, Qflux_mix=6.05)
    found = findings.trends(flat)
    check(trend_verdicts(flat)["rms velocity maximum at the flow-rate maximum"] == "no maximum" and
          any("u_mix maximum anywhere: yes" in line for n, _, e in found for line in e),
          "without a flux maximum: no maximum, and u's own maximum is reported")

    # without cohesion: flux, h and bulk velocity all rise over N_r = 0 and the dry runs
    def dry(nr, q, h, dv, coh=0):
        return trow(nr, coh, Qflux_mix=(q, 0.1), h=(h, 0.02), dv_bulk=(dv, 0.01))
    dries = [dry(0, 5, 3.6, 0.6, coh=1), dry(100, 6, 3.7, 0.7), dry(300, 8, 4.0, 0.9), dry(600, 12, 4.6, 1.2)]
    name = "without cohesion: flux, thickness and bulk velocity rise"
    check(trend_verdicts(dries)[name] == "yes" and trend_verdicts(changed(dries, 2, h=3.5))[name] == "no",
          "the dry series rises; a thinner layer at N_r = 300 (-10 SE) breaks it")
    check(trend_verdicts(dries[:1])[name] == "undecided", "only N_r = 0: undecided")
    # a planned N_r not run yet leaves every trend over its series undecided, with the verdict so far
    def with_plan(rows, cohesive, dry_nr):
        return {n: (v, lines) for n, v, lines in findings.trends(rows, None, {"cohesive": cohesive, "dry": dry_nr})}
    part = dict(with_plan(study, [0, 20, 100, 300, 600, 1000], []), **{name: with_plan(dries, [], [100, 300, 600, 1000])[name]})
    check(all(part[n][0] == "undecided" and any("so far yes" in l and "N_r = 1000" in l for l in part[n][1])
              for n in ("sigma rises, levels off, stays below 1", "n_pp falls", "Z_p rises", name)),
          "a planned N_r = 1000 not run: the trends are undecided, 'so far yes' kept ({})".format(
              {n: v for n, (v, _) in part.items()}))
    complete = dict(with_plan(study, [0, 20, 100, 300, 600], []), **{name: with_plan(dries, [], [100, 300, 600])[name]})
    check(complete["sigma rises, levels off, stays below 1"][0] == "yes" and complete[name][0] == "yes",
          "every planned N_r run: the trends are judged")



if __name__ == "__main__":
    sys.exit(main())
