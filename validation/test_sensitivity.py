#!/usr/bin/env python3
"""sensitivity.py against answers of a known law.

A Latin hypercube sweep file over three inputs crossed with two bases, and a sweep.csv whose
damping ratios follow a linear law of the inputs plus seed noise: the regression must find
each effect within its interval, call significant only the inputs the law uses, and put the
input that zeroes the difference where the law does. A Morris sweep file with a noiseless
law must give its elementary effects exactly.

    /usr/bin/python3 validation/test_sensitivity.py
"""

import csv
import json
import os
import subprocess
import sys
import tempfile

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
RANGES = {"restitution.copper-copper": (0.5, 0.9, ""),
          "friction_kinetic.copper-copper": (0.1, 0.35, ""),
          "container.mass": (30.0, 120.0, "g")}


def write_sweep(folder, combine, extra):
    with open(os.path.join(folder, "box.toml"), "w") as f:
        f.write('[container]\nmass = "60 g"\n[particles]\nmaterial = "copper"\n')
    with open(os.path.join(folder, "cylinder.toml"), "w") as f:
        f.write('[container]\nmass = "60 g"\n[particles]\nmaterial = "copper"\n')
    with open(os.path.join(folder, "materials.toml"), "w") as f:
        f.write('[restitution]\ncopper-copper = 0.75\n[friction_kinetic]\ncopper-copper = 0.3\n')
    path = os.path.join(folder, "sweep.toml")
    with open(path, "w") as f:
        f.write(f'combine = "{combine}"\n{extra}\nseeds = [1, 2, 3]\n[ranges]\n')
        for key, (lo, hi, unit) in RANGES.items():
            f.write(f'"{key}" = ["{lo} {unit}", "{hi} {unit}"]\n' if unit else
                    f'"{key}" = [{lo}, {hi}]\n')
        f.write('[vary]\nbase = ["box.toml", "cylinder.toml"]\n')
    return path


def write_results(folder, design, law, noise_sd, rng):
    """sweep.csv: design point d slowest, then the base, then the seed, as pdamp orders them."""
    out = os.path.join(folder, "results")
    os.makedirs(out, exist_ok=True)
    keys = list(RANGES)
    header = keys + ["base", "particles.seed", "equivalent_damping_ratio", "status", "case"]
    case = 0
    with open(os.path.join(out, "sweep.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(header)
        for u in design:
            for base in ("box.toml", "cylinder.toml"):
                for seed in (1, 2, 3):
                    values = []
                    for k, key in enumerate(keys):
                        lo, hi, unit = RANGES[key]
                        v = lo + u[k] * (hi - lo)
                        values.append(f"{v} {unit}" if unit else f"{v}")
                    y = law(np.array(u), base) + noise_sd * rng.standard_normal()
                    w.writerow(values + [base, seed, y, "completed", case])
                    case += 1
    return out


def run(sweep, results, *extra):
    subprocess.run([sys.executable, os.path.join(HERE, "sensitivity.py"), sweep, results,
                    "--difference", "base", *extra], check=True, stdout=subprocess.DEVNULL)
    with open(os.path.join(results, "sensitivity.json")) as f:
        return json.load(f)


def effects(answer):
    return {e["input"]: e for e in answer["effects"]}


def main():
    rng = np.random.default_rng(3)
    failures = []

    def check(ok, what):
        if not ok:
            failures.append(what)

    # The box gains 0.02 over the restitution's range, both lose 0.01 over the mass's; the
    # cylinder damps 0.01 more: the difference box - cylinder = -0.01 + 0.02 u_e, zero at
    # u_e = 0.5, restitution 0.7.
    def law(u, base):
        y = 0.08 - 0.01 * u[2]
        return y + 0.02 * u[0] if base == "box.toml" else y + 0.01

    with tempfile.TemporaryDirectory() as tmp:
        sweep = write_sweep(tmp, "lhs", "samples = 40")
        design = (np.argsort(rng.random((40, 3)), axis=0) + rng.random((40, 3))) / 40
        report = run(sweep, write_results(tmp, design, law, 0.003, rng))
        box, cylinder, difference = report["answers"]
        truth = {"box": [0.02, 0.0, -0.01], "cylinder": [0.0, 0.0, -0.01],
                 "difference": [0.02, 0.0, 0.0]}
        # Within 4 standard errors of the law (a 95 % interval misses 1 time in 20, and these
        # are nine of them); an effect of the law, ten standard errors or more, is significant.
        for name, answer in (("box", box), ("cylinder", cylinder), ("difference", difference)):
            for key, true in zip(RANGES, truth[name]):
                e = effects(answer)[key]
                se = (e["ci95_high"] - e["ci95_low"]) / 2 / 1.98
                check(abs(e["effect"] - true) < 4 * se,
                      f"{name} {key}: {e['effect']:.4f} +- {se:.4f} against the law's {true}")
                check(true == 0.0 or e["significant"], f"{name} {key}: not significant")
        zeros = {z["input"]: z for z in difference["nominal"]["zeroed_by"]}
        z = zeros.get("restitution.copper-copper")
        check(z and abs(z["value"] - 0.7) < 0.03 and z["inside_range"], f"zeroed at {zeros}")
        # The nominal inputs (0.75, 0.3, 60 g) read from the bases and materials.toml.
        nominal = -0.01 + 0.02 * (0.75 - 0.5) / 0.4
        n = difference["nominal"]
        check(n["ci95_low"] <= nominal <= n["ci95_high"], f"at nominal {n} vs {nominal}")
        check(abs(difference["seed_sd"] - 0.003 * 2 ** 0.5) < 0.0015,
              f"seed sd {difference['seed_sd']} of the differences")

    with tempfile.TemporaryDirectory() as tmp:
        sweep = write_sweep(tmp, "morris", "trajectories = 4")
        # Four trajectories of four points on the 4-level grid, one input per step by 2/3.
        design = []
        for start, order in (([0, 0, 0], [0, 1, 2]), ([1, 2, 0], [2, 0, 1]),
                             ([3, 3, 3], [1, 2, 0]), ([0, 1, 2], [0, 2, 1])):
            level = list(start)
            design.append([l / 3 for l in level])
            for k in order:
                level[k] += 2 if level[k] < 2 else -2
                design.append([l / 3 for l in level])
        report = run(sweep, write_results(tmp, design, law, 0.0, rng))
        box, _, difference = report["answers"]
        for key, true in zip(RANGES, [0.02, 0.0, -0.01]):
            e = effects(box)[key]
            check(e["r"] == 4 and abs(e["mu"] - true) < 1e-12 and abs(e["mu_star"] - abs(true))
                  < 1e-12, f"morris box {key}: {e}")
        check(abs(effects(difference)["container.mass"]["mu"]) < 1e-12, "morris difference")

    print("\n".join(failures) if failures else "sensitivity: every check passed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
