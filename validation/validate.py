#!/usr/bin/python3
"""Validation of the reduced (modal) plate against the full TET10 plate.

Usage (the `validate` target runs the first; CTest runs the second):
    /usr/bin/python3 validation/validate.py --pdamp build/release/bin/pdamp \\
        --configs configs --out build/release/validation [--seeds K] [--modal-seeds M]
    /usr/bin/python3 validation/validate.py --pdamp ... --configs configs --out DIR --short

Runs the study's cases (fig8a_empty, fig8b, fig4_box) with both plate models on the same DEM
step, compares them with `pdamp compare` (reduced judged against the full reference), runs a
mode-count study and a FEM-step halving of the full model, and writes DIR/report.md with its
figures (DIR/figures/*.png). Exits 1 when a threshold fails, 2 on a usage error.

Thresholds: fig8a_empty NRMSE < 1 % over the first 0.2 s with the default mode count
and first-peak difference < 1 %, the error falling as modes are added; fig8b and fig4_box first
peak within 3 %, fitted damping ratio within 10 %, envelope NRMSE < 5 %; speed-up of the
reduced model >= 50x; halving the FEM step changes the full model's centre displacement by
< 0.5 % NRMSE. `--short` runs every study on a coarse mesh over a short window and asserts
looser thresholds of its own (what a coarse mesh and 12 modes can promise).

With particles one run is one draw of a chaotic process (two seeds of one model differ by
more than the thresholds), so fig8b and fig4_box run over seed ensembles, --seeds of the full
model and --modal-seeds of the reduced one (particles.seed = the config's, +1, ...), and the
damping ratio and the envelope NRMSE are asserted on the ensembles' means (`pdamp compare
--ensemble-a/-b`); the report gives each ensemble's seed-to-seed scatter and the difference of
the means that the scatter alone would give. The full model's ensembles step at 5 us
("ensemble_fem_dt": the bed's contacts with the container last about one default FEM step of
25 us, and the ensembles' means move with that step; the report's "The FEM step with
particles" gives both). The first peak, which the bed has not yet scrambled, is asserted on
the config's seed.

Each study is one function taking the Context and adding rows, checks and figures to it;
STUDIES lists them in report order, so another study is one function and one list entry.

The last study (not in --short) is the contact itself, validation/impact_study.py: the bare plate
and fig8a_empty undamped with elastic contact against the full model at a converged 5 us step
(contact force, contact time, rebound, first peak, centre NRMSE), the same with the default
damping, and fig8a_empty with mass-proportional damping alone over 0.2 s.
"""

import argparse
import csv
import json
import math
import os
import pathlib
import resource
import shlex
import subprocess
import sys
import time
import tomllib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

# What a coarse mesh with few modes over a short window must still show: the full and the
# reduced model are one system (same mesh, operators and DEM), so they agree closely in the
# first milliseconds where the plate rings in its lowest modes.
# The full model's former default FEM step: the ensembles with particles are also run at it,
# so that study_fem_step_particles shows what 25 us costs them against the 5 us they take.
COARSE_FEM_DT = 2.5e-5

SHORT = {
    "overrides": ["mesh.nx=10", "mesh.ny=10", "mesh.nz=1", "modes.count=12"],
    # Two whole cycles of envelope in the cases with particles (the comparison's cycle
    # envelope needs a dominant period about each peak).
    "duration": {"fig8a_empty": 0.02, "fig8b": 0.04, "fig4_box": 0.04},
    "ensemble_duration": {"fig8b": 0.04, "fig4_box": 0.04},
    # The full model's FEM step in the ensembles with particles (see LONG).
    "ensemble_fem_dt": 5e-6,
    "window": 0.04,
    "mode_counts": [4, 8, 16, 32],
    "halving_duration": 0.02,
    "seeds": 2,
    "modal_seeds": 2,
    "limits": {
        "empty_nrmse": 0.15,
        "empty_peak": 0.15,
        "particles_peak": 0.15,
        "particles_envelope": 0.10,
        "particles_zeta": None,  # no decay to fit in 20 ms
        "speed_up": None,  # a 3k-DOF plate costs about what the DEM does: nothing to promise
        "halving_nrmse": 0.015,
    },
}
LONG = {
    "overrides": [],
    "duration": {"fig8a_empty": 0.2, "fig8b": 0.5, "fig4_box": 0.2},
    # The seeds' realisations cover the first 0.1 s, in which the envelope falls to a quarter
    # of its first peak and the bed does most of its damping: a full run at the ensembles'
    # FEM step of 5 us costs some 10 minutes a 0.1 s (the damping fit then ends at 0.1 s, not
    # at 5 % of the first peak, 0.13-0.18 s into fig8b's decay).
    "ensemble_duration": {"fig8b": 0.1, "fig4_box": 0.1},
    # The full reference of the ensembles with particles steps at 5 us, not at its default
    # 25 us: a particle's contact with the container lasts 15-25 us, about one default FEM
    # step, within which the sub-cycled FEM plate responds to the contact only through its
    # step's predicted mean load. The ensembles' mean envelopes at 25 us are 6.0 % (fig8b)
    # and 5.6 % (fig4_box) off those at 5 us, at 15 us 3.8 % (fig8b), more than the 5 %
    # threshold leaves (study_fem_step_particles reports it).
    "ensemble_fem_dt": 5e-6,
    "window": 0.2,
    "mode_counts": [5, 10, 20, 40, 100],
    "halving_duration": 0.05,
    "seeds": 6,
    "modal_seeds": 24,
    "limits": {
        "empty_nrmse": 0.01,
        "empty_peak": 0.01,
        "particles_peak": 0.03,
        "particles_envelope": 0.05,
        "particles_zeta": 0.10,
        "speed_up": 50.0,
        "halving_nrmse": 0.005,
    },
}
CASES = ["fig8a_empty", "fig8b", "fig4_box"]


class Context:
    def __init__(self, args):
        self.pdamp = pathlib.Path(args.pdamp).resolve()
        self.configs = pathlib.Path(args.configs).resolve()
        self.out = pathlib.Path(args.out).resolve()
        self.short = args.short
        self.reuse = args.reuse
        self.mode = SHORT if args.short else LONG
        self.full_seeds = args.seeds or self.mode["seeds"]
        self.modal_seeds = max(args.modal_seeds or self.mode["modal_seeds"], self.full_seeds)
        self.limits = self.mode["limits"]
        self.env = dict(os.environ)
        self.env.setdefault("PDAMP_CACHE_DIR", str(self.out / "cache"))
        self.sections = []  # (title, markdown text)
        self.checks = []  # (name, value, limit, passed)
        self.full_runs = {}  # case -> results folder of its full run
        self.modal_runs = {}
        self.ensembles = []  # the ensemble comparisons of the cases with particles
        self.done = set()  # the runs made by this invocation
        # The seed ensembles run as one `pdamp sweep` (under --launcher, e.g. mpirun or srun):
        # (case, model, seed, fem_dt) -> its case folder, once run_ensembles has run.
        self.launcher = shlex.split(args.launcher or "")
        self.jobs = args.jobs
        self.ensemble_folders = None
        (self.out / "figures").mkdir(parents=True, exist_ok=True)
        (self.out / "runs").mkdir(parents=True, exist_ok=True)

    def config(self, case):
        return self.configs / (case + ".toml")

    def plain_modes_config(self, case, alpha, beta):
        """The case with a plain modal basis (no modes.enrichment, no impact modes or residual)
        and its damping given as alpha, beta (what zeta and zeta_modes gave the reference run),
        so bases of fewer modes than zeta_modes names take the same C."""
        dropped = {"[damping]": ("zeta", "zeta_modes", "alpha", "beta"),
                   "[modes]": ("enrichment", "ritz_blocks", "impact_modes", "impact_residual",
                               "impact_residual_window")}
        lines, table = [], ""
        for line in self.config(case).read_text().splitlines():
            stripped = line.strip()
            if stripped.startswith("["):
                table = stripped
                lines.append(line)
                if table == "[damping]":
                    lines += ["alpha = %.17g" % alpha, "beta = %.17g" % beta]
                if table == "[modes]":
                    lines += ['enrichment = "none"', "impact_modes = 0", "impact_residual = false"]
                continue
            if stripped.split("=")[0].strip() in dropped.get(table, ()):
                continue
            lines.append(line)
        first_table = next(i for i, l in enumerate(lines) if l.strip().startswith("["))
        lines.insert(first_table, 'materials_file = "%s"' % (self.configs / "materials.toml"))
        path = self.out / "runs" / ("%s-plain-modes.toml" % case)
        path.write_text("\n".join(lines) + "\n")
        return path

    def run(self, case, model, name, duration, extra=(), config=None):
        """pdamp run CASE --model MODEL into runs/NAME; reused when --reuse and finished."""
        folder = self.out / "runs" / name
        summary = folder / "summary.json"
        if (self.reuse and summary.exists()) or name in self.done:
            return folder
        config = config or self.config(case)
        command = [str(self.pdamp), "run", str(config), "--model", model,
                   "--out", str(folder), "--quiet", "--set", "time.duration=%g" % duration]
        for override in list(self.mode["overrides"]) + list(extra):
            command += ["--set", override]
        started = time.time()
        before = resource.getrusage(resource.RUSAGE_CHILDREN)
        result = subprocess.run(command, env=self.env, capture_output=True, text=True)
        after = resource.getrusage(resource.RUSAGE_CHILDREN)
        if result.returncode != 0:
            raise RuntimeError("%s failed (exit %d):\n%s" %
                               (" ".join(command), result.returncode, result.stderr))
        # CPU seconds beside the wall time: on a shared machine the wall time measures the
        # neighbours as much as pdamp.
        cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
        (folder / "cpu.json").write_text(json.dumps({"cpu_s": cpu}) + "\n")
        print("ran %-28s %7.1f s wall, %7.1f s CPU" % (name, time.time() - started, cpu),
              flush=True)
        self.done.add(name)
        return folder

    def seeds(self, case, count):
        """The first COUNT particle seeds of CASE: its config's seed and the next ones."""
        with open(self.config(case), "rb") as handle:
            first = tomllib.load(handle).get("particles", {}).get("seed", 1)
        return list(range(first, first + count))

    def seed_run(self, case, model, seed, fem_dt=None):
        """One realisation of CASE with particles.seed = SEED over the ensemble duration, with
        FEM_DT (s) the full model at that FEM step: the case's own run (runs/CASE-MODEL) for its
        config's seed when that covers the same duration, a member of the ensembles' sweep
        (run_ensembles) otherwise."""
        if self.is_own_run(case, model, seed, fem_dt):
            return self.run(case, model, "%s-%s" % (case, model), self.mode["duration"][case])
        self.run_ensembles()
        return self.ensemble_folders[(case, model, seed, fem_dt)]

    def is_own_run(self, case, model, seed, fem_dt):
        """Whether seed_run takes the case's own run (runs/CASE-MODEL) for this realisation."""
        return (fem_dt is None and seed == self.seeds(case, 1)[0] and
                self.mode["ensemble_duration"][case] == self.mode["duration"][case])

    def ensemble_members(self):
        """Every realisation the seed ensembles take, as (case, model, seed, fem_dt): the
        reduced model's seeds, the full model's at the ensembles' FEM step and at the former
        default's (COARSE_FEM_DT)."""
        members = []
        for case in self.mode["ensemble_duration"]:
            members += [(case, "modal", s, None) for s in self.seeds(case, self.modal_seeds)]
            for fem_dt in (self.mode["ensemble_fem_dt"], COARSE_FEM_DT):
                members += [(case, "full", s, fem_dt) for s in self.seeds(case, self.full_seeds)]
        return [m for m in members if not self.is_own_run(*m)]

    def run_ensembles(self):
        """Runs every ensemble member that is not a case's own run as one zipped sweep,
        runs/ensembles.toml into runs/ensembles, so that a launcher can spread them over MPI
        ranks (`--launcher "mpirun -n 4"`) with the results of one machine's. With --reuse the
        sweep resumes: only members without a completed summary.json for their config run."""
        if self.ensemble_folders is not None:
            return
        members = self.ensemble_members()
        column = {"base": [], "particles.seed": [], "plate.model": [], "time.full_dt": [],
                  "time.duration": []}
        for case, model, seed, fem_dt in members:
            with open(self.config(case), "rb") as handle:
                own_dt = tomllib.load(handle)["time"]["full_dt"]
            column["base"].append(str(self.config(case)))
            column["particles.seed"].append(seed)
            column["plate.model"].append(model)
            column["time.full_dt"].append(own_dt if fem_dt is None else fem_dt)
            column["time.duration"].append(self.mode["ensemble_duration"][case])
        toml = ['description = "validate.py: the seed ensembles of the cases with particles"',
                'combine = "zip"', "", "[vary]"]
        toml += ['"%s" = [%s]' % (key, ", ".join(json.dumps(v) for v in values))
                 for key, values in column.items()]
        sweep = self.out / "runs" / "ensembles.toml"
        sweep.write_text("\n".join(toml) + "\n")
        folder = self.out / "runs" / "ensembles"
        command = self.launcher + [str(self.pdamp), "sweep", str(sweep), "--out", str(folder),
                                   "--jobs", str(self.jobs), "--quiet"]
        command += ["--resume"] if self.reuse else []
        for override in self.mode["overrides"]:
            command += ["--set", override]
        started = time.time()
        result = subprocess.run(command, env=self.env, capture_output=True, text=True)
        if result.returncode != 0:
            raise RuntimeError("%s failed (exit %d):\n%s" %
                               (" ".join(command), result.returncode, result.stderr))
        print("ran the %d ensemble members as a sweep %s %7.1f s wall" % (
            len(members), " ".join(self.launcher), time.time() - started), flush=True)
        with open(folder / "sweep.csv") as handle:
            rows = list(csv.DictReader(handle))
        self.ensemble_folders = {m: folder / ("case-%04d" % int(r["case"]))
                                 for m, r in zip(members, rows)}

    def compare(self, judged, reference, window, more_judged=(), more_reference=(), out=None,
                paired=False):
        """pdamp compare JUDGED REFERENCE over [0, window]: compare.json as a dict; with more
        realisations of either, its "ensemble" object compares the ensembles' means (paired:
        member i of each shares a seed)."""
        out = out or self.out / "runs" / ("compare-%s-%s" % (judged.name, reference.name))
        command = [str(self.pdamp), "compare", str(judged), str(reference), "--window",
                   "%g" % window, "--out", str(out)]
        if more_judged:
            command += ["--ensemble-a"] + [str(f) for f in more_judged]
        if more_reference:
            command += ["--ensemble-b"] + [str(f) for f in more_reference]
        if paired:
            command.append("--paired")
        result = subprocess.run(command, env=self.env, capture_output=True, text=True)
        if result.returncode != 0:
            raise RuntimeError("%s failed (exit %d):\n%s" %
                               (" ".join(command), result.returncode, result.stderr))
        with open(out / "compare.json") as handle:
            return json.load(handle)

    def check(self, name, value, limit, at_least=False):
        """Records |value| < limit (or value >= limit); a missing value fails."""
        if limit is None:
            return
        finite = value is not None and math.isfinite(value)
        passed = finite and (value >= limit if at_least else abs(value) < limit)
        self.checks.append((name, value, limit, at_least, passed))

    def figure(self, fig, name):
        path = self.out / "figures" / name
        fig.savefig(path, dpi=110, bbox_inches="tight")
        plt.close(fig)
        return "figures/" + name


def summary(folder):
    with open(folder / "summary.json") as handle:
        return json.load(handle)


def series(folder):
    with open(folder / "timeseries.csv", newline="") as handle:
        rows = list(csv.DictReader(handle))
    return [float(r["t_s"]) for r in rows], [float(r["w_center_m"]) for r in rows]


def impact_seconds(s):
    return s.get("phase_times_s", {}).get("impact", float("nan"))


def cpu_seconds(folder):
    """The run's CPU seconds (cpu.json beside its results), NaN when not measured."""
    try:
        with open(folder / "cpu.json") as handle:
            return float(json.load(handle)["cpu_s"])
    except (OSError, ValueError, KeyError):
        return float("nan")


def pct(value):
    return "n/a" if value is None or not math.isfinite(value) else "%+.3f %%" % (100 * value)


def pct_size(value):
    """A scatter or standard error: no sign."""
    return "n/a" if value is None or not math.isfinite(value) else "%.3f %%" % (100 * value)


def study_cases(ctx):
    """The study's cases with both models, same DEM step; reduced judged against full."""
    rows = ["| case | modes | NRMSE w | NRMSE envelope | first peak | zeta_eq | frequency | "
            "wall full / modal | impact phase full / modal | CPU full / modal | full wall (s) | "
            "full CPU (s) |",
            "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
    images = []
    for case in CASES:
        duration = ctx.mode["duration"][case]
        # A short modal run first computes the case's basis and settles its bed into the
        # caches, so the timed runs below compare the two plate models, not the offline stage
        # and the settling that only the first run of a case pays.
        ctx.run(case, "modal", case + "-warm-up", min(duration, 0.002))
        modal = ctx.run(case, "modal", case + "-modal", duration)
        full = ctx.run(case, "full", case + "-full", duration)
        ctx.modal_runs[case], ctx.full_runs[case] = modal, full
        window = min(ctx.mode["window"], duration)
        c = ctx.compare(modal, full, window)
        sm, sf = summary(modal), summary(full)
        if sm["dt_s"] != sf["dt_s"]:
            raise RuntimeError("%s: the models ran different DEM steps" % case)
        speed_up = impact_seconds(sf) / impact_seconds(sm)
        cpu_ratio = cpu_seconds(full) / cpu_seconds(modal)
        rows.append("| %s | %d | %s | %s | %s | %s | %s | %.1f | %.1f | %.1f | %.0f | %.0f |" % (
            case, sm["mode_count"], pct(c["nrmse"]), pct(c["envelope_nrmse"]),
            pct(c["peak_rel_diff"]), pct(c["zeta_rel_diff"]), pct(c["frequency_rel_diff"]),
            c["wall_time_ratio"] or float("nan"), speed_up, cpu_ratio, sf["wall_time_s"],
            cpu_seconds(full)))
        if case == "fig8a_empty":
            ctx.check("%s NRMSE over %g s" % (case, window), c["nrmse"], ctx.limits["empty_nrmse"])
            ctx.check("%s first peak" % case, c["peak_rel_diff"], ctx.limits["empty_peak"])
        else:
            # The first peak comes before the bed has rattled: one realisation tells it (the
            # seed moves it by parts per million). The envelope and the damping ratio are
            # chaotic, and are judged on the means of the seed ensembles.
            ctx.check("%s first peak" % case, c["peak_rel_diff"], ctx.limits["particles_peak"])
            e = study_ensemble(ctx, case, window)
            ctx.check("%s envelope NRMSE, means over %d seeds (each model)" % (
                case, e["size_b"]), e["envelope_nrmse"], ctx.limits["particles_envelope"])
            ctx.check("%s zeta_eq, means over %d seeds" % (case, e["size_b"]),
                      e["zeta_rel_diff"], ctx.limits["particles_zeta"])
        # On a shared machine the wall time measures the neighbours as much as pdamp: the
        # speed-up is checked on CPU seconds when they were measured.
        if math.isfinite(cpu_ratio):
            ctx.check("%s speed-up (CPU, whole run)" % case, cpu_ratio, ctx.limits["speed_up"],
                      at_least=True)
        else:
            ctx.check("%s speed-up (impact phase wall)" % case, speed_up,
                      ctx.limits["speed_up"], at_least=True)

        fig, axes = plt.subplots(2, 1, figsize=(8, 6))
        for folder, label, style in ((full, "full", "-"), (modal, "modal", "--")):
            t, w = series(folder)
            axes[0].plot(t, [1e3 * x for x in w], style, lw=0.8, label=label)
            early = [i for i, x in enumerate(t) if x <= min(0.02, duration)]
            axes[1].plot([1e3 * t[i] for i in early], [1e3 * w[i] for i in early], style,
                         lw=1.0, label=label)
        axes[0].set_xlabel("t (s)")
        axes[1].set_xlabel("t (ms)")
        for ax in axes:
            ax.set_ylabel("w centre (mm)")
            ax.legend()
            ax.grid(alpha=0.3)
        axes[0].set_title("%s: centre displacement, full and reduced (%d modes)" %
                          (case, sm["mode_count"]))
        images.append(ctx.figure(fig, case + "_overlay.png"))

    speeds = [impact_seconds(summary(ctx.full_runs[c])) / impact_seconds(summary(ctx.modal_runs[c]))
              for c in CASES]
    cpus = [cpu_seconds(ctx.full_runs[c]) / cpu_seconds(ctx.modal_runs[c]) for c in CASES]
    fig, ax = plt.subplots(figsize=(6, 3.5))
    x = range(len(CASES))
    ax.bar([i - 0.2 for i in x], speeds, 0.4, label="impact phase, wall")
    ax.bar([i + 0.2 for i in x], cpus, 0.4, label="whole run, CPU")
    ax.set_xticks(list(x), CASES)
    if ctx.limits["speed_up"] is not None:
        ax.axhline(ctx.limits["speed_up"], color="k", ls=":", label="threshold")
    ax.set_ylabel("full / modal")
    ax.set_yscale("log")
    ax.legend()
    images.append(ctx.figure(fig, "speed_up.png"))

    text = "\n".join(rows) + "\n\n"
    text += ("Full over modal, one run each with the same DEM step: the impact phase's wall "
             "time, and the whole run's CPU seconds (what the check uses when measured; the "
             "modal run's include its basis when not cached, the full run's its assembly and "
             "factorisation).\n\n")
    text += ("The envelope and zeta_eq columns are of one realisation (each case's config "
             "seed); with particles they are judged on the seed ensembles below.\n\n")
    text += "".join("![](%s)\n\n" % i for i in images)
    text += full_plate_costs(ctx)
    ctx.sections.append(("Full against reduced, the study's cases", text))
    ctx.sections.append(("Full against reduced with particles: seed ensembles",
                         ensemble_text(ctx)))


def study_ensemble(ctx, case, window):
    """CASE over seed ensembles: the full model's seeds against the reduced model's same seeds,
    paired (each pair starts from one settled bed), which is what is asserted; and the reduced
    model's larger ensemble against the same full runs, unpaired, for the reduced model's own
    scatter. Returns the paired comparison, with the members' summaries for the report."""
    modal_seeds, full_seeds = ctx.seeds(case, ctx.modal_seeds), ctx.seeds(case, ctx.full_seeds)
    modal = [ctx.seed_run(case, "modal", seed) for seed in modal_seeds]
    fem_dt = ctx.mode["ensemble_fem_dt"]
    full = [ctx.seed_run(case, "full", seed, fem_dt) for seed in full_seeds]
    window = min(window, ctx.mode["ensemble_duration"][case])
    out = ctx.out / "runs" / ("compare-%s-ensembles" % case)
    k = len(full)
    e = ctx.compare(modal[0], full[0], window, modal[1:k], full[1:], out=out,
                    paired=True)["ensemble"]
    e["case"] = case
    e["fem_dt"] = fem_dt
    e["window"] = window
    e["modal_runs"], e["full_runs"] = modal[:k], full
    e["envelopes_csv"] = out / "ensemble_envelopes.csv"
    e["members"] = {"modal": [(seed, summary(f)) for seed, f in zip(modal_seeds, modal)],
                    "full": [(seed, summary(f)) for seed, f in zip(full_seeds, full)]}
    e["pairs"] = [ctx.compare(m, f, window) for m, f in zip(modal[:k], full)]
    e["unpaired"] = None
    if len(modal) > k:
        wide = ctx.out / "runs" / ("compare-%s-ensembles-unpaired" % case)
        e["unpaired"] = ctx.compare(modal[0], full[0], window, modal[1:], full[1:],
                                    out=wide)["ensemble"]
    ctx.ensembles.append(e)
    return e


def ensemble_text(ctx):
    """The ensembles' table, the per-seed figures and the envelope figure."""
    text = ("**What is compared, and why.** With particles, one run is one draw of a chaotic "
            "process: two reduced runs that differ only in `particles.seed` decay differently "
            "(their damping ratios differ by tens of per cent), so one reduced run against one "
            "full run measures the draw as much as the plate model. The checks compare the "
            "means over seed ensembles instead. Each run's envelope is its *cycle envelope*: "
            "about each envelope peak of the centre displacement, sqrt(2) x the RMS of w over "
            "one dominant period (the cycle amplitude the damping fit uses, "
            "`analysis/decay_fit.hpp`), linear between the peaks. A raw peak is mode 1 plus or "
            "minus whatever higher mode is in phase there; the cycle amplitude sees those only "
            "in quadrature. `envelope_nrmse` is rms(E_modal - E_full) / rms(E_full) of the "
            "ensemble-mean cycle envelopes E over the part of the window every member's "
            "envelope spans (first to last cycle centre whose whole period lies in the "
            "record). The asserted comparison is *paired*: the full runs' seeds against the "
            "reduced runs of the same seeds, each pair starting from one settled bed (the bed "
            "is cached by seed), so the bed-to-bed part of the scatter, common to both models, "
            "cancels. *Scatter* is one member's envelope about its ensemble mean, "
            "sqrt(sum_i rms(e_i - E)^2 / (K - 1)) / rms(E); *chance alone* is the standard "
            "error of E_modal - E_full, from the pairs' own differences d_i: "
            "sqrt(sum_i rms(d_i - D)^2 / (K (K - 1))) / rms(E_full) (unpaired: "
            "sqrt(s_m^2 / K_m + s_f^2 / K_f)). A difference of the means well outside it is "
            "systematic. Likewise for the first peak and zeta_eq (sample standard deviations "
            "over the mean).\n\n")
    rows = ["| case | seeds modal / full | window (s) | envelope NRMSE of means | chance alone "
            "| scatter modal | scatter full | first peak of means | chance alone | zeta_eq of "
            "means | chance alone | zeta scatter modal | zeta scatter full |",
            "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"]

    def row(e, label):
        return ("| %s | %d / %d%s | %.3f-%.3f | %s | %s | %s | %s | %s | %s | %s | %s | %s | "
                "%s |" % (label, e["size_a"], e["size_b"], ", paired" if e["paired"] else "",
                          e["window_s"][0], e["window_s"][1], pct_size(e["envelope_nrmse"]),
                          pct_size(e["envelope_noise"]), pct_size(e["envelope_scatter_a"]),
                          pct_size(e["envelope_scatter_b"]), pct(e["peak_rel_diff"]),
                          pct_size(e["peak_noise"]), pct(e["zeta_rel_diff"]),
                          pct_size(e["zeta_noise"]), pct_size(e["zeta_scatter_a"]),
                          pct_size(e["zeta_scatter_b"])))
    for e in ctx.ensembles:
        rows.append(row(e, "%s (asserted; full at %g us)" % (e["case"], 1e6 * e["fem_dt"])))
        if e["unpaired"]:
            rows.append(row(e["unpaired"], e["case"] + ", all reduced seeds"))
    text += "\n".join(rows) + "\n\n"

    curves = {}
    for e in ctx.ensembles:
        with open(e["envelopes_csv"], newline="") as handle:
            lines = list(csv.reader(handle))
        header, data = lines[0], [[float(x) for x in r] for r in lines[1:]]
        curves[e["case"]] = (header, data)

    # Whether the difference is systematic: the same sign seed by seed, in the first peak, the
    # damping ratio and the envelope (its mean difference over the window, over the full run's
    # mean).
    for e in ctx.ensembles:
        header, data = curves[e["case"]]
        modal = dict(e["members"]["modal"])
        lines = ["| seed | first peak full (mm) | first peak modal (mm) | difference | zeta_eq "
                 "full | zeta_eq modal | difference | envelope NRMSE | mean envelope "
                 "difference |",
                 "| --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
        signs = {"peak": [], "zeta": [], "envelope": []}
        for i, ((seed, f), c) in enumerate(zip(e["members"]["full"], e["pairs"])):
            m = modal[seed]
            dp = m["peak_displacement_m"] / f["peak_displacement_m"] - 1
            dz = m["equivalent_damping_ratio"] / f["equivalent_damping_ratio"] - 1
            ia, ib = header.index("a_%d_m" % (i + 1)), header.index("b_%d_m" % (i + 1))
            de = sum(r[ia] - r[ib] for r in data) / sum(r[ib] for r in data)
            for key, value in (("peak", dp), ("zeta", dz), ("envelope", de)):
                signs[key].append(value > 0)
            lines.append("| %d | %.5f | %.5f | %s | %.4f | %.4f | %s | %s | %s |" % (
                seed, 1e3 * f["peak_displacement_m"], 1e3 * m["peak_displacement_m"], pct(dp),
                f["equivalent_damping_ratio"], m["equivalent_damping_ratio"], pct(dz),
                pct_size(c["envelope_nrmse"]), pct(de)))
        n = len(signs["peak"])
        text += ("%s, seed by seed (differences: modal over full less one): the reduced run "
                 "is larger in the first peak in %d of %d seeds, in zeta_eq in %d of %d, in "
                 "the mean envelope in %d of %d.\n\n" % (
                     e["case"], sum(signs["peak"]), n, sum(signs["zeta"]), n,
                     sum(signs["envelope"]), n))
        text += "\n".join(lines) + "\n\n"

    fig, axes = plt.subplots(len(ctx.ensembles), 2, figsize=(13, 3.4 * len(ctx.ensembles)),
                             squeeze=False)
    for (ax, ratio), e in zip(axes, ctx.ensembles):
        header, data = curves[e["case"]]
        t = [r[0] for r in data]
        for k, name in enumerate(header):
            if name.startswith("a_") or name.startswith("b_"):
                ax.plot(t, [1e3 * r[k] for r in data], color="C1" if name[0] == "a" else "C0",
                        lw=0.4, alpha=0.4)
            if name.startswith("a_"):
                kb = header.index("b_" + name[2:])
                ratio.plot(t, [r[k] / r[kb] for r in data], color="C2", lw=0.5, alpha=0.5)
        ax.plot(t, [1e3 * r[2] for r in data], color="C0", lw=2.0,
                label="full, mean of %d" % e["size_b"])
        ax.plot(t, [1e3 * r[1] for r in data], "--", color="C1", lw=2.0,
                label="modal, mean of the same %d seeds" % e["size_a"])
        ratio.plot(t, [r[1] / r[2] for r in data], color="k", lw=2.0, label="means")
        ratio.axhline(1.0, color="k", ls=":", lw=0.8)
        ratio.set_ylabel("modal / full envelope")
        ratio.set_title("%s: each seed's pair (thin) and the means" % e["case"])
        ratio.legend()
        ax.set_yscale("log")
        ax.set_ylabel("cycle amplitude (mm)")
        ax.set_title("%s: cycle envelopes of each seed (thin) and their means" % e["case"])
        for a in (ax, ratio):
            a.set_xlabel("t (s)")
            a.grid(alpha=0.3, which="both")
        ax.legend()
    fig.tight_layout()
    text += "![](%s)\n" % ctx.figure(fig, "ensemble_envelopes.png")
    return text


def full_plate_costs(ctx):
    rows = ["| case | DOFs | nnz(L) | FEM step (us) | DEM steps a FEM step | FEM steps | "
            "factorise (s) | solves (s) | K du, M du (s) | plate (s) | impact phase (s) | "
            "basis (s) | plate set-up (s) | settle (s) | wall (s) |",
            "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | "
            "--- |"]
    for case in CASES:
        s = summary(ctx.full_runs[case])
        f = s.get("full_plate", {})
        p = s.get("phase_times_s", {})
        rows.append("| %s | %d | %d | %.2f | %d | %d | %.2f | %.1f | %.1f | %.1f | %.1f | %.1f | "
                    "%.1f | %.1f | %.1f |" % (
                        case, f.get("dofs", 0), f.get("nnz_factor", 0),
                        1e6 * f.get("fem_dt_s", 0.0), f.get("substeps", 0),
                        f.get("fem_steps", 0), f.get("factorise_s", 0.0), f.get("solve_s", 0.0),
                        f.get("matrix_vector_s", 0.0), s.get("plate_time_s", 0.0),
                        p.get("impact", 0.0), p.get("basis", 0.0), p.get("plate_setup", 0.0),
                        p.get("settle", 0.0), s["wall_time_s"]))
    return ("Where the full runs' time goes (the DEM and the output are the impact phase less "
            "the plate's share):\n\n" + "\n".join(rows) + "\n\n")


def study_mode_count(ctx):
    """fig8a_empty's reduced model with more and more plain modes against its full run."""
    case = "fig8a_empty"
    full = ctx.full_runs[case]
    duration = ctx.mode["duration"][case]
    window = min(ctx.mode["window"], duration)
    reference = summary(full)
    config = ctx.plain_modes_config(case, reference["rayleigh_alpha"], reference["rayleigh_beta"])
    counts, errors, peaks, walls = [], [], [], []
    for n in ctx.mode["mode_counts"]:
        modal = ctx.run(case, "modal", "%s-plain-%d" % (case, n), duration,
                        extra=["modes.count=%d" % n], config=config)
        c = ctx.compare(modal, full, window)
        counts.append(n)
        errors.append(c["nrmse"])
        peaks.append(c["peak_rel_diff"])
        walls.append(impact_seconds(summary(modal)))
    rows = ["| modes | NRMSE w | first peak | impact phase (s) |", "| --- | --- | --- | --- |"]
    rows += ["| %d | %s | %s | %.2f |" % (n, pct(e), pct(p), w)
             for n, e, p, w in zip(counts, errors, peaks, walls)]
    # "The error falls as modes are added": over the whole range, and never rising by more
    # than a tenth from one count to the next (the fitted metrics carry a little noise).
    falls = errors[-1] < errors[0] and all(b <= 1.1 * a for a, b in zip(errors, errors[1:]))
    ctx.checks.append(("%s error falls with the mode count %s" % (case, counts),
                       errors[-1], errors[0], False, falls))

    fig, ax = plt.subplots(figsize=(6, 4))
    ax.loglog(counts, [100 * e for e in errors], "o-", label="NRMSE of w")
    ax.loglog(counts, [100 * abs(p) for p in peaks], "s--", label="|first-peak difference|")
    ax.set_xlabel("modes")
    ax.set_ylabel("error against the full model (%)")
    ax.grid(alpha=0.3, which="both")
    ax.legend()
    ax.set_title("%s over %g s" % (case, window))
    image = ctx.figure(fig, "error_vs_modes.png")
    ctx.sections.append(("Plain mode count (%s, no enrichment)" % case,
                         "\n".join(rows) + "\n\n![](%s)\n" % image))


def study_fem_step(ctx):
    """The full model with its FEM step halved, against the default step; the DEM step halved
    with it where the half FEM step would be shorter than two DEM steps (the least a FEM step
    may be)."""
    case = "fig8a_empty"
    full = ctx.full_runs[case]
    s = summary(full)
    fem_dt = s["full_plate"]["fem_dt_s"]
    duration = min(ctx.mode["halving_duration"], ctx.mode["duration"][case])
    extra = ["time.full_dt=%.17g" % (fem_dt / 2), "time.full_impact_dt=%.17g" % (fem_dt / 2)]
    if fem_dt / 2 < 2 * s["dt_s"] * (1 - 1e-9):
        extra.append("time.dt=%.17g" % (fem_dt / 4))
    half = ctx.run(case, "full", "%s-full-half-step" % case, duration, extra=extra)
    c = ctx.compare(half, full, duration)
    sh = summary(half)
    ctx.check("%s: halving the FEM step (NRMSE)" % case, c["nrmse"], ctx.limits["halving_nrmse"])
    text = ("FEM step %.3f us (%d DEM steps) against %.3f us (%d), over %g s: NRMSE %s, first "
            "peak %s.\n" % (1e6 * fem_dt, s["full_plate"]["substeps"],
                            1e6 * sh["full_plate"]["fem_dt_s"], sh["full_plate"]["substeps"],
                            duration, pct(c["nrmse"]), pct(c["peak_rel_diff"])))
    ctx.sections.append(("Sub-cycling: the FEM step halved (%s)" % case, text))


def study_fem_step_particles(ctx):
    """With particles, the full model's seed ensembles at its default FEM step against those
    at the ensembles' step (paired), and the reduced model against each: whether the full
    reference has converged in its step where the bed rattles."""
    rows = ["| case | judged | reference | seeds | envelope NRMSE of means | chance alone | "
            "zeta_eq of means | chance alone |", "| --- | --- | --- | --- | --- | --- | --- | --- |"]
    for e in ctx.ensembles:
        case, window = e["case"], e["window"]
        seeds = ctx.seeds(case, ctx.full_seeds)
        coarse = [ctx.seed_run(case, "full", seed, COARSE_FEM_DT) for seed in seeds]
        fem_dt = summary(coarse[0])["full_plate"]["fem_dt_s"]
        fine_dt = summary(e["full_runs"][0])["full_plate"]["fem_dt_s"]
        label = {"coarse": "full, %.1f us" % (1e6 * fem_dt), "fine": "full, %.1f us" % (
            1e6 * fine_dt), "modal": "modal"}
        for judged, reference, a, b in (("coarse", "fine", coarse, e["full_runs"]),
                                        ("modal", "coarse", e["modal_runs"], coarse),
                                        ("modal", "fine", e["modal_runs"], e["full_runs"])):
            out = ctx.out / "runs" / ("compare-%s-%s-%s" % (case, judged, reference))
            c = ctx.compare(a[0], b[0], window, a[1:], b[1:], out=out, paired=True)["ensemble"]
            rows.append("| %s | %s | %s | %d | %s | %s | %s | %s |" % (
                case, label[judged], label[reference], len(b), pct_size(c["envelope_nrmse"]),
                pct_size(c["envelope_noise"]), pct(c["zeta_rel_diff"]),
                pct_size(c["zeta_noise"])))
    text = ("The seed ensembles of the cases with particles (paired by seed, over the "
            "ensemble window), the full model at the former default FEM step of 25 us and at "
            "the step the asserted ensembles use (`time.full_dt`'s default). A particle's contact with the container "
            "lasts 15-25 us; a FEM step as long responds to it only through the step's "
            "predicted mean load, the reduced model (a plate step of 2 us) within it.\n\n")
    ctx.sections.append(("The FEM step with particles", text + "\n".join(rows) + "\n"))


def study_impact(ctx):
    """The contact itself, undamped and damped, on the default mesh (validation/impact_study.py:
    its pairs, checks and figures). Not in --short: a coarse mesh has no band to truncate."""
    if ctx.short:
        return
    sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
    import impact_study  # noqa: E402

    args = argparse.Namespace(pdamp=ctx.pdamp, configs=ctx.configs, out=ctx.out,
                              reuse=ctx.reuse, env=ctx.env)
    lines, results = impact_study.study(args, list(impact_study.PAIRS))
    for label, value, limit in results:
        # impact_study's limits are inclusive; the report's are strict, a hair above them.
        ctx.check("impact: " + label, value, limit * (1 + 1e-12))
    ctx.sections.append(("The reduced model at the impact", "\n".join(lines) + "\n"))


STUDIES = [study_cases, study_mode_count, study_fem_step, study_fem_step_particles, study_impact]


def write_report(ctx, elapsed):
    lines = ["# Validation: reduced (modal) against full TET10 plate", "",
             "%s run of `validation/validate.py` (%s), %.0f s%s. Reduced runs are judged "
             "against the full run of the same case and DEM step (`pdamp compare MODAL FULL`)." % (
                 "Short (coarse mesh, short window)" if ctx.short else "Full-length",
                 " ".join("--set " + o for o in ctx.mode["overrides"]) or "configs as shipped",
                 elapsed, " (--reuse: the runs already in runs/ were kept)" if ctx.reuse else ""),
             "",
             "## Thresholds", "", "| check | value | limit | result |", "| --- | --- | --- | --- |"]
    for name, value, limit, at_least, passed in ctx.checks:
        shown = "n/a" if value is None or not math.isfinite(value) else "%.4g" % value
        lines.append("| %s | %s | %s %.4g | %s |" % (name, shown, ">=" if at_least else "<",
                                                     limit, "pass" if passed else "**FAIL**"))
    for title, text in ctx.sections:
        lines += ["", "## " + title, "", text]
    report = ctx.out / "report.md"
    tmp = report.with_suffix(".md.tmp")
    tmp.write_text("\n".join(lines) + "\n")
    tmp.replace(report)
    return report


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--pdamp", required=True)
    parser.add_argument("--configs", required=True)
    parser.add_argument("--out", required=True)
    parser.add_argument("--short", action="store_true", help="coarse mesh, short window")
    parser.add_argument("--seeds", type=int, default=None,
                        help="realisations (particle seeds) of each case with particles with "
                        "the full model (default: %d, --short %d)" % (LONG["seeds"],
                                                                      SHORT["seeds"]))
    parser.add_argument("--modal-seeds", type=int, default=None,
                        help="the same with the reduced model, at least --seeds (default: %d, "
                        "--short %d)" % (LONG["modal_seeds"], SHORT["modal_seeds"]))
    parser.add_argument("--launcher", default="",
                        help="runs the seed ensembles' sweep under this command, e.g. "
                        "\"mpirun -n 4\" or \"srun\" (default: on this machine)")
    parser.add_argument("--jobs", type=int, default=1,
                        help="worker threads of the ensembles' sweep, per rank (default 1)")
    parser.add_argument("--reuse", action="store_true",
                        help="reuse the runs already in OUT/runs (to redraw the report)")
    args = parser.parse_args()
    if not pathlib.Path(args.pdamp).is_file():
        print("validate: no pdamp at %s" % args.pdamp, file=sys.stderr)
        return 2
    ctx = Context(args)
    started = time.time()
    try:
        for study in STUDIES:
            study(ctx)
    except RuntimeError as error:
        print("validate: %s" % error, file=sys.stderr)
        return 1
    report = write_report(ctx, time.time() - started)
    failed = [c for c in ctx.checks if not c[4]]
    for name, value, limit, at_least, passed in ctx.checks:
        print("%-4s %s: %s (limit %s %g)" % ("ok" if passed else "FAIL", name,
                                              "n/a" if value is None else "%.4g" % value,
                                              ">=" if at_least else "<", limit))
    print("wrote %s" % report)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
