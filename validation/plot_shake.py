#!/usr/bin/env python3
"""Draws `pdamp shake` results: M'/M_p, M''/M_p and the loss factor eta = M''/M_p against Gamma,
one curve per frequency, with the seeds' 95 % intervals as error bars (shake_summary.csv).

    /usr/bin/python3 validation/plot_shake.py results/fig8b-shake [DIR ...] [--out FILE]
        [--references]

--references adds the inelastic bouncing ball model (validation/bouncing_ball.py) and the
published power laws of the inertial regime: M' ~ Gamma^-2 (Masmoudi et al. 2016, 3D beds),
M' ~ Gamma^-1 (the bouncing ball, 1D columns) and eta ~ Gamma^-1 (the universal curve,
Ferreyra et al. 2020), each drawn through the data's first point above Gamma = 2 so that the
slopes compare. Several folders are drawn side by side (a label per folder).
"""

import argparse
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import bouncing_ball  # noqa: E402

QUANTITIES = [
    ("apparent_mass_real_over_mp", "M' / M_p"),
    ("apparent_mass_imag_over_mp", "M'' / M_p"),
    ("loss_factor", "eta = M'' / M_p"),
]


def read_summary(folder):
    with open(os.path.join(folder, "shake_summary.csv")) as f:
        return list(csv.DictReader(f))


def by_frequency(rows):
    curves = {}
    for r in rows:
        curves.setdefault(float(r["frequency_hz"]), []).append(r)
    for f in curves:
        curves[f].sort(key=lambda r: float(r["gamma"]))
    return curves


def value(r, key):
    v = r.get(key, "")
    return float(v) if v not in ("", "nan") else math.nan


def draw(folders, out, references):
    fig, axes = plt.subplots(1, 3, figsize=(15, 4.5))
    gammas_all = []
    anchor = {}
    for folder in folders:
        label = os.path.basename(os.path.normpath(folder))
        for f, rows in sorted(by_frequency(read_summary(folder)).items()):
            g = [float(r["gamma"]) for r in rows]
            gammas_all += g
            for ax, (key, name) in zip(axes, QUANTITIES):
                mean = [value(r, key + "_mean") for r in rows]
                low = [value(r, key + "_ci95_low") for r in rows]
                high = [value(r, key + "_ci95_high") for r in rows]
                err = [[m - l if not math.isnan(l) else 0 for m, l in zip(mean, low)],
                       [h - m if not math.isnan(h) else 0 for m, h in zip(mean, high)]]
                ax.errorbar(g, mean, yerr=err, marker="o", capsize=3,
                            label=f"{label}, {f:g} Hz")
                for gi, mi in zip(g, mean):
                    if gi >= 2.0 and mi > 0 and key not in anchor:
                        anchor[key] = (gi, mi)
    if references and gammas_all:
        top = max(gammas_all)
        grid = [0.5 + 0.05 * k for k in range(int((top - 0.5) / 0.05) + 1)]
        ibbm = [bouncing_ball.apparent_mass(x, cycles=150, transient=50, ride_points=24)
                for x in grid]
        axes[0].plot(grid, [m[0] for m in ibbm], "k-", lw=0.8, label="inelastic bouncing ball")
        axes[1].plot(grid, [m[1] for m in ibbm], "k-", lw=0.8, label="inelastic bouncing ball")
        axes[2].plot(grid, [m[1] for m in ibbm], "k-", lw=0.8, label="inelastic bouncing ball")
        laws = {"apparent_mass_real_over_mp": [(-2, "Gamma^-2 (Masmoudi 2016)", "--"),
                                               (-1, "Gamma^-1 (IBBM)", ":")],
                "loss_factor": [(-1, "Gamma^-1 (universal curve)", "--")]}
        for ax, (key, _) in zip(axes, QUANTITIES):
            if key not in laws or key not in anchor:
                continue
            g0, m0 = anchor[key]
            xs = [x for x in grid if x >= g0 * 0.8]
            for k, text, style in laws[key]:
                ax.plot(xs, [m0 * (x / g0) ** k for x in xs], "g" + style, lw=1, label=text)
    for ax, (key, name) in zip(axes, QUANTITIES):
        ax.set_xlabel("Gamma = A w^2 / g")
        ax.set_ylabel(name)
        ax.axhline(0.0, color="0.7", lw=0.5)
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7)
    axes[0].axhline(1.0, color="0.7", lw=0.5)
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    print(f"wrote {out}")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("folders", nargs="+")
    parser.add_argument("--out", default=None, help="figure (default: FOLDER/shake.png)")
    parser.add_argument("--references", action="store_true")
    args = parser.parse_args()
    out = args.out or os.path.join(args.folders[0], "shake.png")
    draw(args.folders, out, args.references)


if __name__ == "__main__":
    main()
