#!/usr/bin/env python3
"""The surrogate model (`--model surrogate`) against the coupled DEM (the modal plate with its
particles), on fig8b and the fig5 lambda sweep; writes surrogate.md, surrogate.json and
figures in OUT.

    /usr/bin/python3 validation/surrogate_study.py --pdamp build/ci/bin/pdamp --out OUT
        [--seeds 5] [--jobs 2] [--cases fig8b,fig5_lambda_05,...] [--shake KEY=VALUE ...]
        [--reuse]

Per case: the DEM ensemble (seeds 1..N, `pdamp run`) and one surrogate run, whose table
`pdamp run --model surrogate` builds with the shaker (its [shake] keys set by --shake) or reads
from the cache. The criteria: zeta_eq within 15 % of the DEM ensemble's mean (judged for
lambda >= 10 %), the first peak within 3 %, and zeta against amplitude inside the ensemble's
95 % band (a new member's prediction interval, mean +- t sd sqrt(1 + 1/n) of the seeds' zeta(A)
interpolated in log A) over most of the amplitudes the ensemble shares. --reuse only reads the
runs already made. Also draws, per case, the container's Gamma along the decay (w^2 times the
half-cycle amplitude of its displacement over g) for the DEM and the surrogate: where the bed is
thrown.
"""

import argparse
import concurrent.futures
import csv
import json
import math
import os
import subprocess
import sys
import time

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from intervals import ci95_half_width, mean_sd, t95  # noqa: E402

CASES = ["fig8b", "fig5_lambda_05", "fig5_lambda_10", "fig5_lambda_15", "fig5_lambda_20",
         "fig5_lambda_25", "fig5_lambda_30"]


def run(pdamp, config, out, extra, reuse):
    if reuse or os.path.exists(os.path.join(out, "summary.json")):
        return out
    cmd = ["nice", "-n", "10", pdamp, "run", config, "--out", out, "--quiet", "--force"] + extra
    with open(out + ".log", "w") as log:
        subprocess.run(cmd, stdout=log, stderr=subprocess.STDOUT, check=False)
    return out


def summary(folder):
    with open(os.path.join(folder, "summary.json")) as f:
        return json.load(f)


def series(folder, *columns):
    with open(os.path.join(folder, "timeseries.csv")) as f:
        rows = list(csv.DictReader(f))
    return [[float(r[c]) for r in rows] for c in columns]


def zeta_of_amplitude(folder):
    with open(os.path.join(folder, "damping_vs_amplitude.csv")) as f:
        rows = [(float(r["amplitude_m"]), float(r["damping_ratio"])) for r in csv.DictReader(f)]
    return sorted(rows)


def interpolate(points, a):
    """zeta at amplitude a, linear in log A; None outside the points' range."""
    if not points or a < points[0][0] or a > points[-1][0]:
        return None
    for (a0, z0), (a1, z1) in zip(points, points[1:]):
        if a0 <= a <= a1:
            w = 0.0 if a1 == a0 else math.log(a / a0) / math.log(a1 / a0)
            return z0 + w * (z1 - z0)
    return points[-1][1]


def mean_ci(values):
    """(mean, standard deviation, half-width of the mean's 95 % interval) of the seeds."""
    m, sd, n = mean_sd(values)
    return m, sd, ci95_half_width(sd, n)


def amplitude_band(dem_folders, surrogate_folder):
    """The ensemble's zeta(A) band on a log grid of the amplitudes all seeds share, the
    surrogate's zeta there, and the share of grid points inside the band."""
    curves = [zeta_of_amplitude(f) for f in dem_folders]
    curves = [c for c in curves if c]
    if len(curves) < 2:
        return None
    lo = max(c[0][0] for c in curves)
    hi = min(c[-1][0] for c in curves)
    own = zeta_of_amplitude(surrogate_folder)
    grid = [lo * (hi / lo) ** (k / 39) for k in range(40)] if hi > lo else []
    band = []
    for a in grid:
        zs = [interpolate(c, a) for c in curves]
        zs = [z for z in zs if z is not None]
        m, sd, _ = mean_ci(zs)
        half = t95(len(zs) - 1) * sd * math.sqrt(1 + 1 / len(zs))
        band.append((a, m, m - half, m + half, interpolate(own, a)))
    judged = [b for b in band if b[4] is not None]
    inside = sum(1 for b in judged if b[2] <= b[4] <= b[3])
    return {"band": band, "inside_share": inside / len(judged) if judged else math.nan,
            "judged_points": len(judged)}


def half_cycle_gamma(t, x, f_hz):
    """Gamma = w^2 max|x| / g per half cycle of x (zero crossings), at the half cycle's middle."""
    w2 = (2 * math.pi * f_hz) ** 2
    out, start, peak = [], 0, 0.0
    for k in range(1, len(x)):
        peak = max(peak, abs(x[k]))
        if x[k - 1] * x[k] < 0:
            out.append((0.5 * (t[start] + t[k]), w2 * peak / 9.80665))
            start, peak = k, 0.0
    return out


def study_case(args, name):
    config = os.path.join(args.configs, name + ".toml")
    runs = os.path.join(args.out, "runs")
    dem = [os.path.join(runs, f"{name}-dem-seed{s}") for s in range(1, args.seeds + 1)]
    surrogate = os.path.join(runs, f"{name}-surrogate")
    extra = [a for kv in args.shake for a in ("--set", kv)]
    with concurrent.futures.ThreadPoolExecutor(args.jobs) as pool:
        jobs = [pool.submit(run, args.pdamp, config, d, ["--set", f"particles.seed={s}"],
                            args.reuse) for s, d in enumerate(dem, 1)]
        jobs.append(pool.submit(run, args.pdamp, config, surrogate,
                                ["--model", "surrogate"] + extra, args.reuse))
        for j in jobs:
            j.result()
    dem = [d for d in dem if os.path.exists(os.path.join(d, "summary.json"))
           and summary(d)["status"] == "completed"]
    s = summary(surrogate)
    zetas = [summary(d)["equivalent_damping_ratio"] for d in dem]
    peaks = [abs(summary(d)["first_peak_m"]) for d in dem]
    z_mean, z_sd, z_half = mean_ci(zetas)
    p_mean, p_sd, p_half = mean_ci(peaks)
    sz, sp = s["equivalent_damping_ratio"], abs(s["first_peak_m"])
    band = amplitude_band(dem, surrogate)
    info = s.get("surrogate", {})
    return {
        "case": name, "mass_ratio": s["mass_ratio"], "particle_count": s["particle_count"],
        "seeds": len(dem), "dem_zeta_mean": z_mean, "dem_zeta_sd": z_sd, "dem_zeta_ci": z_half,
        "surrogate_zeta": sz, "zeta_rel_diff": sz / z_mean - 1,
        "dem_peak_mean_m": p_mean, "dem_peak_ci_m": p_half, "surrogate_peak_m": sp,
        "peak_rel_diff": sp / p_mean - 1,
        "amplitude_inside_share": band["inside_share"] if band else math.nan,
        "amplitude_band": band["band"] if band else [],
        "surrogate_impact_s": s["phase_times_s"].get("impact"),
        "dem_impact_s": [summary(d)["phase_times_s"].get("impact") for d in dem],
        "table_build_s": info.get("table_build_s"), "largest_gamma": info.get("largest_gamma"),
        "share_beyond_table": info.get("share_beyond_table"),
        "share_frequency_clamped": info.get("share_frequency_clamped"),
        "warnings": s.get("warnings", []), "dem_folders": dem, "surrogate_folder": surrogate,
        "f1_hz": s["f1_hz"],
    }


def draw_case(result, figures):
    name = result["case"]
    fig, axes = plt.subplots(1, 3, figsize=(16, 4.3))
    ax = axes[0]
    for k, d in enumerate(result["dem_folders"]):
        t, w = series(d, "t_s", "w_center_m")
        ax.plot(t, [1e3 * v for v in w], color="0.6", lw=0.6, label="DEM seeds" if k == 0 else None)
    t, w = series(result["surrogate_folder"], "t_s", "w_center_m")
    ax.plot(t, [1e3 * v for v in w], color="C3", lw=0.9, label="surrogate")
    ax.set_xlim(0, 0.1)
    ax.set_xlabel("t (s)")
    ax.set_ylabel("centre displacement (mm)")
    ax.set_title(f"{name}: the first 0.1 s")
    ax.legend()
    ax = axes[1]
    band = result["amplitude_band"]
    if band:
        a = [1e3 * b[0] for b in band]
        ax.fill_between(a, [100 * b[2] for b in band], [100 * b[3] for b in band], color="0.85",
                        label="DEM 95 % band")
        ax.plot(a, [100 * b[1] for b in band], color="0.4", label="DEM mean")
    own = zeta_of_amplitude(result["surrogate_folder"])
    ax.plot([1e3 * p[0] for p in own], [100 * p[1] for p in own], color="C3", label="surrogate")
    ax.set_xscale("log")
    ax.set_xlabel("amplitude (mm)")
    ax.set_ylabel("zeta (%)")
    ax.set_title(f"zeta against amplitude ({100 * result['amplitude_inside_share']:.0f} % inside)")
    ax.legend()
    ax = axes[2]
    f = result["f1_hz"] / math.sqrt(1 + result["mass_ratio"])
    for k, d in enumerate(result["dem_folders"][:1]):
        t, x = series(d, "t_s", "container_w_m")
        g = half_cycle_gamma(t, x, f)
        ax.plot([p[0] for p in g], [p[1] for p in g], "o", ms=2.5, color="0.4", label="DEM seed 1")
    t, x = series(result["surrogate_folder"], "t_s", "container_w_m")
    g = half_cycle_gamma(t, x, f)
    ax.plot([p[0] for p in g], [p[1] for p in g], "o", ms=2.5, color="C3", label="surrogate")
    ax.axhline(1.0, color="k", lw=0.6, ls=":")
    ax.set_yscale("log")
    ax.set_xlabel("t (s)")
    ax.set_ylabel("container Gamma (half cycles)")
    ax.set_title("where the bed is thrown (Gamma > 1)")
    ax.legend()
    fig.tight_layout()
    path = os.path.join(figures, f"surrogate_{name}.png")
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def draw_sweep(results, figures):
    sweep = sorted((r for r in results if r["case"].startswith("fig5")),
                   key=lambda r: r["mass_ratio"])
    if not sweep:
        return None
    lam = [100 * r["mass_ratio"] for r in sweep]
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2))
    ax = axes[0]
    ax.errorbar(lam, [100 * r["dem_zeta_mean"] for r in sweep],
                yerr=[100 * r["dem_zeta_ci"] for r in sweep], fmt="o", color="0.3", capsize=3,
                label="DEM (mean, 95 % CI)")
    ax.plot(lam, [100 * r["surrogate_zeta"] for r in sweep], "s-", color="C3", label="surrogate")
    ax.fill_between(lam, [85 * r["dem_zeta_mean"] for r in sweep],
                    [115 * r["dem_zeta_mean"] for r in sweep], color="0.9", label="+-15 %")
    ax.set_xlabel("lambda (%)")
    ax.set_ylabel("zeta_eq (%)")
    ax.legend()
    ax = axes[1]
    ax.errorbar(lam, [1e3 * r["dem_peak_mean_m"] for r in sweep],
                yerr=[1e3 * r["dem_peak_ci_m"] for r in sweep], fmt="o", color="0.3", capsize=3,
                label="DEM")
    ax.plot(lam, [1e3 * r["surrogate_peak_m"] for r in sweep], "s-", color="C3", label="surrogate")
    ax.set_xlabel("lambda (%)")
    ax.set_ylabel("first peak (mm)")
    ax.legend()
    fig.tight_layout()
    path = os.path.join(figures, "surrogate_fig5.png")
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def report(results, out, figures):
    lines = ["# The surrogate against the coupled DEM", "",
             "| case | lambda | DEM zeta_eq (%) | surrogate (%) | diff | DEM first peak (mm) | "
             "surrogate | diff | zeta(A) inside band | largest Gamma | beyond table | "
             "surrogate impact (s) | DEM impact (s) |",
             "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
    for r in results:
        lines.append(
            f"| {r['case']} | {100 * r['mass_ratio']:.1f} % | {100 * r['dem_zeta_mean']:.2f} "
            f"+- {100 * r['dem_zeta_ci']:.2f} (n {r['seeds']}) | {100 * r['surrogate_zeta']:.2f} | "
            f"{100 * r['zeta_rel_diff']:+.1f} % | {1e3 * r['dem_peak_mean_m']:.4f} | "
            f"{1e3 * r['surrogate_peak_m']:.4f} | {100 * r['peak_rel_diff']:+.1f} % | "
            f"{100 * r['amplitude_inside_share']:.0f} % | {r['largest_gamma']:.3g} | "
            f"{100 * r['share_beyond_table']:.2g} % | {r['surrogate_impact_s']:.3g} | "
            f"{sum(r['dem_impact_s']) / len(r['dem_impact_s']):.3g} |")
    lines += [""] + [f"![{os.path.basename(p)}](figures/{os.path.basename(p)})" for p in figures]
    with open(os.path.join(out, "surrogate.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    slim = [{k: v for k, v in r.items() if k != "amplitude_band"} for r in results]
    with open(os.path.join(out, "surrogate.json"), "w") as f:
        json.dump(slim, f, indent=1)


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--pdamp", default="build/ci/bin/pdamp")
    p.add_argument("--configs", default=os.path.join(here, "..", "configs"))
    p.add_argument("--out", required=True)
    p.add_argument("--seeds", type=int, default=5)
    p.add_argument("--jobs", type=int, default=2)
    p.add_argument("--cases", default=",".join(CASES))
    p.add_argument("--shake", action="append", default=[],
                   help="a [shake] key for the surrogate's table, e.g. shake.cycles=20")
    p.add_argument("--reuse", action="store_true")
    args = p.parse_args()
    args.pdamp = os.path.abspath(args.pdamp)
    os.makedirs(os.path.join(args.out, "runs"), exist_ok=True)
    figures_dir = os.path.join(args.out, "figures")
    os.makedirs(figures_dir, exist_ok=True)
    start = time.time()
    results, figures = [], []
    for name in args.cases.split(","):
        results.append(study_case(args, name))
        figures.append(draw_case(results[-1], figures_dir))
        print(f"{name}: zeta {100 * results[-1]['surrogate_zeta']:.2f} % against "
              f"{100 * results[-1]['dem_zeta_mean']:.2f} % ({time.time() - start:.0f} s)",
              flush=True)
    sweep = draw_sweep(results, figures_dir)
    if sweep:
        figures.append(sweep)
    report(results, args.out, figures)
    print(f"wrote {os.path.join(args.out, 'surrogate.md')}")


if __name__ == "__main__":
    main()
