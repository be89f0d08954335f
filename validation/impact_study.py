#!/usr/bin/python3
"""The reduced model at the ball's impact against the full TET10 model.

Usage:
    /usr/bin/python3 validation/impact_study.py --pdamp build/ci/bin/pdamp --configs configs \\
        --out DIR [--reuse] [--only NAME ...]

Runs the bare plate (plate_bare) and the empty container under the impact point (fig8a_empty)
with both plate models on the same DEM step of 2.5 us, output every step, elastic contact
(restitution.acrylic-steel = 1), each without damping and with the default Rayleigh damping,
and fig8a_empty with mass-proportional damping only (alpha = 14.57 1/s: 1.5 % at mode 1,
beta = 0) over 0.2 s. For each pair it measures what the impact is judged on: the contact
force over the first contact (impact_force_n; NRMSE over the full model's contact, peak,
duration), the ball's speed after it, whether the contact splits, the first centre peak and the
centre displacement's NRMSE over 20 ms (or the whole run). Where nothing damps the ringing the
full model steps at 5 us throughout (CONVERGED_FULL), not at its default 25 us. Writes
DIR/impact_study.md (a table per case and the thresholds) and DIR/figures/impact_*.png; exits 1 when a threshold fails.

Thresholds (undamped, elastic): force NRMSE <= 5 %, peak within 5 %, duration within 10 %,
speed after within 0.03 m/s (bare plate) or 3 % (fig8a_empty), first peak within 2 %, centre
NRMSE <= 3 % over 20 ms; alpha only: centre NRMSE <= 2 % over 0.2 s, first peak within 1 %.
The default-damped pairs are reported; their thresholds are validate.py's.
"""

import argparse
import csv
import json
import math
import pathlib
import subprocess
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ELASTIC = ["restitution.acrylic-steel=1.0", "time.dt=2.5e-6", "time.output_interval=2.5e-6"]
UNDAMPED = ["damping.zeta=[0.0,0.0]"]
# Mass-proportional damping only: 1.5 % at mode 1, beta = 0. The case gives its damping as
# zeta and zeta_modes, which alpha and beta cannot override: the run takes a copy of the case
# with its [damping] replaced (damped_copy).
ALPHA_ONLY = {"alpha": 14.57, "beta": 0.0}
# The full model's step where nothing damps the 1-4 kHz the impact leaves ringing: its default
# 25 us (trapezoidal: a period error of (w h)^2 / 12, 0.8 % at 2 kHz) puts the undamped bare
# plate's centre 13 % NRMSE off its own 5 us run over 20 ms; at 5 us it is converged there.
CONVERGED_FULL = ["time.full_dt=5e-6"]

# name: (case, overrides, duration_s, window over which the centre NRMSE is taken, thresholds,
# the full model's own overrides)
UNDAMPED_LIMITS = {"force_nrmse": 0.05, "peak_force": 0.05, "duration": 0.10,
                   "first_peak": 0.02, "w_nrmse": 0.03}
PAIRS = {
    "plate_bare-undamped": ("plate_bare", ELASTIC + UNDAMPED, 0.02, 0.02,
                            dict(UNDAMPED_LIMITS, speed_after_m_s=0.03), CONVERGED_FULL),
    "fig8a_empty-undamped": ("fig8a_empty", ELASTIC + UNDAMPED, 0.02, 0.02,
                             dict(UNDAMPED_LIMITS, speed_after_rel=0.03), CONVERGED_FULL),
    "plate_bare-default": ("plate_bare", ELASTIC, 0.02, 0.02, {}, []),
    "fig8a_empty-default": ("fig8a_empty", ELASTIC, 0.02, 0.02, {}, []),
    # The long run at the case's own DEM step: 0.2 s at 2.5 us would cost the full model half an
    # hour; the contact is judged above, the ringing here.
    "fig8a_empty-alpha": ("fig8a_empty", ["time.output_interval=2.5e-5"], 0.2, 0.2,
                          {"first_peak": 0.01, "w_nrmse": 0.02}, CONVERGED_FULL),
}


# The pairs whose [damping] is replaced rather than overridden.
DAMPING = {"fig8a_empty-alpha": ALPHA_ONLY}


def damped_copy(args, case, damping):
    """The case's config with its [damping] table replaced by `damping`, its materials file
    named by an absolute path so that the copy reads from anywhere."""
    lines, table = [], ""
    for line in (args.configs / f"{case}.toml").read_text().splitlines():
        stripped = line.strip()
        if stripped.startswith("["):
            table = stripped
            lines.append(line)
            if table == "[damping]":
                lines += [f"{key} = {value!r}" for key, value in damping.items()]
            continue
        if table != "[damping]":
            lines.append(line)
    first_table = next(i for i, l in enumerate(lines) if l.strip().startswith("["))
    lines.insert(first_table, f'materials_file = "{(args.configs / "materials.toml").resolve()}"')
    path = args.out / "runs" / f"{case}-damping-{'-'.join(map(str, damping.values()))}.toml"
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text("\n".join(lines) + "\n")
    return path


def run(args, name, model):
    case, overrides, duration, _, _, full_only = PAIRS[name]
    if model == "full":
        overrides = overrides + full_only
    out = args.out / "runs" / f"impact-{name}-{model}"
    if args.reuse and (out / "summary.json").exists():
        return out
    config = (damped_copy(args, case, DAMPING[name]) if name in DAMPING
              else args.configs / f"{case}.toml")
    cmd = [str(args.pdamp), "run", str(config), "--model", model,
           "--out", str(out), "--quiet", "--set", f"time.duration={duration}"]
    for o in overrides:
        cmd += ["--set", o]
    print(" ".join(cmd), flush=True)
    subprocess.run(cmd, check=True, env=args.env)
    return out


def load(folder):
    with open(folder / "timeseries.csv") as f:
        rows = list(csv.DictReader(f))
    summary = json.loads((folder / "summary.json").read_text())
    col = lambda k: [float(r[k]) for r in rows]  # noqa: E731
    return {"t": col("t_s"), "w": col("w_center_m"), "F": col("impact_force_n"),
            "summary": summary}


def nrmse(judged, reference):
    n = min(len(judged), len(reference))
    err = sum((judged[i] - reference[i]) ** 2 for i in range(n)) / n
    ref = sum(x * x for x in reference[:n]) / n
    return math.sqrt(err / ref) if ref > 0 else float("nan")


def first_peak(s):
    """The largest downward centre displacement before 4.5 ms (the first half-period)."""
    end = next(i for i, t in enumerate(s["t"]) if t > 0.0045)
    return min(s["w"][:end])


def contact_window(s):
    """Output rows of the first contact: from its first nonzero force to the last before zero."""
    on = [f > 0.0 for f in s["F"]]
    i0 = on.index(True)
    i1 = next((i for i in range(i0, len(on)) if not on[i]), len(on))
    return i0, i1


def measure(full, modal, window_s):
    fc = full["summary"]["impact_contacts"]
    mc = modal["summary"]["impact_contacts"]
    i0, i1 = contact_window(full)
    j0, j1 = contact_window(modal)
    n = min(len(full["F"]), len(modal["F"]))
    force_nrmse = nrmse([modal["F"][i] for i in range(i0, min(i1, n))],
                        [full["F"][i] for i in range(i0, min(i1, n))])
    dt = full["t"][1] - full["t"][0]
    rows = int(round(window_s / dt)) + 1

    def splits(contacts):
        # A second touch within 1 ms of the first contact's end: the contact came apart.
        return len(contacts) > 1 and contacts[1]["start_s"] - (
            contacts[0]["start_s"] + contacts[0]["duration_s"]) < 1e-3

    return {
        "full": fc[0], "modal": mc[0],
        "force_nrmse": force_nrmse,
        "peak_force": mc[0]["peak_force_n"] / fc[0]["peak_force_n"] - 1.0,
        "duration": mc[0]["duration_s"] / fc[0]["duration_s"] - 1.0,
        "speed_after": mc[0]["speed_after_m_s"] - fc[0]["speed_after_m_s"],
        "split_full": splits(fc), "split_modal": splits(mc),
        "first_peak_full": first_peak(full), "first_peak_modal": first_peak(modal),
        "first_peak": first_peak(modal) / first_peak(full) - 1.0,
        "w_nrmse": nrmse(modal["w"][:rows], full["w"][:rows]),
        "balance": modal["summary"]["energy"]["balance_relative_error"],
        "truncated_band_j": modal["summary"]["energy"].get("truncated_band_j", 0.0),
        "windows": ((i0, i1), (j0, j1)),
    }


def checks(name, m, limits):
    out = []
    for key in ("force_nrmse", "peak_force", "duration", "first_peak", "w_nrmse"):
        if key in limits:
            out.append((f"{name} {key}", abs(m[key]), limits[key]))
    if "speed_after_m_s" in limits:
        out.append((f"{name} speed after (m/s)", abs(m["speed_after"]), limits["speed_after_m_s"]))
    if "speed_after_rel" in limits:
        out.append((f"{name} speed after (rel.)",
                    abs(m["speed_after"] / m["full"]["speed_after_m_s"]), limits["speed_after_rel"]))
    return out


def figure(args, name, full, modal, m):
    fig, (a, b) = plt.subplots(1, 2, figsize=(11, 3.8))
    (i0, i1), (j0, j1) = m["windows"]
    lo, hi = min(i0, j0), max(i1, j1)
    pad = (hi - lo) // 4 + 1
    for s, label in ((full, "full"), (modal, "reduced")):
        sl = slice(max(lo - pad, 0), hi + pad)
        a.plot([t * 1e6 for t in s["t"][sl]], s["F"][sl], label=label)
        end = next((i for i, t in enumerate(s["t"]) if t > 0.02), len(s["t"]))
        b.plot([t * 1e3 for t in s["t"][:end]], [w * 1e3 for w in s["w"][:end]], label=label,
               lw=0.8)
    a.set_xlabel("t (us)")
    a.set_ylabel("contact force (N)")
    a.legend()
    b.set_xlabel("t (ms)")
    b.set_ylabel("centre displacement (mm)")
    b.legend()
    fig.suptitle(name)
    fig.tight_layout()
    (args.out / "figures").mkdir(parents=True, exist_ok=True)
    fig.savefig(args.out / "figures" / f"impact_{name}.png", dpi=110)
    plt.close(fig)


def study(args, names):
    """Runs (or, with args.reuse, keeps) the pairs `names`; returns the report's markdown lines
    and the checks as (label, value, limit), each passing when value <= limit."""
    lines = ["# The reduced model at the impact against the full model", "",
             "Elastic contact, both models on one DEM step; contact from impact_force_n.", "",
             "| pair | peak force full / reduced (N) | contact full / reduced (us) | force NRMSE "
             "| speed after full / reduced (m/s) | split full / reduced | first peak full / "
             "reduced (mm) | first peak | centre NRMSE | balance | truncated band (J) |",
             "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
    results = []
    for name in names:
        full_dir, modal_dir = run(args, name, "full"), run(args, name, "modal")
        full, modal = load(full_dir), load(modal_dir)
        m = measure(full, modal, PAIRS[name][3])
        figure(args, name, full, modal, m)
        f, r = m["full"], m["modal"]
        lines.append(
            f"| {name} | {f['peak_force_n']:.0f} / {r['peak_force_n']:.0f} "
            f"| {f['duration_s'] * 1e6:.0f} / {r['duration_s'] * 1e6:.0f} "
            f"| {m['force_nrmse'] * 100:.1f} % "
            f"| {f['speed_after_m_s']:+.3f} / {r['speed_after_m_s']:+.3f} "
            f"| {'yes' if m['split_full'] else 'no'} / {'yes' if m['split_modal'] else 'no'} "
            f"| {m['first_peak_full'] * 1e3:.4f} / {m['first_peak_modal'] * 1e3:.4f} "
            f"| {m['first_peak'] * 100:+.2f} % | {m['w_nrmse'] * 100:.2f} % "
            f"| {m['balance']:.1e} | {m['truncated_band_j']:.2e} |")
        results += checks(name, m, PAIRS[name][4])
        if m["split_modal"] and not m["split_full"]:
            results.append((f"{name} the reduced contact splits", 1.0, 0.0))
        results.append((f"{name} energy balance", m["balance"], 2e-4))
    lines.append("")
    lines += [f"![{n}](figures/impact_{n}.png)" for n in names]
    return lines, results


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("--pdamp", type=pathlib.Path, required=True)
    p.add_argument("--configs", type=pathlib.Path, required=True)
    p.add_argument("--out", type=pathlib.Path, required=True)
    p.add_argument("--reuse", action="store_true", help="keep runs already made")
    p.add_argument("--only", nargs="*", choices=list(PAIRS), help="these pairs alone")
    args = p.parse_args()
    args.env = None
    lines, results = study(args, args.only or list(PAIRS))
    lines += ["", "| check | value | limit | |", "| --- | --- | --- | --- |"]
    failed = 0
    for label, value, limit in results:
        ok = value <= limit
        failed += not ok
        lines.append(f"| {label} | {value:.4g} | {limit:.4g} | {'ok' if ok else 'FAIL'} |")
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / "impact_study.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()
