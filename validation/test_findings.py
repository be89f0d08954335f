#!/usr/bin/env python3
"""findings.py's statistics against exact answers.

Points on an exact line give its slope with the seeds' interval unwidened (reduced chi^2 below
one) and the verdict "reproduced"; the same points bent off the line keep a slope but widen
its interval by the Birge ratio; Welch's difference from means and standard errors matches
SciPy's t test from the same statistics.

    /usr/bin/python3 validation/test_findings.py
"""

import csv
import math
import os
import sys
import tempfile

from scipy import stats

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import findings  # noqa: E402

ZETA = findings.ZETA


def write_summary(folder, points):
    with open(os.path.join(folder, "sweep_summary.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["mass_ratio", f"{ZETA}_mean", f"{ZETA}_sem", f"{ZETA}_ci95_low",
                    f"{ZETA}_ci95_high", f"{ZETA}_n", "target_met", "status", "point"])
        for k, (lam, mean, sem, n) in enumerate(points):
            h = stats.t.ppf(0.975, n - 1) * sem
            w.writerow([lam, mean, sem, mean - h, mean + h, n, "no", "finished", k])


def main():
    failures = []

    def check(ok, what):
        if not ok:
            failures.append(what)

    line = [(0.0, 0.015, 0.0001, 3)] + [(l, 0.02 + 0.1 * l, 0.002, 10)
                                        for l in (0.05, 0.1, 0.15, 0.2, 0.25, 0.3)]
    with tempfile.TemporaryDirectory() as tmp:
        write_summary(tmp, line)
        f5 = findings.fig5_slope(tmp)
        check(abs(f5["slope_per_unit_lambda"] - 0.1) < 1e-12, f"slope {f5['slope_per_unit_lambda']}")
        check(f5["birge_scale"] == 1.0, f"birge {f5['birge_scale']} on an exact line")
        # The WLS slope's standard error with equal weights: sem / sqrt(sum (x - mean x)^2).
        sxx = sum((l - 0.175) ** 2 for l in (0.05, 0.1, 0.15, 0.2, 0.25, 0.3))
        half = stats.t.ppf(0.975, 4) * 0.002 / math.sqrt(sxx)
        check(abs(f5["ci95_high"] - 0.1 - half) < 1e-12, f"interval {f5['ci95_high']} vs {half}")
        check(f5["verdict"] == findings.REPRODUCED, f"verdict {f5['verdict']}")
        check(f5["lightest_to_heaviest"]["significant"], "the rise from 5 % to 30 %")
    bent = [(l, m + (0.01 if k == 3 else 0.0), s, n) for k, (l, m, s, n) in enumerate(line)]
    with tempfile.TemporaryDirectory() as tmp:
        write_summary(tmp, bent)
        f5 = findings.fig5_slope(tmp)
        check(f5["birge_scale"] > 1.0 and f5["lack_of_fit_p"] < 0.05,
              f"a point 5 sem off the line: birge {f5['birge_scale']}")
        wide = f5["ci95_high"] - f5["ci95_low"]
        narrow = f5["noise_ci95_high"] - f5["noise_ci95_low"]
        check(abs(wide / narrow - math.sqrt(f5["birge_scale"])) < 1e-9, "Birge widening")
    a = {"mean": 0.093, "sem": 0.0024, "n": 12}
    b = {"mean": 0.085, "sem": 0.0048, "n": 12}
    d = findings.welch(a, b)
    sd = [x["sem"] * math.sqrt(x["n"]) for x in (a, b)]
    t, p = stats.ttest_ind_from_stats(a["mean"], sd[0], a["n"], b["mean"], sd[1], b["n"],
                                      equal_var=False)
    h = (d["ci95_high"] - d["ci95_low"]) / 2
    check(abs(d["difference"] / (h / stats.t.ppf(0.975, d["dof"])) - t) < 1e-9,
          f"Welch t {d} against SciPy's {t}")
    check(d["significant"] == (p < 0.05), f"significant {d['significant']} at p = {p}")
    print("\n".join(failures) if failures else "findings: every check passed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
