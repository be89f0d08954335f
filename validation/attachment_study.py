#!/usr/bin/env python3
"""The container's attachment against the box itself: which coupling the study's plate needs.

The physical reference is the aluminium box meshed with the plate (container.attachment =
"meshed": lid, walls and floor in TET10, bonded to the plate's bottom face over the footprint;
mesh/structured_plate.hpp). Against it, on one mesh whose grid lines follow the footprint:

1. the offline quantities of fig8a_empty (the empty box): f1, k1 as the study measured it (and
   its two other readings), m1, and the particle counts at lambda = 14.6 % and 18.8 % of the
   study's particles (steel 4.0 mm, copper 6.35 mm), for the distributed (RBE3) and the rigid
   (RBE2) attachment, on the default mesh and on a finer one;
2. the ball's rebound, its contact time and the first peak of the centre displacement on
   fig8a_empty with the full TET10 model, elastic and undamped (the hardest honest case: no
   Rayleigh damping, restitution 1 for the ball) and with the default damping;
3. the effect on the study: fig8b and fig4_box with each attachment, the modal model, seed
   ensembles (default 6): particle count, ball rebound, first peak and zeta_eq (mean, standard
   deviation and the 95 % interval of the mean), run as pdamp sweeps.

    /usr/bin/python3 validation/attachment_study.py --pdamp build/ci/bin/pdamp \\
        --configs configs --out build/ci/validation/attachment

writes attachment.md (the tables) in --out. --reuse redraws it from the runs already made;
--short runs a coarse version (a quick check of the script, not of the physics); --fine adds
a finer mesh to part 1; --duration shortens the ensembles of part 3 (their zeta_eq is then
fitted over the shorter decay).
"""

import argparse
import csv
import json
import math
import os
import subprocess
import sys
import time
from pathlib import Path

from intervals import ci95_half_width, mean_sd
from timed_run import timed_run

ATTACHMENTS = ("distributed", "rigid", "meshed")
# The study's particles (configs/fig8b.toml, configs/fig4_box.toml) and mass ratios.
PARTICLES = {"steel 4.0 mm": (7850.0, 0.0040), "copper 6.35 mm": (8960.0, 0.00635)}
MASS_RATIOS = (0.146, 0.188)


class Study:
    def __init__(self, args):
        self.pdamp = str(Path(args.pdamp).resolve())
        self.configs = Path(args.configs).resolve()
        self.out = Path(args.out).resolve()
        self.reuse = args.reuse
        self.short = args.short
        self.seeds = args.seeds if args.seeds else (2 if args.short else 6)
        self.jobs = args.jobs
        self.fine = args.fine
        self.duration = args.duration
        self.models = args.models.split(",")
        self.elastic_only = args.elastic_only
        self.env = dict(os.environ)
        self.env.setdefault("PDAMP_CACHE_DIR", str(self.out / "cache"))
        self.out.mkdir(parents=True, exist_ok=True)

    def mesh_options(self, fine=False):
        """--set options of the meshes: the footprint on grid lines always."""
        if self.short:
            sets = ["mesh.nx=12", "mesh.ny=12", "modes.count=8"]
        elif fine:
            # Twice the elements under the box: the default's 44 x 44 graded towards the edges,
            # and as many again graded towards the centre.
            sets = ["mesh.nx=64", "mesh.ny=64", "mesh.centre_grading=0.6"]
        else:
            sets = []
        return sets + ["mesh.conform_to_container=true"]

    def pdamp_run(self, args, folder, marker):
        """Runs pdamp unless --reuse finds `marker` in `folder` already."""
        if self.reuse and (folder / marker).exists():
            return
        folder.mkdir(parents=True, exist_ok=True)
        timed_run([self.pdamp] + args + ["--out", str(folder), "--quiet"], self.env)

    def modes(self, case, attachment, fine=False):
        folder = self.out / "modes" / f"{case}-{attachment}{'-fine' if fine else ''}"
        sets = self.mesh_options(fine) + [f"container.attachment={attachment}"]
        args = ["modes", str(self.configs / f"{case}.toml")]
        for s in sets:
            args += ["--set", s]
        self.pdamp_run(args, folder, "modes.json")
        return json.loads((folder / "modes.json").read_text())

    def impact(self, attachment, elastic, model="full"):
        """fig8a_empty's impact, 20 ms: the ball's contact and the first peak."""
        name = f"{attachment}-{model}-{'elastic' if elastic else 'damped'}"
        folder = self.out / "impact" / name
        sets = self.mesh_options() + [f"container.attachment={attachment}",
                                      "time.duration=0.02", "time.output_interval=5e-6"]
        if elastic:
            sets += ["damping.zeta=[0.0, 0.0]", "restitution.acrylic-steel=1.0"]
        if model == "full":
            # Two DEM steps of the empty case's (the ball's) step: the shortest stable one.
            sets += ["time.full_impact_dt=1e-5"]
        args = ["run", str(self.configs / "fig8a_empty.toml"), "--model", model]
        for s in sets:
            args += ["--set", s]
        self.pdamp_run(args, folder, "summary.json")
        summary = json.loads((folder / "summary.json").read_text())
        return summary, contact_time(folder)

    def ensemble(self, case, attachments):
        """A pdamp sweep of the case over the attachments and the seeds."""
        folder = self.out / "study" / case
        folder.mkdir(parents=True, exist_ok=True)
        sweep = folder / "sweep.toml"
        sets = "\n".join(f'"{s.split("=")[0]}" = [{toml_value(s.split("=", 1)[1])}]'
                         for s in self.mesh_options())
        sweep.write_text(
            f'description = "{case}: the attachments, {self.seeds} seeds"\n'
            f'base = "{self.configs / (case + ".toml")}"\n'
            'combine = "grid"\n'
            f"seeds = [{', '.join(str(s) for s in range(1, self.seeds + 1))}]\n"
            "[vary]\n"
            f'"container.attachment" = [{", ".join(json.dumps(a) for a in attachments)}]\n'
            + sets + "\n"
            + ('"time.duration" = [0.05]\n' if self.short
               else f'"time.duration" = [{self.duration}]\n' if self.duration else ""))
        if not (self.reuse and (folder / "sweep_summary.csv").exists()):
            command = [self.pdamp, "sweep", str(sweep), "--out", str(folder), "--quiet"]
            if self.jobs:
                command += ["--jobs", str(self.jobs)]
            timed_run(command, self.env)
        rows = list(csv.DictReader((folder / "sweep.csv").open()))
        summaries = {}
        for row in rows:
            s = json.loads((folder / f"case-{int(row['case']):04d}" / "summary.json").read_text())
            summaries.setdefault(row["container.attachment"], []).append(s)
        return summaries


def toml_value(text):
    """A --set value as a TOML list element (a bare word is a string)."""
    try:
        float(text)
        return text
    except ValueError:
        return text if text in ("true", "false") else json.dumps(text)


def contact_time(folder):
    """The first contact's duration from timeseries.csv: the ball's gap to the plate is zero
    or less while it touches (within the output interval)."""
    path = folder / "timeseries.csv"
    with path.open() as f:
        rows = csv.DictReader(f)
        touching = []
        for row in rows:
            gap = float(row["impactor_height_m"]) - float(row["w_center_m"])
            touching.append((float(row["t_s"]), gap <= 0.0))
    start = next((t for t, on in touching if on), None)
    if start is None:
        return math.nan
    end = next((t for t, on in touching if t > start and not on), math.nan)
    return end - start


def particle_count(m1, particle, mass_ratio):
    """N = round(lambda m1 / m_p), m_p = rho pi d^3 / 6 (modal/equivalent_mass.hpp)."""
    density, diameter = PARTICLES[particle]
    return round(mass_ratio * m1 / (density * math.pi * diameter ** 3 / 6.0))


def fmt_ci(values, scale, digits):
    mean, sd, n = mean_sd(values)
    if n == 0:
        return "n/a"
    if n < 2:
        return f"{mean * scale:.{digits}f}"
    half = ci95_half_width(sd, n)
    return (f"{mean * scale:.{digits}f} ± {sd * scale:.{digits}f} "
            f"[{(mean - half) * scale:.{digits}f}, {(mean + half) * scale:.{digits}f}]")


def rel(a, b):
    return f"{100.0 * (a / b - 1.0):+.1f} %"


def modes_section(study, lines):
    lines += ["## 1. f1, k1 and m1 of the empty box (fig8a_empty)", "",
              "The plate with its empty container (60 g); one mesh per row, its grid lines on the "
              "footprint's outline and the cavity's walls. k1 is the study's reading (a vertical "
              "force on the container over the top-face centre's displacement); beside it the "
              "footprint's mean and the bare plate's centre point. The meshed box is the "
              "reference; the error columns are against it.", "",
              "| mesh | attachment | DOFs | f1 (Hz) | f1 vs box | k1 (N/m) | k1 vs box | "
              "k1 footprint mean | k1 centre point | m1 (kg) | m1 vs box | "
              + " | ".join(f"N at {100 * r:.1f} % {p}" for p in PARTICLES for r in MASS_RATIOS)
              + " |",
              "| --- " * (11 + len(PARTICLES) * len(MASS_RATIOS)) + "|"]
    results = {}
    for fine in ((False, True) if study.fine and not study.short else (False,)):
        row = {a: study.modes("fig8a_empty", a, fine) for a in ATTACHMENTS}
        results[fine] = row
        box = row["meshed"]
        for a in ATTACHMENTS:
            m = row[a]
            f1 = m["frequencies_hz"][0]
            counts = [str(particle_count(m["m1_kg"], p, r)) for p in PARTICLES
                      for r in MASS_RATIOS]
            lines.append(
                f"| {'finer' if fine else 'default'} | {a} | {m['dofs']} | {f1:.2f} | "
                f"{rel(f1, box['frequencies_hz'][0])} | {m['k1_n_per_m']:.0f} | "
                f"{rel(m['k1_n_per_m'], box['k1_n_per_m'])} | "
                f"{m['k1_footprint_mean_n_per_m']:.0f} | {m['k1_centre_point_n_per_m']:.0f} | "
                f"{m['m1_kg']:.4f} | {rel(m['m1_kg'], box['m1_kg'])} | "
                + " | ".join(counts) + " |")
    lines += [""]
    return results


def impact_section(study, lines):
    lines += ["## 2. The impact on the empty box (fig8a_empty, full TET10 model)", "",
              "The first 20 ms with the full model on the same mesh (the modal basis below for "
              "comparison): the ball's speed as it leaves the plate (up positive), the first "
              "contact's duration, and the centre displacement's first peak. Elastic: no "
              "Rayleigh damping and restitution 1 between ball and plate.", "",
              "| contact | attachment | model | rebound (m/s) | vs box | contact (us) | "
              "first peak (um) | vs box |",
              "| --- | --- | --- | --- | --- | --- | --- | --- |"]
    results = {}
    for elastic in (False, True):
        for model in study.models:
            if not elastic and study.elastic_only:
                continue
            row = {a: study.impact(a, elastic, model) for a in ATTACHMENTS}
            results[(elastic, model)] = row
            box, box_contact = row["meshed"]
            for a in ATTACHMENTS:
                s, contact = row[a]
                rebound = s.get("rebound_speed_m_s") or math.nan
                box_rebound = box.get("rebound_speed_m_s") or math.nan
                lines.append(
                    f"| {'elastic' if elastic else 'default damping'} | {a} | {model} | "
                    f"{rebound:.3f} | {rel(rebound, box_rebound)} | {contact * 1e6:.0f} | "
                    f"{s['first_peak_m'] * 1e6:.2f} | {rel(s['first_peak_m'], box['first_peak_m'])} |")
    lines += [""]
    return results


def study_section(study, lines):
    lines += [f"## 3. The effect on the study ({study.seeds} seeds, modal model)", "",
              "Each case with each attachment over the same seeds (pdamp sweep; the particle "
              "count follows from lambda and the attachment's m1). Mean ± standard deviation "
              "[95 % interval of the mean].", "",
              "| case | attachment | particles | f1 (Hz) | m1 (kg) | rebound (m/s) | "
              "first peak (um) | zeta_eq (%) |",
              "| --- | --- | --- | --- | --- | --- | --- | --- |"]
    results = {}
    for case in ("fig8b", "fig4_box"):
        summaries = study.ensemble(case, ATTACHMENTS)
        results[case] = summaries
        for a in ATTACHMENTS:
            runs = summaries.get(a, [])
            if not runs:
                continue
            counts = sorted({r["particle_count"] for r in runs})
            lines.append(
                f"| {case} | {a} | {', '.join(str(c) for c in counts)} | {runs[0]['f1_hz']:.2f} | "
                f"{runs[0]['m1_kg']:.4f} | "
                f"{fmt_ci([r.get('rebound_speed_m_s') for r in runs], 1.0, 3)} | "
                f"{fmt_ci([r.get('first_peak_m') for r in runs], 1e6, 2)} | "
                f"{fmt_ci([r.get('equivalent_damping_ratio') for r in runs], 100.0, 2)} |")
    lines += [""]
    return results


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--pdamp", required=True)
    parser.add_argument("--configs", required=True)
    parser.add_argument("--out", required=True)
    parser.add_argument("--seeds", type=int, default=None, help="seeds per ensemble (6)")
    parser.add_argument("--jobs", type=int, default=None, help="pdamp sweep --jobs")
    parser.add_argument("--short", action="store_true", help="coarse mesh, short windows")
    parser.add_argument("--fine", action="store_true", help="add a finer mesh to part 1")
    parser.add_argument("--elastic-only", action="store_true",
                        help="part 2 without the default damping's runs")
    parser.add_argument("--models", default="full,modal",
                        help="the plate models of part 2, comma-separated")
    parser.add_argument("--duration", type=float, default=None,
                        help="the ensembles' time.duration, s (the case's by default)")
    parser.add_argument("--reuse", action="store_true", help="reuse the runs already made")
    parser.add_argument("--parts", default="modes,impact,study",
                        help="which parts to run, comma-separated")
    args = parser.parse_args()
    study = Study(args)
    started = time.time()
    commit = subprocess.run(["git", "-C", str(study.configs), "describe", "--always", "--dirty"],
                            capture_output=True, text=True).stdout.strip()
    lines = ["# The container's attachment against the meshed box", "",
             f"Made by `validation/attachment_study.py` at commit {commit or 'unknown'}"
             + (" (--short: a coarse check of the script, not of the physics)" if study.short
                else "") + ".", ""]
    parts = args.parts.split(",")
    if "modes" in parts:
        modes_section(study, lines)
    if "impact" in parts:
        impact_section(study, lines)
    if "study" in parts:
        study_section(study, lines)
    lines.append(f"Wall time of the study: {time.time() - started:.0f} s.")
    report = study.out / "attachment.md"
    report.write_text("\n".join(lines) + "\n")
    print(f"wrote {report}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
