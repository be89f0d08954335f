#!/bin/bash
# A sweep as a SLURM job array, one case per task, no MPI (docs/cluster.md). Submit from the
# repository root with one task per case, then gather the tables when all have ended:
#     pdamp=build/release/bin/pdamp; sweep=configs/sweeps/fig5_mass_ratio.toml
#     n=$($pdamp sweep $sweep --list | sed -n 's/^\([0-9]*\) cases.*/\1/p')
#     job=$(sbatch --parsable --array=0-$((n - 1)) scripts/slurm/sweep_array.sbatch $sweep)
#     sbatch --dependency=afterany:$job --wrap "$pdamp sweep $sweep --collect"
# A sweep with a precision target plans its seeds as results come: run it as one MPI job
# (sweep_mpi.sbatch) instead.
#SBATCH --job-name=pdamp-case
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
#SBATCH --time=00:30:00
#SBATCH --output=pdamp-case-%A_%a.out
set -euo pipefail

sweep=${1:?usage: sbatch --array=0-N sweep_array.sbatch SWEEP_CONFIG [OUT_DIR [PDAMP_ARGS...]]}
out=${2:-results/$(basename "$sweep" .toml)}
shift $(( $# < 2 ? $# : 2 ))  # what follows is passed to pdamp sweep (--set KEY=VALUE, ...)
pdamp=${PDAMP:-$PWD/build/release/bin/pdamp}
# Tasks share the caches: the first to need a basis or a bed computes it, the others wait for
# its lock and read it.
export PDAMP_CACHE_DIR=${PDAMP_CACHE_DIR:-$PWD/results/.cache}

"$pdamp" sweep "$sweep" --case "$SLURM_ARRAY_TASK_ID" --out "$out" --quiet "$@"
