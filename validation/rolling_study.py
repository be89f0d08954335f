#!/usr/bin/env python3
"""How much rolling resistance moves the study's answer: zeta_eq and the late decay of fig8b.

Rolling resistance (docs/design.md, "Rolling resistance") is an assumed input: the study does
not state one. This study runs fig8b (steel spheres in the aluminium box) with no rolling
resistance, then with the constant directional torque (cdt) and the elastic-plastic spring
(epsd2) models at mu_r = 1, 5 and 25 times materials.toml's values (steel-steel 0.002,
aluminium-steel 0.002), each a seed ensemble run as a pdamp sweep, and reports per point:

- zeta_eq with its 95 % interval (the sweep's own summary, sweep_summary.csv);
- the late decay: the mean damping ratio over the amplitudes below a quarter of the first
  peak (damping_vs_amplitude.csv), where the bed no longer flies and rolling matters most;
- the particles' mean kinetic energy over the 50 ms before the ball strikes again (about
  0.29 s after the first impact; timeseries.csv): the bed's late motion, where spheres that
  keep rolling on the floor would show.

    /usr/bin/python3 validation/rolling_study.py --pdamp build/ci/bin/pdamp \\
        --configs configs --out build/ci/validation/rolling

writes rolling.md (the table) and rolling.png in --out. --reuse redraws from the runs already
made; --seeds sets the ensemble size (6); --duration shortens the runs.
"""

import argparse
import csv
import json
import math
import os
from pathlib import Path

from intervals import mean_ci
from timed_run import timed_run

# mu_r of the two pairs fig8b's particles touch, at scale 1 (configs/materials.toml).
BASE_MU_R = {"steel-steel": 0.002, "aluminium-steel": 0.002}
SCALES = (1, 5, 25)
MODELS = ("cdt", "epsd2")
LATE_AMPLITUDE_SHARE = 0.25  # "late": below this share of the first peak
LATE_WINDOW_S = 0.05  # the kinetic energy's window, before the ball's second impact
BALL_RISEN_M = 1e-3  # the ball has left the plate once it is this high above it


def late_damping_ratio(folder):
    """Mean damping ratio over the amplitudes below LATE_AMPLITUDE_SHARE of the first one."""
    rows = list(csv.DictReader((folder / "damping_vs_amplitude.csv").open()))
    if not rows:
        return math.nan
    first = float(rows[0]["amplitude_m"])
    late = [float(r["damping_ratio"]) for r in rows
            if float(r["amplitude_m"]) < LATE_AMPLITUDE_SHARE * first]
    return sum(late) / len(late) if late else math.nan


def late_kinetic_energy(folder):
    """The particles' mean kinetic energy, in J, over the LATE_WINDOW_S before the ball strikes
    again (or the run's end): the bed's own late motion, before the second impact re-excites
    the plate."""
    rows = list(csv.DictReader((folder / "timeseries.csv").open()))
    t = [float(r["t_s"]) for r in rows]
    height = [float(r["impactor_height_m"]) for r in rows]
    risen = next((i for i, h in enumerate(height) if h > BALL_RISEN_M), None)
    end = len(rows)
    if risen is not None:
        end = next((i for i in range(risen, len(rows)) if height[i] < BALL_RISEN_M / 2), end)
    late = [float(rows[i]["particle_kinetic_j"]) for i in range(end)
            if t[i] >= t[end - 1] - LATE_WINDOW_S]
    return sum(late) / len(late)


class Study:
    def __init__(self, args):
        self.pdamp = str(Path(args.pdamp).resolve())
        self.config = Path(args.configs).resolve() / "fig8b.toml"
        self.out = Path(args.out).resolve()
        self.reuse = args.reuse
        self.seeds = args.seeds
        self.jobs = args.jobs
        self.duration = args.duration
        self.env = dict(os.environ)
        self.env.setdefault("PDAMP_CACHE_DIR", str(self.out / "cache"))
        self.out.mkdir(parents=True, exist_ok=True)

    def sweep(self, name, models, scale):
        """The seed ensembles of `models` at mu_r = scale x BASE_MU_R, one pdamp sweep."""
        folder = self.out / name
        folder.mkdir(parents=True, exist_ok=True)
        sweep = folder / "sweep.toml"
        sweep.write_text(
            f'description = "fig8b, rolling resistance {name}, {self.seeds} seeds"\n'
            f'base = "{self.config}"\n'
            'combine = "grid"\n'
            f"seeds = [{', '.join(str(s) for s in range(1, self.seeds + 1))}]\n"
            "[vary]\n"
            f'"rolling_model" = [{", ".join(json.dumps(m) for m in models)}]\n')
        if not (self.reuse and (folder / "sweep_summary.csv").exists()):
            command = [self.pdamp, "sweep", str(sweep), "--out", str(folder), "--quiet"]
            for pair, mu_r in BASE_MU_R.items():
                command += ["--set", f"rolling_friction.{pair}={mu_r * scale}"]
            if self.duration:
                command += ["--set", f"time.duration={self.duration}"]
            if self.jobs:
                command += ["--jobs", str(self.jobs)]
            timed_run(command, self.env)
        return folder

    def points(self):
        """(model, mu_r of steel-steel, the sweep folder holding it) for every point."""
        points = []
        none = self.sweep("none", ["none"], 1)
        points.append(("none", 0.0, none))
        for scale in SCALES:
            folder = self.sweep(f"x{scale}", list(MODELS), scale)
            for model in MODELS:
                points.append((model, BASE_MU_R["steel-steel"] * scale, folder))
        return points


def number(text):
    """A CSV cell as a float; an empty cell (no value: e.g. a decay that never settled) is NaN."""
    return float(text) if text not in ("", None) else math.nan


def summary_mean_ci(summary, column):
    """Mean and half-width of the 95 % interval of a column of sweep_summary.csv."""
    mean = number(summary[f"{column}_mean"])
    return mean, number(summary[f"{column}_ci95_high"]) - mean


def point_results(model, folder):
    runs = [r for r in csv.DictReader((folder / "sweep.csv").open())
            if r["rolling_model"] == model and r["status"] == "completed"]
    cases = [folder / f"case-{int(r['case']):04d}" for r in runs]
    summary = [r for r in csv.DictReader((folder / "sweep_summary.csv").open())
               if r["rolling_model"] == model][0]
    return {
        "n": len(runs),
        "zeta": summary_mean_ci(summary, "equivalent_damping_ratio"),
        "late_zeta": mean_ci([late_damping_ratio(c) for c in cases])[:2],
        "late_ke": mean_ci([late_kinetic_energy(c) for c in cases])[:2],
        "settling": summary_mean_ci(summary, "settling_time_s"),
    }


def write_report(study, results):
    lines = [
        "# Rolling resistance on fig8b",
        "",
        f"Seed ensembles of {study.seeds}, the modal model, default damping"
        + (f", {study.duration} s runs" if study.duration else "")
        + "; mu_r of steel-steel and aluminium-steel (equal here). Each cell: the mean and "
        "the half-width of its 95 % interval.",
        "",
        "| model | mu_r | runs | zeta_eq (%) | late zeta (%) | settling time (s) "
        "| particle kinetic energy before the second impact (uJ) |",
        "| --- | --- | --- | --- | --- | --- | --- |",
    ]
    for (model, mu_r), r in results.items():
        lines.append(
            f"| {model} | {mu_r:g} | {r['n']} | {100 * r['zeta'][0]:.3f} ± {100 * r['zeta'][1]:.3f} "
            f"| {100 * r['late_zeta'][0]:.3f} ± {100 * r['late_zeta'][1]:.3f} "
            f"| {r['settling'][0]:.3f} ± {r['settling'][1]:.3f} "
            f"| {1e6 * r['late_ke'][0]:.3g} ± {1e6 * r['late_ke'][1]:.2g} |")
    none = results[("none", 0.0)]
    lines += ["", "Against no rolling resistance (difference of the means, with the two "
              "intervals' half-widths combined in quadrature):", ""]
    for (model, mu_r), r in results.items():
        if model == "none":
            continue
        d = r["zeta"][0] - none["zeta"][0]
        h = math.hypot(r["zeta"][1], none["zeta"][1])
        verdict = "resolved" if abs(d) > h else "within the seed scatter"
        lines.append(f"- {model}, mu_r {mu_r:g}: zeta_eq {100 * d:+.3f} ± {100 * h:.3f} "
                     f"points ({verdict})")
    (study.out / "rolling.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))


def draw(study, results):
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("no matplotlib: rolling.png not drawn")
        return
    fig, axes = plt.subplots(1, 3, figsize=(13, 4))
    none = results[("none", 0.0)]
    for ax, key, scale, label in ((axes[0], "zeta", 100, "zeta_eq (%)"),
                                  (axes[1], "late_zeta", 100, "late zeta (%)"),
                                  (axes[2], "late_ke", 1e6, "late particle KE (uJ)")):
        ax.axhspan(scale * (none[key][0] - none[key][1]), scale * (none[key][0] + none[key][1]),
                   color="0.85", label="none (95 % interval)")
        for model in MODELS:
            pts = sorted((mu, r) for (m, mu), r in results.items() if m == model)
            ax.errorbar([p[0] for p in pts], [scale * p[1][key][0] for p in pts],
                        yerr=[scale * p[1][key][1] for p in pts], marker="o", capsize=3,
                        label=model)
        ax.set_xscale("log")
        ax.set_xlabel("mu_r")
        ax.set_ylabel(label)
    axes[0].legend()
    fig.suptitle("fig8b: rolling resistance, seed ensembles with 95 % intervals")
    fig.tight_layout()
    fig.savefig(study.out / "rolling.png", dpi=120)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--pdamp", required=True)
    parser.add_argument("--configs", required=True)
    parser.add_argument("--out", required=True)
    parser.add_argument("--seeds", type=int, default=6)
    parser.add_argument("--jobs", type=int, default=None, help="pdamp sweep --jobs")
    parser.add_argument("--duration", type=float, default=None, help="time.duration, s")
    parser.add_argument("--reuse", action="store_true", help="reuse the runs already made")
    args = parser.parse_args()
    study = Study(args)
    results = {(model, mu_r): point_results(model, folder)
               for model, mu_r, folder in study.points()}
    write_report(study, results)
    draw(study, results)


if __name__ == "__main__":
    main()
