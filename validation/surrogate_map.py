#!/usr/bin/env python3
"""Draws the surrogate's design map (configs/sweeps/surrogate_map.toml): zeta_eq over cavity
height x lambda at the drop nearest 0.99 m (fig8b's), and over lambda x drop height at each
cavity height; prints the cases, their impact phases' total and the tables' build times.

    /usr/bin/python3 validation/surrogate_map.py results/surrogate_map [--out FILE]
"""

import argparse
import csv
import glob
import json
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

HEIGHT = "container.inner_height"
LAMBDA = "particles.mass_ratio"
DROP = "impactor.drop_height"
UNITS = {"mm": 1e-3, "m": 1.0, "%": 1e-2, "": 1.0}


def si(text):
    """A sweep.csv value ("8.5 mm", "20 %", "0.99 m" or a bare number) in SI."""
    number, _, unit = text.strip().partition(" ")
    return float(number) * UNITS[unit]


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("folder")
    p.add_argument("--out", default=None)
    args = p.parse_args()
    with open(os.path.join(args.folder, "sweep.csv")) as f:
        rows = [r for r in csv.DictReader(f) if r["status"] == "completed"]
    heights = sorted({si(r[HEIGHT]) for r in rows})
    lambdas = sorted({si(r[LAMBDA]) for r in rows})
    drops = sorted({si(r[DROP]) for r in rows})
    zeta = {(si(r[HEIGHT]), si(r[LAMBDA]), si(r[DROP])):
            100 * float(r["equivalent_damping_ratio"] or "nan") for r in rows}
    impact_s, tables = 0.0, {}
    for s in glob.glob(os.path.join(args.folder, "case-*", "summary.json")):
        with open(s) as f:
            j = json.load(f)
        impact_s += j["phase_times_s"].get("impact", 0.0)
        info = j.get("surrogate", {})
        tables[info.get("table_path")] = info.get("table_build_s", 0.0)
    drop = min(drops, key=lambda d: abs(d - 0.99))
    fig, axes = plt.subplots(1, 1 + len(heights), figsize=(4.2 * (1 + len(heights)), 4))
    ax = axes[0]
    grid = [[zeta.get((h, lam, drop), float("nan")) for lam in lambdas] for h in heights]
    image = ax.pcolormesh([100 * lam for lam in lambdas], [1e3 * h for h in heights], grid,
                          shading="nearest", cmap="viridis")
    fig.colorbar(image, ax=ax, label="zeta_eq (%)")
    ax.set_xlabel("lambda (%)")
    ax.set_ylabel("cavity height (mm)")
    ax.set_title(f"drop {drop:.2f} m")
    for ax, h in zip(axes[1:], heights):
        grid = [[zeta.get((h, lam, d), float("nan")) for lam in lambdas] for d in drops]
        image = ax.pcolormesh([100 * lam for lam in lambdas], drops, grid, shading="nearest",
                              cmap="viridis")
        fig.colorbar(image, ax=ax, label="zeta_eq (%)")
        ax.set_xlabel("lambda (%)")
        ax.set_ylabel("drop height (m)")
        ax.set_title(f"cavity {1e3 * h:.1f} mm")
    fig.suptitle(f"surrogate design map: {len(rows)} cases, impact phases {impact_s:.1f} s in all, "
                 f"{len(tables)} tables built in {sum(tables.values()):.0f} s")
    fig.tight_layout()
    out = args.out or os.path.join(args.folder, "surrogate_map.png")
    fig.savefig(out, dpi=100)
    print(f"{len(rows)} cases; impact phases {impact_s:.2f} s in all "
          f"({1e3 * impact_s / max(len(rows), 1):.1f} ms per case); {len(tables)} tables, "
          f"built in {sum(tables.values()):.0f} s; wrote {out}")


if __name__ == "__main__":
    main()
