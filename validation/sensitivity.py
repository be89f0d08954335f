#!/usr/bin/env python3
"""Each assumed input's effect on a sweep's answers, with its 95 % interval.

Reads a sweep over [ranges] (combine = "lhs" or "morris", docs/interface.md) and its results
folder, and gives, for the equivalent damping ratio of each combination of the [vary] lists
(a container, a material) and, with --difference KEY, for the difference between the two
values of that varied key at the same design point and seed:

  lhs     a linear regression on the inputs scaled to [0, 1] over their ranges, fitted to the
          seed mean of every design point: each input's effect is the change of the answer
          from the low to the high end of its range, with its 95 % Student t interval over the
          residual scatter of the points' seed means (a point's seeds share its misfit), and
          its standardised coefficient (SRC: effect x sd(x) / sd(y)), its p value and Holm's
          adjusted p over the answer's inputs (significant below 0.05); the fit's R^2 and its
          residual scatter beside the seeds' own scatter at a point.
          With a difference, the model's difference at the nominal inputs (the base cases'
          own values) with its interval, and for each input whose effect is significant the
          value that would make the difference vanish, the others nominal (a linear
          extrapolation: said so when outside the range).
  morris  the elementary effects of each trajectory's steps on the seed mean of each point,
          per full range: mu (mean), mu* (mean absolute value), sigma (spread), and mu's 95 %
          interval over the trajectories (Morris 1991; Campolongo et al. 2007).

Writes sensitivity.md, sensitivity.json and sensitivity.png in --out (default: the results
folder).

    /usr/bin/python3 validation/sensitivity.py configs/sweeps/sensitivity_shape.toml \
        results/sensitivity_shape --difference base
"""

import argparse
import csv
import json
import math
import os
import re
import sys
import tomllib

import numpy as np
from scipy import stats

METRIC = "equivalent_damping_ratio"
FRICTION_TABLES = ("restitution", "friction_static", "friction_kinetic")


def quantity(text):
    """(number, unit) of a TOML value: 0.75 -> (0.75, ""), "60 g" -> (60.0, "g")."""
    if isinstance(text, (int, float)):
        return float(text), ""
    match = re.fullmatch(r"\s*([-+0-9.eE]+)\s*(.*?)\s*", str(text))
    if not match:
        raise ValueError(f"not a quantity: {text!r}")
    return float(match.group(1)), match.group(2)


class Sweep:
    """The sweep file: its ranges, [vary] lists and seeds per point."""

    def __init__(self, path):
        self.path = path
        with open(path, "rb") as f:
            self.toml = tomllib.load(f)
        self.combine = self.toml.get("combine", "grid")
        if self.combine not in ("lhs", "morris"):
            sys.exit(f"{path}: combine = \"{self.combine}\": a sensitivity needs \"lhs\" or "
                     "\"morris\" over [ranges]")
        self.ranges = {}
        for key, (low, high) in flatten(self.toml["ranges"]).items():
            (lo, unit), (hi, _) = quantity(low), quantity(high)
            self.ranges[key] = (lo, hi, unit)
        self.vary = flatten(self.toml.get("vary", {}))
        precision = "target_ci" in self.toml
        seeds = self.toml.get("seeds", [])
        self.seeds_per_point = (self.toml.get("max_seeds", len(seeds)) if precision
                                else max(1, len(seeds)))
        self.combinations = math.prod(len(v) for v in self.vary.values()) if self.vary else 1

    def folder(self):
        return os.path.dirname(os.path.abspath(self.path))

    def nominal(self, key, vary_values):
        """The base case's own value of a range key, in the range's unit; None if not found."""
        base = vary_values.get("base", self.toml.get("base"))
        if base is None:
            return None
        case_path = os.path.normpath(os.path.join(self.folder(), base))
        with open(case_path, "rb") as f:
            case = tomllib.load(f)
        for k, v in vary_values.items():
            if k != "base":
                set_dotted(case, k, v)
        for k, v in flatten(self.toml.get("set", {})).items():
            set_dotted(case, k, v)
        value = lookup(case, key)
        if value is None and key.split(".")[0] in FRICTION_TABLES:
            library = os.path.join(os.path.dirname(case_path),
                                   case.get("materials_file", "materials.toml"))
            with open(library, "rb") as f:
                value = lookup(tomllib.load(f), key)
        if value is None:
            return None
        number, unit = quantity(value)
        return number if unit == self.ranges[key][2] else None


def flatten(table, prefix=""):
    out = {}
    for name, value in table.items():
        key = f"{prefix}{name}"
        if isinstance(value, dict):
            out.update(flatten(value, key + "."))
        else:
            out[key] = value
    return out


def lookup(table, key):
    head, _, rest = key.partition(".")
    if head in FRICTION_TABLES:
        pair = table.get(head, {})
        a, _, b = rest.partition("-")
        return pair.get(f"{a}-{b}", pair.get(f"{b}-{a}"))
    node = table
    for part in key.split("."):
        if not isinstance(node, dict) or part not in node:
            return None
        node = node[part]
    return node


def set_dotted(table, key, value):
    parts = key.split(".")
    for part in parts[:-1]:
        table = table.setdefault(part, {})
    table[parts[-1]] = value


def load_runs(sweep, results):
    """Completed runs: the inputs scaled to [0, 1], the [vary] values, seed, design point."""
    runs = []
    with open(os.path.join(results, "sweep.csv")) as f:
        for row in csv.DictReader(f):
            if row["status"] != "completed" or row[METRIC] == "":
                continue
            x = []
            for key, (lo, hi, _) in sweep.ranges.items():
                x.append((quantity(row[key])[0] - lo) / (hi - lo))
            point = int(row["case"]) // sweep.seeds_per_point
            runs.append({"x": np.array(x), "vary": {k: row[k] for k in sweep.vary},
                         "seed": row.get("particles.seed", ""), "point": point,
                         "design_point": point // sweep.combinations,
                         "y": float(row[METRIC])})
    if not runs:
        sys.exit(f"{results}/sweep.csv: no completed run with an {METRIC}")
    return runs


def group_label(vary):
    return ", ".join(f"{k} = {os.path.basename(v) if k == 'base' else v}"
                     for k, v in vary.items()) or "all"


def outputs(sweep, runs, difference):
    """(label, rows) per answer: the metric of each [vary] combination, then the difference."""
    groups = {}
    for run in runs:
        groups.setdefault(tuple(run["vary"].items()), []).append(run)
    answers = [(group_label(dict(k)), v, dict(k)) for k, v in groups.items()]
    if difference:
        values = sweep.vary.get(difference)
        if values is None or len(values) != 2:
            sys.exit(f"--difference {difference}: needs a [vary] key with two values")
        a, b = (str(v) for v in values)
        by_key = {}
        for run in runs:
            rest = tuple((k, v) for k, v in run["vary"].items() if k != difference)
            by_key.setdefault((rest, run["design_point"], run["seed"]), {})[
                run["vary"][difference]] = run
        diffs = []
        for (rest, _, _), pair in sorted(by_key.items(), key=lambda kv: str(kv[0])):
            if a in pair and b in pair:
                diffs.append({"x": pair[a]["x"], "y": pair[a]["y"] - pair[b]["y"],
                              "design_point": pair[a]["design_point"], "seed": pair[a]["seed"],
                              "vary": dict(rest)})
        label = (f"difference {os.path.basename(a) if difference == 'base' else a} minus "
                 f"{os.path.basename(b) if difference == 'base' else b}")
        nominal_vary = [{difference: a}, {difference: b}]
        answers.append((label, diffs, nominal_vary))
    return answers


def holm(p_values):
    """Holm's step-down adjustment: significant when below 0.05, the family of an answer's
    inputs kept at a 5 % chance of any false effect (with k inputs, 95 % intervals alone
    would show one in 20 k of no effect as significant)."""
    order = np.argsort(p_values)
    m = len(p_values)
    adjusted = [0.0] * m
    running = 0.0
    for rank, k in enumerate(order):
        running = max(running, min(1.0, (m - rank) * p_values[k]))
        adjusted[k] = running
    return adjusted


def point_means(rows):
    """The seed mean of the answer at each design point (and [vary] combination)."""
    by_point = {}
    for r in rows:
        by_point.setdefault((r["design_point"], tuple(r["vary"].items())), []).append(r)
    return [{"x": rs[0]["x"], "y": float(np.mean([r["y"] for r in rs])), "seeds": len(rs)}
            for _, rs in sorted(by_point.items(), key=lambda kv: str(kv[0]))]


def regression(rows, names):
    """OLS of the points' seed means on [1, x]: each input's effect over its range, its
    interval, SRC, fit quality. On means, not runs: where the answer is not linear in the
    inputs the misfit is shared by a point's seeds, and treating them as independent
    would claim twice the runs the design has."""
    seeds_sd = replicate_sd(rows)
    rows = point_means(rows)
    X = np.column_stack([np.ones(len(rows))] + [[r["x"][k] for r in rows]
                                                 for k in range(len(names))])
    y = np.array([r["y"] for r in rows])
    n, p = X.shape
    if n <= p:
        return None
    coef, *_ = np.linalg.lstsq(X, y, rcond=None)
    residual = y - X @ coef
    dof = n - p
    s2 = residual @ residual / dof
    cov = s2 * np.linalg.inv(X.T @ X)
    t = stats.t.ppf(0.975, dof)
    se = np.sqrt(np.diag(cov))
    sd_y = y.std(ddof=1)
    p_values = [2 * stats.t.sf(abs(coef[k + 1] / se[k + 1]), dof) for k in range(len(names))]
    adjusted = holm(p_values)
    effects = []
    for k, name in enumerate(names):
        b, h = coef[k + 1], t * se[k + 1]
        effects.append({"input": name, "effect": b, "ci95_low": b - h, "ci95_high": b + h,
                        "p_value": p_values[k], "p_holm": adjusted[k],
                        "significant": bool(adjusted[k] < 0.05),
                        "src": b * X[:, k + 1].std(ddof=1) / sd_y if sd_y > 0 else 0.0})
    ss_tot = ((y - y.mean()) ** 2).sum()
    return {"n": n, "dof": dof, "coef": coef, "cov": cov, "t": t, "effects": effects,
            "r2": 1 - (residual @ residual) / ss_tot if ss_tot > 0 else 0.0,
            "residual_sd": math.sqrt(s2), "seed_sd": seeds_sd, "mean": y.mean(),
            "seeds_per_point": float(np.mean([r["seeds"] for r in rows]))}


def replicate_sd(rows):
    """The seeds' own scatter at a design point, pooled over points (pure error)."""
    by_point = {}
    for r in rows:
        by_point.setdefault((r["design_point"], tuple(r["vary"].items())), []).append(r["y"])
    ss, dof = 0.0, 0
    for ys in by_point.values():
        if len(ys) > 1:
            ss += ((np.array(ys) - np.mean(ys)) ** 2).sum()
            dof += len(ys) - 1
    return math.sqrt(ss / dof) if dof else None


def at_nominal(fit, sweep, x0, names, zeroing):
    """The model at the nominal inputs and, for a difference (`zeroing`), the value of each
    significant input that makes it vanish."""
    v = np.concatenate([[1.0], x0])
    d0 = float(v @ fit["coef"])
    h0 = fit["t"] * math.sqrt(v @ fit["cov"] @ v)
    zeros = []
    for k, e in enumerate(fit["effects"]):
        if not (zeroing and e["significant"]):
            continue
        u = x0[k] - d0 / e["effect"]
        lo, hi, unit = sweep.ranges[names[k]]
        zeros.append({"input": names[k], "value": lo + u * (hi - lo), "unit": unit,
                      "inside_range": bool(0.0 <= u <= 1.0)})
    result = {"at_nominal": d0, "ci95_low": d0 - h0, "ci95_high": d0 + h0}
    if zeroing:
        result["zeroed_by"] = zeros
    return result


def morris(rows, names):
    """Elementary effects per full range, from the seed means of a trajectory's points."""
    k = len(names)
    means = {}
    for r in rows:
        means.setdefault(r["design_point"], []).append(r)
    point_x = {d: rs[0]["x"] for d, rs in means.items()}
    point_y = {d: np.mean([r["y"] for r in rs]) for d, rs in means.items()}
    effects = {name: [] for name in names}
    for d in sorted(point_y):
        if d % (k + 1) == 0 or d - 1 not in point_y:
            continue
        step = point_x[d] - point_x[d - 1]
        changed = int(np.argmax(np.abs(step)))
        effects[names[changed]].append((point_y[d] - point_y[d - 1]) / step[changed])
    out = []
    for name in names:
        ee = np.array(effects[name])
        r = len(ee)
        mu = ee.mean() if r else float("nan")
        sigma = ee.std(ddof=1) if r > 1 else float("nan")
        h = stats.t.ppf(0.975, r - 1) * sigma / math.sqrt(r) if r > 1 else float("nan")
        out.append({"input": name, "r": r, "mu": mu, "mu_star": np.abs(ee).mean() if r else
                    float("nan"), "sigma": sigma, "ci95_low": mu - h, "ci95_high": mu + h,
                    "significant": bool(r > 1 and abs(mu) > h)})
    return out


def fmt(v, digits=4):
    return "n/a" if v is None or (isinstance(v, float) and math.isnan(v)) else f"{v:.{digits}f}"


def range_text(sweep, name):
    lo, hi, unit = sweep.ranges[name]
    return f"[{lo:g}, {hi:g}]{' ' + unit if unit else ''}"


def analyse(sweep, runs, difference):
    names = list(sweep.ranges)
    report = {"sweep": sweep.path, "design": sweep.combine, "runs": len(runs),
              "inputs": {n: list(sweep.ranges[n]) for n in names}, "answers": []}
    for label, rows, vary in outputs(sweep, runs, difference):
        answer = {"answer": label, "rows": len(rows)}
        if sweep.combine == "lhs":
            fit = regression(rows, names)
            if fit is None:
                answer["error"] = f"{len(rows)} runs for {len(names) + 1} coefficients"
            else:
                answer.update({k: fit[k] for k in ("n", "dof", "r2", "residual_sd", "seed_sd",
                                                   "seeds_per_point", "mean", "effects")})
                nominal = nominal_inputs(sweep, vary, names)
                if nominal is not None:
                    answer["nominal"] = at_nominal(fit, sweep, nominal, names,
                                                   zeroing=isinstance(vary, list))
        else:
            answer["effects"] = morris(rows, names)
        report["answers"].append(answer)
    return report


def nominal_inputs(sweep, vary, names):
    """The scaled nominal inputs; a difference's two cases must agree on those they share."""
    cases = vary if isinstance(vary, list) else [vary]
    x0 = []
    for name in names:
        values = [sweep.nominal(name, c) for c in cases]
        known = [v for v in values if v is not None]
        if not known:
            return None
        lo, hi, _ = sweep.ranges[name]
        x0.append((known[0] - lo) / (hi - lo))
    return np.array(x0)


def write_markdown(sweep, report, path):
    lines = [f"# Sensitivity: {os.path.basename(sweep.path)}", "",
             f"{report['design']} design over {len(sweep.ranges)} inputs, {report['runs']} "
             f"completed runs. Effects are the change of the answer from the low to the high end "
             f"of each input's range, with their 95 % intervals. Latin hypercube: "
             f"*significant* when Holm's adjusted p over the answer's inputs is below 0.05 "
             f"(an interval alone excludes zero for one input in 20 of no effect); Morris: "
             f"when mu's interval excludes zero.", ""]
    for a in report["answers"]:
        lines.append(f"## {a['answer']} ({METRIC})")
        lines.append("")
        if "error" in a:
            lines += [f"Not fitted: {a['error']}.", ""]
            continue
        if report["design"] == "lhs":
            seeds = a["seeds_per_point"]
            floor = a["seed_sd"] / math.sqrt(seeds) if a["seed_sd"] is not None else None
            lines.append(f"{a['rows']} runs at {a['n']} points (seed means fitted), mean "
                         f"{fmt(a['mean'])}, R^2 = {a['r2']:.2f}; residual sd of a point's "
                         f"mean {fmt(a['residual_sd'])}, where the seeds' own scatter alone "
                         f"would give {fmt(floor)} (sd {fmt(a['seed_sd'])} over "
                         f"{seeds:.0f} seeds)" + (": the excess is what a line in the "
                                                  "inputs does not capture." if floor is not None
                                                  and a["residual_sd"] > floor else "."))
            lines += ["", "| input | range | effect | 95 % interval | SRC | p | p (Holm) | |",
                      "| --- | --- | --- | --- | --- | --- | --- | --- |"]
            for e in sorted(a["effects"], key=lambda e: -abs(e["effect"])):
                lines.append(f"| `{e['input']}` | {range_text(sweep, e['input'])} | "
                             f"{e['effect']:+.4f} | [{e['ci95_low']:+.4f}, {e['ci95_high']:+.4f}]"
                             f" | {e['src']:+.2f} | {e['p_value']:.2g} | {e['p_holm']:.2g} | "
                             f"{'significant' if e['significant'] else ''} |")
            if "nominal" in a:
                n = a["nominal"]
                lines += ["", f"At the nominal inputs the model gives {n['at_nominal']:+.4f} "
                          f"[{n['ci95_low']:+.4f}, {n['ci95_high']:+.4f}]."]
                for z in n.get("zeroed_by", []):
                    where = "inside its range" if z["inside_range"] else \
                        "outside its range (a linear extrapolation)"
                    lines.append(f"- `{z['input']}` = {z['value']:.4g}{' ' + z['unit'] if z['unit'] else ''}"
                                 f" would make it vanish, the others nominal: {where}.")
                if "zeroed_by" in n and not n["zeroed_by"]:
                    lines.append("- No input's effect is significant: none can be said to make it "
                                 "vanish at this precision.")
        else:
            lines += ["| input | range | trajectories | mu | 95 % interval of mu | mu* | sigma | |",
                      "| --- | --- | --- | --- | --- | --- | --- | --- |"]
            for e in sorted(a["effects"], key=lambda e: -abs(e["mu_star"])):
                lines.append(f"| `{e['input']}` | {range_text(sweep, e['input'])} | {e['r']} | "
                             f"{fmt(e['mu'])} | [{fmt(e['ci95_low'])}, {fmt(e['ci95_high'])}] | "
                             f"{fmt(e['mu_star'])} | {fmt(e['sigma'])} | "
                             f"{'significant' if e['significant'] else ''} |")
        lines.append("")
    with open(path, "w") as f:
        f.write("\n".join(lines))


def plot(report, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    answers = [a for a in report["answers"] if "effects" in a]
    fig, axes = plt.subplots(1, len(answers), figsize=(4.5 * len(answers), 4.2), sharey=True,
                             squeeze=False)
    key = "effect" if report["design"] == "lhs" else "mu"
    for ax, a in zip(axes[0], answers):
        names = [e["input"] for e in a["effects"]]
        mid = np.array([e[key] for e in a["effects"]])
        lo = mid - np.array([e["ci95_low"] for e in a["effects"]])
        hi = np.array([e["ci95_high"] for e in a["effects"]]) - mid
        ypos = np.arange(len(names))
        ax.errorbar(mid, ypos, xerr=[lo, hi], fmt="o", capsize=3)
        ax.axvline(0.0, color="grey", lw=0.8)
        ax.set_yticks(ypos, names, fontsize=7)
        ax.set_title(a["answer"], fontsize=8)
        ax.set_xlabel(f"effect on zeta_eq over the range (95 % CI)", fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("sweep", help="the sweep file (combine = \"lhs\" or \"morris\")")
    parser.add_argument("results", help="its results folder (sweep.csv)")
    parser.add_argument("--difference", metavar="KEY",
                        help="a [vary] key of two values: also their difference per run pair")
    parser.add_argument("--out", help="where to write (default: the results folder)")
    args = parser.parse_args()
    sweep = Sweep(args.sweep)
    runs = load_runs(sweep, args.results)
    report = analyse(sweep, runs, args.difference)
    out = args.out or args.results
    os.makedirs(out, exist_ok=True)
    write_markdown(sweep, report, os.path.join(out, "sensitivity.md"))
    with open(os.path.join(out, "sensitivity.json") + ".tmp", "w") as f:
        json.dump(report, f, indent=1, default=lambda o: o.tolist() if hasattr(o, "tolist")
                  else float(o))
    os.replace(os.path.join(out, "sensitivity.json") + ".tmp",
               os.path.join(out, "sensitivity.json"))
    plot(report, os.path.join(out, "sensitivity.png"))
    print(open(os.path.join(out, "sensitivity.md")).read())


if __name__ == "__main__":
    main()
