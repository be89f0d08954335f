#!/usr/bin/python3
"""Wall time of a 24-case sweep on 1, 2 and 3 MPI ranks, and an estimate for 64.

Usage (the `mpi_scaling` target runs it):
    /usr/bin/python3 validation/mpi_scaling.py --pdamp build/release/bin/pdamp \\
        --configs configs --out build/release/mpi_scaling [--ranks 1 2 3] [--jobs 1]

Runs one sweep (fig8b's damper at 6 mass ratios x 4 particle seeds, on a coarse plate over a
short window, so that a case costs seconds) with `pdamp sweep --jobs J` alone and under
`mpirun -n N` for each N of --ranks, each from an empty cache, and checks that every run
gives the same sweep.csv (wall times aside). From the one-rank run it takes the per-case
costs (sweep.csv's wall_time_s) and the serial part (the wall time less their sum: start-up
and the basis, computed once before the cases start). The scheduler hands the cases out
costliest first, so on W workers the sweep should take the serial part plus the LPT makespan
on W of the costs measured in that run (a case slows when ranks share cores); the measured
wall time less that, over the cases, is the scheduler's overhead per case (messages, idle
gaps, MPI start-up). The 64-rank figure is that model with the measured costs and overhead.
Writes OUT/mpi_scaling.md and OUT/mpi_scaling.png; exits 1 when the runs' results differ.
"""

import argparse
import csv
import heapq
import os
import pathlib
import shutil
import subprocess
import sys
import time

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

COARSE = ["mesh.nx=10", "mesh.ny=10", "mesh.nz=1", "modes.count=12", "time.duration=0.05",
          "time.settle_time=0.05"]
MASS_RATIOS = ["5 %", "10 %", "15 %", "20 %", "25 %", "30 %"]
SEEDS = [1, 2, 3, 4]
ESTIMATE_RANKS = 64


def write_sweep(configs, out):
    path = out / "sweep.toml"
    path.write_text(
        'description = "mpi_scaling.py: fig8b at 6 mass ratios x 4 seeds, coarse plate"\n'
        'combine = "grid"\nseeds = [%s]\nbase = "%s"\n\n[vary]\n"particles.mass_ratio" = [%s]\n'
        % (", ".join(str(s) for s in SEEDS), configs / "fig8b.toml",
           ", ".join('"%s"' % m for m in MASS_RATIOS)))
    return path


def run_sweep(pdamp, sweep, folder, ranks, jobs):
    """Runs the sweep on RANKS ranks (no mpirun for one) from an empty cache: wall seconds."""
    shutil.rmtree(folder, ignore_errors=True)
    command = [str(pdamp), "sweep", str(sweep), "--out", str(folder / "results"), "--jobs",
               str(jobs), "--quiet"]
    for override in COARSE:
        command += ["--set", override]
    if ranks > 1:
        command = ["mpirun", "--allow-run-as-root", "--oversubscribe", "-n", str(ranks)] + command
    env = dict(os.environ, PDAMP_CACHE_DIR=str(folder / "cache"))
    env.setdefault("OMPI_MCA_btl_vader_single_copy_mechanism", "none")
    started = time.monotonic()
    result = subprocess.run(command, env=env, capture_output=True, text=True)
    wall = time.monotonic() - started
    if result.returncode != 0:
        raise RuntimeError("%s exited %d:\n%s" % (" ".join(command), result.returncode,
                                                   result.stderr))
    print("%d rank(s) x %d thread(s): %.1f s" % (ranks, jobs, wall), flush=True)
    return wall


def rows(folder):
    with open(folder / "results" / "sweep.csv") as handle:
        return list(csv.DictReader(handle))


def without_wall_times(table):
    return [{k: v for k, v in r.items() if "wall" not in k} for r in table]


def makespan(costs, workers):
    """Longest-processing-time-first list scheduling of COSTS on WORKERS, as rank 0 hands the
    cases out (Graham 1969: within 4/3 of the optimum)."""
    loads = [0.0] * min(workers, len(costs))
    heapq.heapify(loads)
    for cost in sorted(costs, reverse=True):
        heapq.heappush(loads, heapq.heappop(loads) + cost)
    return max(loads)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--pdamp", required=True)
    parser.add_argument("--configs", required=True)
    parser.add_argument("--out", required=True)
    parser.add_argument("--ranks", type=int, nargs="+", default=[1, 2, 3])
    parser.add_argument("--jobs", type=int, default=1, help="threads per rank (default 1)")
    args = parser.parse_args()
    pdamp = pathlib.Path(args.pdamp).resolve()
    if not pdamp.is_file() or 1 not in args.ranks or min(args.ranks) < 1:
        print("mpi_scaling: needs --pdamp and --ranks including 1", file=sys.stderr)
        return 2
    if max(args.ranks) > 1 and shutil.which("mpirun") is None:
        print("mpi_scaling: no mpirun on PATH", file=sys.stderr)
        return 2
    out = pathlib.Path(args.out).resolve()
    out.mkdir(parents=True, exist_ok=True)
    sweep = write_sweep(pathlib.Path(args.configs).resolve(), out)
    load_before = os.getloadavg()[0]
    walls = {n: run_sweep(pdamp, sweep, out / ("ranks-%d" % n), n, args.jobs)
             for n in sorted(args.ranks)}
    load_after = os.getloadavg()[0]

    reference = rows(out / "ranks-1")
    same = {n: without_wall_times(rows(out / ("ranks-%d" % n))) == without_wall_times(reference)
            for n in walls}
    # Each run's own per-case costs: on a shared or oversubscribed machine a case slows with
    # its neighbours, and the model should charge that to the costs, not to the scheduler.
    run_costs = {n: [float(r["wall_time_s"]) for r in rows(out / ("ranks-%d" % n))]
                 for n in walls}
    costs = run_costs[1]
    cases = len(costs)
    serial = max(walls[1] - makespan(costs, args.jobs), 0.0)
    predicted = {n: serial + makespan(run_costs[n], n * args.jobs) for n in walls}
    overhead = {n: (walls[n] - predicted[n]) / cases for n in walls}
    per_case = max(overhead[n] for n in walls if n > 1) if len(walls) > 1 else 0.0
    estimate = serial + makespan(costs, ESTIMATE_RANKS * args.jobs) + per_case * cases

    cores = os.cpu_count()
    lines = ["# Sweep on MPI ranks: wall time against ranks", "",
             "`validation/mpi_scaling.py`: %d cases (fig8b at %d mass ratios x %d seeds, %s), "
             "%d thread(s) per rank, each run from an empty cache, on a machine of %d cores "
             "(load average %.1f before, %.1f after)%s." % (
                 cases, len(MASS_RATIOS), len(SEEDS), " ".join("--set " + o for o in COARSE),
                 args.jobs, cores, load_before, load_after,
                 "; runs with more workers than cores are oversubscribed: their ranks share "
                 "the cores, so they measure the scheduler, not a speed-up" if
                 max(walls) * args.jobs > cores else ""),
             "", "Per-case cost (one rank, sweep.csv's wall_time_s): mean %.2f s, min %.2f s, max %.2f s, sum %.1f s; "
             "serial part %.1f s." % (sum(costs) / cases, min(costs), max(costs), sum(costs),
                                       serial), "",
             "| ranks | wall (s) | speed-up | sum of case costs (s) | LPT model (s) | "
             "overhead per case (s) | files as one rank's |",
             "| --- | --- | --- | --- | --- | --- | --- |"]
    for n in sorted(walls):
        lines.append("| %d | %.1f | %.2f | %.1f | %.1f | %+.3f | %s |" % (
            n, walls[n], walls[1] / walls[n], sum(run_costs[n]), predicted[n], overhead[n],
            "same" if same[n] else "**differ**"))
    lines += ["", "Estimate for %d ranks of %d thread(s): %.1f s (serial %.1f s + the costliest "
              "case %.1f s + %d cases x %.3f s overhead), a speed-up of %.1f on this sweep; "
              "past as many workers as cases the costliest case bounds it." % (
                  ESTIMATE_RANKS, args.jobs, estimate, serial, max(costs), cases, per_case,
                  walls[1] / estimate), ""]
    report = out / "mpi_scaling.md"
    tmp = report.with_suffix(".md.tmp")
    tmp.write_text("\n".join(lines))
    tmp.replace(report)

    fig, ax = plt.subplots(figsize=(5, 3.5))
    ranks = sorted(walls)
    ax.plot(ranks, [walls[n] for n in ranks], "o-", label="measured")
    ax.plot(ranks, [predicted[n] for n in ranks], "s--", label="LPT model")
    ax.plot(ranks, [walls[1] / n for n in ranks], ":", label="ideal")
    ax.set_xlabel("ranks")
    ax.set_ylabel("wall time (s)")
    ax.set_xticks(ranks)
    ax.legend()
    fig.savefig(out / "mpi_scaling.png", dpi=110, bbox_inches="tight")
    print("wrote %s" % report)
    return 0 if all(same.values()) else 1


if __name__ == "__main__":
    try:
        sys.exit(main())
    except RuntimeError as error:
        print("mpi_scaling: %s" % error, file=sys.stderr)
        sys.exit(1)
