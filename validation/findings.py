#!/usr/bin/env python3
"""The study's three findings, each from precision-driven seed ensembles, with its interval.

Runs (or, with --reuse, reads) the sweeps configs/sweeps/findings_fig5.toml, findings_fig4.toml
and findings_fig6.toml, then states:

  fig5  the slope of zeta_eq against lambda over the points with particles (lambda > 0): a
        weighted least-squares line through the points' means (weights 1 / sem^2), its
        interval from Student t with (points - 2) degrees of freedom and the covariance
        scaled by the reduced chi^2 when the points scatter about the line more than their
        standard errors say (Birge), so a curve that is not a line widens the interval
        rather than hiding in it. The study: zeta_eq grows with lambda. Reproduced when the
        interval lies above zero, not reproduced when it lies at or below zero, else not
        resolved at this precision.
  fig4  the cylinder's mean zeta_eq minus the box's, with its 95 % interval (pdamp sweep
        --compare: Welch, or paired where seeds share a settled bed), relative to the box.
  fig6  copper's minus steel's, relative to steel.
        The study found little difference in both. Reproduced when the relative difference's
        interval lies within +-margin (an equivalence test; default 15 %), not reproduced
        when it lies wholly outside it, else not resolved at this precision; whether the
        difference is significant (its interval excludes zero) is stated beside.

Writes findings.md, findings.json and one figure per finding with 95 % error bars in --out.

    /usr/bin/python3 validation/findings.py --pdamp build/ci/bin/pdamp --configs configs \
        --out results/findings --jobs 2
"""

import argparse
import csv
import json
import math
import os
import subprocess
import sys

import numpy as np
from scipy import stats

from timed_run import timed_run

ZETA = "equivalent_damping_ratio"
SWEEPS = {"fig5": "findings_fig5.toml", "fig4": "findings_fig4.toml", "fig6": "findings_fig6.toml"}
REPRODUCED, NOT_REPRODUCED, NOT_RESOLVED = ("reproduced", "not reproduced",
                                            "not resolved at this precision")


def run_sweep(args, name):
    """The sweep of one finding, resumed where a previous run left it; its wall and CPU time."""
    out = os.path.join(args.out, name)
    command = [args.pdamp, "sweep", os.path.join(args.configs, "sweeps", SWEEPS[name]),
               "--jobs", str(args.jobs), "--out", out, "--quiet"]
    if os.path.exists(os.path.join(out, "sweep.csv")):
        command.append("--resume")
    for setting in args.set or []:
        command += ["--set", setting]
    timing = {"wall_s": 0.0, "cpu_s": 0.0} if args.reuse else timed_run(command)
    return out, dict(timing, command=" ".join(command))


def summary_rows(folder):
    with open(os.path.join(folder, "sweep_summary.csv")) as f:
        rows = list(csv.DictReader(f))
    for row in rows:
        if row["status"] != "finished":
            sys.exit(f"{folder}: point {row['point']} is {row['status']}; run the sweep to its end")
    return rows


def number(row, key):
    return float(row[key]) if row.get(key, "") != "" else float("nan")


def ensemble(row):
    """A sweep_summary.csv row's zeta_eq: mean, sem, interval, size, target met."""
    return {"lambda": number(row, "mass_ratio"), "mean": number(row, f"{ZETA}_mean"),
            "sem": number(row, f"{ZETA}_sem"), "ci95_low": number(row, f"{ZETA}_ci95_low"),
            "ci95_high": number(row, f"{ZETA}_ci95_high"), "n": int(row[f"{ZETA}_n"] or 0),
            "target_met": row.get("target_met", "")}


def fig5_slope(folder):
    points = [ensemble(r) for r in summary_rows(folder)]
    fitted = [p for p in points if p["lambda"] > 0 and p["n"] >= 2 and p["sem"] > 0]
    x = np.array([p["lambda"] for p in fitted])
    y = np.array([p["mean"] for p in fitted])
    w = 1.0 / np.array([p["sem"] for p in fitted]) ** 2
    X = np.column_stack([np.ones_like(x), x])
    cov = np.linalg.inv(X.T @ (w[:, None] * X))
    coef = cov @ X.T @ (w * y)
    dof = len(x) - 2
    chi2 = float(((y - X @ coef) ** 2 * w).sum())
    birge = max(1.0, chi2 / dof) if dof > 0 else float("nan")
    t = stats.t.ppf(0.975, dof) if dof > 0 else float("nan")
    noise_half = t * math.sqrt(cov[1, 1])
    cov = cov * birge
    half = t * math.sqrt(cov[1, 1])
    slope = float(coef[1])
    low, high = slope - half, slope + half
    verdict = REPRODUCED if low > 0 else NOT_REPRODUCED if high <= 0 else NOT_RESOLVED
    steps = [dict(welch(b, a), between=[a["lambda"], b["lambda"]])
             for a, b in zip(fitted, fitted[1:])]
    return {"points": points, "slope_per_unit_lambda": slope, "ci95_low": low, "ci95_high": high,
            "noise_ci95_low": slope - noise_half, "noise_ci95_high": slope + noise_half,
            "intercept": float(coef[0]), "cov": cov.tolist(), "dof": dof,
            "reduced_chi2": chi2 / dof if dof > 0 else None,
            "lack_of_fit_p": float(stats.chi2.sf(chi2, dof)) if dof > 0 else None,
            "birge_scale": birge, "lightest_to_heaviest": welch(fitted[-1], fitted[0]),
            "steps": steps, "verdict": verdict}


def welch(a, b):
    """Ensemble a's mean minus b's, from their means and standard errors: Welch's 95 %
    interval with the Welch-Satterthwaite degrees of freedom."""
    va, vb = a["sem"] ** 2, b["sem"] ** 2
    dof = (va + vb) ** 2 / (va ** 2 / (a["n"] - 1) + vb ** 2 / (b["n"] - 1))
    d, h = a["mean"] - b["mean"], stats.t.ppf(0.975, dof) * math.sqrt(va + vb)
    return {"difference": d, "ci95_low": d - h, "ci95_high": d + h, "dof": dof,
            "significant": bool(abs(d) > h)}


def difference(pdamp, sweep_file, folder, a, b, margin, settings):
    """Point a minus point b over their seeds, from pdamp's own comparison."""
    command = [pdamp, "sweep", sweep_file, "--out", folder, "--compare", str(a), str(b)]
    for setting in settings:
        command += ["--set", setting]
    subprocess.run(command, check=True, stdout=subprocess.DEVNULL)
    with open(os.path.join(folder, f"compare-points-{a}-{b}.json")) as f:
        compared = json.load(f)
    d = compared[ZETA]
    rows = summary_rows(folder)
    lo, hi = d["relative_ci95_low"], d["relative_ci95_high"]
    if lo is None or hi is None:
        verdict = NOT_RESOLVED
    elif -margin <= lo and hi <= margin:
        verdict = REPRODUCED
    elif hi < -margin or lo > margin:
        verdict = NOT_REPRODUCED
    else:
        verdict = NOT_RESOLVED
    return {"a": point_label(compared["point_a"]), "b": point_label(compared["point_b"]),
            "zeta": d, "margin": margin, "verdict": verdict,
            "ensembles": [dict(ensemble(rows[compared[k]["index"]]),
                               label=point_label(compared[k])) for k in ("point_a", "point_b")]}


def point_label(point):
    values = [os.path.splitext(os.path.basename(str(v)))[0] if k == "base" else str(v)
              for k, v in point.items() if k != "index"]
    return ", ".join(values)


def fmt_p(p):
    return "n/a" if p is None else f"{p:.3g}"


def pct(v):
    return "n/a" if v is None or (isinstance(v, float) and math.isnan(v)) else f"{100 * v:+.1f} %"


def plot_fig5(f5, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(5.5, 4))
    lam = np.array([p["lambda"] for p in f5["points"]])
    mean = np.array([p["mean"] for p in f5["points"]])
    err = np.array([[p["mean"] - p["ci95_low"], p["ci95_high"] - p["mean"]]
                    for p in f5["points"]]).T
    ax.errorbar(100 * lam, 100 * mean, yerr=100 * np.nan_to_num(err), fmt="o", capsize=3,
                label="mean over seeds, 95 % CI")
    grid = np.linspace(min(l for l in lam if l > 0), lam.max(), 50)
    cov = np.array(f5["cov"])
    line = f5["intercept"] + f5["slope_per_unit_lambda"] * grid
    band = stats.t.ppf(0.975, f5["dof"]) * np.sqrt(cov[0, 0] + 2 * grid * cov[0, 1] +
                                                     grid ** 2 * cov[1, 1])
    ax.plot(100 * grid, 100 * line, "k-", lw=1, label="weighted fit, lambda > 0")
    ax.fill_between(100 * grid, 100 * (line - band), 100 * (line + band), color="k", alpha=0.12,
                    label="fit's 95 % band")
    ax.set_xlabel("mass ratio lambda (%)")
    ax.set_ylabel("zeta_eq (%)")
    ax.set_title(f"Fig. 5: slope {f5['slope_per_unit_lambda']:.3f} "
                 f"[{f5['ci95_low']:.3f}, {f5['ci95_high']:.3f}] per unit lambda", fontsize=9)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def plot_difference(title, d, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (left, right) = plt.subplots(1, 2, figsize=(7, 3.6),
                                      gridspec_kw={"width_ratios": [2, 1]})
    for k, e in enumerate(d["ensembles"]):
        left.errorbar([k], [100 * e["mean"]], yerr=[[100 * (e["mean"] - e["ci95_low"])],
                                                    [100 * (e["ci95_high"] - e["mean"])]],
                      fmt="o", capsize=4)
    left.set_xticks([0, 1], [f"{e['label']}\n(n = {e['n']})" for e in d["ensembles"]])
    left.set_xlim(-0.5, 1.5)
    left.set_ylabel("zeta_eq (%), mean and 95 % CI")
    z = d["zeta"]
    right.errorbar([0], [100 * z["relative"]], yerr=[[100 * (z["relative"] -
                                                             z["relative_ci95_low"])],
                                                     [100 * (z["relative_ci95_high"] -
                                                             z["relative"])]],
                   fmt="s", capsize=4, color="C3")
    right.axhline(0, color="grey", lw=0.8)
    for m in (-d["margin"], d["margin"]):
        right.axhline(100 * m, color="grey", lw=0.8, ls="--",
                      label="equivalence margin" if m > 0 else None)
    right.legend(fontsize=7, loc="lower right")
    right.set_xticks([0], [f"{d['a']}\nminus {d['b']}"])
    right.set_ylabel(f"difference over {d['b']} (%)")
    fig.suptitle(f"{title}: {d['verdict']}", fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def ensemble_table(what, ensembles):
    """One row per ensemble: its label, size, mean zeta_eq and interval, whether it met the
    precision target."""
    lines = [f"| {what} | n | zeta_eq mean | 95 % interval | target met |",
             "| --- | --- | --- | --- | --- |"]
    for e in ensembles:
        lines.append(f"| {e['label']} | {e['n']} | {100 * e['mean']:.2f} % | "
                     f"[{100 * e['ci95_low']:.2f}, {100 * e['ci95_high']:.2f}] % | "
                     f"{e['target_met']} |")
    return lines


def write_report(args, results, timings, path):
    f5, f4, f6 = results["fig5"], results["fig4"], results["fig6"]
    lines = ["# The study's findings, with their uncertainty", "",
             "Each point of each finding is a precision-driven seed ensemble (configs/sweeps/"
             "findings_*.toml): seeds are added until the 95 % interval of its mean zeta_eq is "
             "within the target, or the most seeds are reached; `target met` says which.", ""]
    if args.set:
        lines += ["Run with " + ", ".join(f"`--set {s}`" for s in args.set) + ".", ""]
    lines += ["| finding | the study | pdamp, with 95 % interval | verdict |",
              "| --- | --- | --- | --- |",
              f"| Fig. 5, zeta_eq against lambda | grows with lambda | slope "
              f"{f5['slope_per_unit_lambda']:+.3f} [{f5['ci95_low']:+.3f}, {f5['ci95_high']:+.3f}]"
              f" per unit lambda (lambda > 0)"
              + (f"; the points are not on a line (lack of fit p = {fmt_p(f5['lack_of_fit_p'])}),"
                 f" so more seeds would not narrow it much" if (f5["lack_of_fit_p"] or 1) < 0.05
                 else "") + f" | **{f5['verdict']}** |"]
    for name, title, d in (("fig4", "Fig. 4, cylinder against box", f4),
                           ("fig6", "Fig. 6, copper against steel", f6)):
        z = d["zeta"]
        lines.append(f"| {title} | little difference | {pct(z['relative'])} "
                     f"[{pct(z['relative_ci95_low'])}, {pct(z['relative_ci95_high'])}] "
                     f"({z['method']}, {'significant' if z['significant'] else 'not significant'}"
                     f", p = {fmt_p(z['p_value'])}) | **{d['verdict']}** (margin "
                     f"+-{100 * d['margin']:.0f} %) |")
    lines += ["", "## Fig. 5: damping against the mass ratio", ""]
    lines += ensemble_table("lambda", [dict(p, label=f"{100 * p['lambda']:.1f} %")
                                       for p in f5["points"]])
    rise = f5["lightest_to_heaviest"]
    falls = [s for s in f5["steps"] if s["significant"] and s["difference"] < 0]
    lines += ["", f"Weighted line through the {len([p for p in f5['points'] if p['lambda'] > 0])}"
              f" points with particles: slope {f5['slope_per_unit_lambda']:+.3f} per unit "
              f"lambda; [{f5['noise_ci95_low']:+.3f}, {f5['noise_ci95_high']:+.3f}] from the "
              f"seeds' scatter alone, [{f5['ci95_low']:+.3f}, {f5['ci95_high']:+.3f}] with the "
              f"points' scatter about the line counted (reduced chi^2 = "
              f"{f5['reduced_chi2']:.2f}, lack of fit p = {fmt_p(f5['lack_of_fit_p'])}): the "
              f"verdict takes the second. From the lightest bed with particles to the heaviest, "
              f"zeta_eq rises by {100 * rise['difference']:+.2f} points "
              f"[{100 * rise['ci95_low']:+.2f}, {100 * rise['ci95_high']:+.2f}] (Welch). "
              + (f"Falls between neighbouring points that are significant: "
                 + ", ".join(f"{100 * s['between'][0]:.0f} % to {100 * s['between'][1]:.0f} % "
                             f"({100 * s['difference']:+.2f} points)" for s in falls)
                 if falls else "No fall between neighbouring points is significant.")
              + " ![fig5](findings_fig5.png)", ""]
    for name, title, d in (("fig4", "Fig. 4: box against cylinder", f4),
                           ("fig6", "Fig. 6: steel against copper", f6)):
        z = d["zeta"]
        lines += [f"## {title}", ""] + ensemble_table("ensemble", d["ensembles"])
        lines += ["", f"{d['a']} minus {d['b']}: {100 * z['difference']:+.2f} points "
                  f"[{100 * z['ci95_low']:+.2f}, {100 * z['ci95_high']:+.2f}], "
                  f"{pct(z['relative'])} of {d['b']} [{pct(z['relative_ci95_low'])}, "
                  f"{pct(z['relative_ci95_high'])}]; {z['method']}, {z['dof']:.1f} degrees of "
                  f"freedom. ![{name}](findings_{name}.png)", ""]
    lines += ["## How it was made", ""]
    for name, t in timings.items():
        lines.append(f"- {name}: `{t['command']}`" + ("" if args.reuse else
                     f", {t['wall_s']:.0f} s wall, {t['cpu_s']:.0f} s CPU"))
    lines.append(f"- load average at the end: {' '.join(f'{v:.1f}' for v in os.getloadavg())}")
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--pdamp", required=True)
    parser.add_argument("--configs", required=True, help="the configs folder (its sweeps/)")
    parser.add_argument("--out", required=True)
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--margin", type=float, default=0.15,
                        help="equivalence margin of 'little difference', relative (0.15)")
    parser.add_argument("--set", action="append", help="KEY=VALUE for every case (repeatable)")
    parser.add_argument("--reuse", action="store_true", help="read the sweeps already run")
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)
    timings, folders = {}, {}
    for name in SWEEPS:
        folders[name], timings[name] = run_sweep(args, name)

    def compared(name):
        sweep_file = os.path.join(args.configs, "sweeps", SWEEPS[name])
        return difference(args.pdamp, sweep_file, folders[name], 1, 0, args.margin, args.set or [])

    results = {"fig5": fig5_slope(folders["fig5"]), "fig4": compared("fig4"),
               "fig6": compared("fig6")}
    plot_fig5(results["fig5"], os.path.join(args.out, "findings_fig5.png"))
    plot_difference("Fig. 4, cylinder against box", results["fig4"],
                    os.path.join(args.out, "findings_fig4.png"))
    plot_difference("Fig. 6, copper against steel", results["fig6"],
                    os.path.join(args.out, "findings_fig6.png"))
    write_report(args, results, timings, os.path.join(args.out, "findings.md"))
    tmp = os.path.join(args.out, "findings.json.tmp")
    with open(tmp, "w") as f:
        json.dump({"findings": results, "timings": timings, "settings": args.set or []}, f,
                  indent=1)
    os.replace(tmp, os.path.join(args.out, "findings.json"))
    print(open(os.path.join(args.out, "findings.md")).read())


if __name__ == "__main__":
    main()
