#!/usr/bin/env bash
# Runs one example config end to end, coarse: a 3 ms impact phase after a short settling, on a
# 12 x 12 x 1 structured mesh with 12 modes where the case meshes the plate itself (a Gmsh
# case keeps its mesh). The run must complete, with a finite response and an energy ledger
# that closes to 1 % of the input, and its folder must hold what `pdamp run` writes.
# Usage: run_coarse.sh PDAMP CONFIG
set -u
pdamp=$1
config=$2
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
coarse=(--set time.duration=0.003 --set time.settle_time=0.02 --set output.vtk_interval=0)
if ! grep -q '^source = "gmsh"' "$config"; then
    coarse+=(--set mesh.nx=12 --set mesh.ny=12 --set mesh.nz=1 --set modes.count=12)
fi
"$pdamp" run "$config" "${coarse[@]}" --out "$work/run" --quiet || { echo "FAIL: exit $?"; exit 1; }
for file in case.toml summary.json timeseries.csv damping_per_cycle.csv; do
    [ -s "$work/run/$file" ] || { echo "FAIL: no $file"; exit 1; }
done
/usr/bin/env python3 - "$work/run/summary.json" <<'PY'
import json, math, sys
s = json.load(open(sys.argv[1]))
bad = []
if s["status"] != "completed":
    bad.append(f"status {s['status']}: {s.get('error')}")
if not math.isfinite(s["peak_displacement_m"] or float("nan")) or s["peak_displacement_m"] <= 0:
    bad.append(f"peak displacement {s['peak_displacement_m']}")
if s["energy"]["balance_relative_error"] > 0.01:
    bad.append(f"energy balance error {s['energy']['balance_relative_error']:.3g}")
print(f"{s['model']}: {s['particle_count']} particles, peak {s['peak_displacement_m']:.4g} m, "
      f"balance {s['energy']['balance_relative_error']:.2g}" + ("; FAIL: " + "; ".join(bad) if bad else ""))
sys.exit(1 if bad else 0)
PY
