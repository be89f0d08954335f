#!/usr/bin/env python3
"""The speed figures pdamp quotes, measured now on this machine, into benchmarks.md.

Runs the Google Benchmark programs of tests/bench (the DEM step on settled beds and a shaken
layer, the modal plate's step, the offline stage, a whole surrogate case once its table
exists) and times the two commands users wait on: `pdamp run configs/default.toml` (its
impact phase and the plate's share of it, from summary.json) and `pdamp modes
configs/plate_bare.toml`; `--only study` times the study a user waits on longest, the fig5
sweep of 7 lambdas x 10 seeds with `--jobs 2` from an empty cache (basis and beds computed),
once, its wall and CPU seconds. Each figure is the median of
--repetitions runs, and the report says what the machine was doing (its load average), since
a busy machine's figures are not comparable with an idle one's: compare builds in one run of
this script, not against numbers written down earlier.

    cmake --build --preset release --target benchmarks      # build/release/benchmarks/
    /usr/bin/python3 validation/benchmarks.py --build build/release --out /tmp/bench --only dem
"""

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

# Each program, the benchmarks of it the report shows, and the counters it keeps.
PROGRAMS = {
    "dem": ("tests/bench/dem/bench_dem", "BM_", ["particle_steps/s", "coordination"]),
    "modal_plate": ("tests/bench/plate/bench_modal_plate", "BM_", []),
    "offline": ("tests/bench/modal/bench_modal", "BM_PlateBare", []),
    "surrogate": ("tests/bench/sim/bench_surrogate", "BM_",
                  ["impact_ms", "table_ms", "basis_ms", "table_build_s"]),
}


def run_benchmark(binary, name_filter, repetitions):
    """The program's medians over the repetitions: {name: {"real_time", "time_unit", counters}}."""
    with tempfile.NamedTemporaryFile(suffix=".json") as out:
        subprocess.run([binary, f"--benchmark_filter={name_filter}",
                        f"--benchmark_repetitions={repetitions}",
                        "--benchmark_report_aggregates_only=true",
                        f"--benchmark_out={out.name}", "--benchmark_out_format=json"],
                       check=True, stdout=subprocess.DEVNULL)
        report = json.load(open(out.name))
    medians = {}
    for b in report["benchmarks"]:
        if b.get("aggregate_name", "median") == "median":
            medians[b.get("run_name", b["name"])] = b
    return medians


def time_command(command, repetitions, cache_dir):
    """Median wall seconds of the command, and the summary.json of its last run if it wrote one."""
    seconds, summary = [], None
    for _ in range(repetitions):
        with tempfile.TemporaryDirectory() as out:
            start = time.monotonic()
            subprocess.run(command + ["--out", out, "--quiet"], check=True,
                           env=dict(os.environ, PDAMP_CACHE_DIR=cache_dir))
            seconds.append(time.monotonic() - start)
            path = Path(out) / "summary.json"
            if path.exists():
                summary = json.load(open(path))
    return statistics.median(seconds), summary


def time_fig5_study(pdamp, configs):
    """Wall and CPU seconds of the fig5 sweep, 7 lambdas x 10 seeds, --jobs 2, empty cache."""
    lambdas = ", ".join(f'"{p} %"' for p in range(0, 35, 5))
    with tempfile.TemporaryDirectory() as work:
        sweep = Path(work) / "fig5_ten_seeds.toml"
        sweep.write_text(f'base = "{configs / "fig5_lambda_15.toml"}"\n'
                         f"seeds = [{', '.join(str(s) for s in range(1, 11))}]\n"
                         f'[vary]\n"particles.mass_ratio" = [{lambdas}]\n')
        before, start = os.times(), time.monotonic()
        subprocess.run([str(pdamp), "sweep", str(sweep), "--jobs", "2", "--out",
                        str(Path(work) / "out"), "--quiet"], check=True,
                       env=dict(os.environ, PDAMP_CACHE_DIR=str(Path(work) / "cache")))
        wall, after = time.monotonic() - start, os.times()
    return {"cases": 70, "jobs": 2, "wall_s": wall,
            "cpu_s": (after.children_user + after.children_system)
            - (before.children_user + before.children_system)}


def git_describe(source):
    try:
        return subprocess.run(["git", "-C", str(source), "describe", "--always", "--dirty"],
                              capture_output=True, text=True, check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return "unknown"


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--build", type=Path, required=True, help="a release build folder")
    parser.add_argument("--source", type=Path, default=Path(__file__).resolve().parent.parent)
    parser.add_argument("--out", type=Path, required=True)
    parser.add_argument("--repetitions", type=int, default=3)
    parser.add_argument("--only", choices=sorted(PROGRAMS) + ["commands", "study"],
                        action="append",
                        help="measure only these (repeatable); default all")
    args = parser.parse_args()
    wanted = set(args.only or list(PROGRAMS) + ["commands", "study"])
    args.out.mkdir(parents=True, exist_ok=True)
    load_before = os.getloadavg()[0]
    results = {"commit": git_describe(args.source), "cores": os.cpu_count(), "benchmarks": {}}
    lines = ["# pdamp speed, measured", ""]

    for key, (binary, name_filter, counters) in PROGRAMS.items():
        if key not in wanted:
            continue
        medians = run_benchmark(str(args.build / binary), name_filter, args.repetitions)
        results["benchmarks"][key] = medians
        lines += [f"## {key} (`{binary}`)", "", "| benchmark | median time | "
                  + " | ".join(counters) + (" |" if counters else ""),
                  "| --- | --- |" + " --- |" * len(counters)]
        for name, b in medians.items():
            cells = [f"{b[c]:.3g}" if c in b else "" for c in counters]
            lines.append(f"| {name} | {b['real_time']:.4g} {b['time_unit']} | "
                         + " | ".join(cells) + (" |" if cells else ""))
        lines.append("")

    if "commands" in wanted:
        pdamp = str(args.build / "bin/pdamp")
        configs = args.source / "configs"
        with tempfile.TemporaryDirectory() as cache:
            # The first run fills the cache (basis, settled bed): the figures are of cached runs,
            # as a user's second run of a case is.
            time_command([pdamp, "run", str(configs / "default.toml")], 1, cache)
            run_s, summary = time_command([pdamp, "run", str(configs / "default.toml")],
                                          args.repetitions, cache)
            modes_s, _ = time_command([pdamp, "modes", str(configs / "plate_bare.toml")],
                                      args.repetitions, cache)
        impact_s = summary["phase_times_s"]["impact"]
        results["commands"] = {"run_default_s": run_s, "impact_phase_s": impact_s,
                               "plate_time_share": summary["plate_time_share"],
                               "particle_steps_per_s": summary["particle_steps_per_s"],
                               "modes_plate_bare_s": modes_s}
        lines += ["## Commands", "", "| command | median wall time |", "| --- | --- |",
                  f"| `pdamp run configs/default.toml` (cached basis and bed) | {run_s:.2f} s "
                  f"(impact phase {impact_s:.2f} s, plate {100 * summary['plate_time_share']:.1f} %, "
                  f"{summary['particle_steps_per_s']:.3g} particle-steps/s) |",
                  f"| `pdamp modes configs/plate_bare.toml` | {modes_s:.2f} s |", ""]

    if "study" in wanted:
        study = time_fig5_study(args.build / "bin/pdamp", args.source / "configs")
        results["study"] = study
        lines += ["## Study", "", "| study | wall time | CPU time |", "| --- | --- | --- |",
                  f"| fig5, 7 lambdas x 10 seeds, `pdamp sweep --jobs 2`, empty cache | "
                  f"{study['wall_s']:.0f} s | {study['cpu_s']:.0f} s |", ""]

    load_after = os.getloadavg()[0]
    results["load_average"] = [load_before, load_after]
    lines[1:1] = ["", f"Commit {results['commit']}, {results['cores']} cores, load average "
                  f"{load_before:.1f} before and {load_after:.1f} after; medians of "
                  f"{args.repetitions} repetitions. Figures from a busy machine are not "
                  "comparable with an idle one's."]
    (args.out / "benchmarks.md").write_text("\n".join(lines) + "\n")
    (args.out / "benchmarks.json").write_text(json.dumps(results, indent=2) + "\n")
    print(f"wrote {args.out / 'benchmarks.md'}")


if __name__ == "__main__":
    sys.exit(main())
