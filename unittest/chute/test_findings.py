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
    return check.exit_status()


if __name__ == "__main__":
    sys.exit(main())
