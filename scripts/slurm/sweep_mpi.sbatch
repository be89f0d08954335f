#!/bin/bash
# A sweep as one MPI job under SLURM: rank 0 hands the cases out to every rank's threads
# (docs/cluster.md). Submit from the repository root:
#     sbatch scripts/slurm/sweep_mpi.sbatch configs/sweeps/fig5_mass_ratio.toml
# Resubmitting the same command after a failure or a time-out with --resume (SWEEP_RESUME=1)
# runs only the cases that did not complete.
#SBATCH --job-name=pdamp-sweep
#SBATCH --nodes=2
#SBATCH --ntasks-per-node=1
#SBATCH --cpus-per-task=16
#SBATCH --time=02:00:00
#SBATCH --output=pdamp-sweep-%j.out
set -euo pipefail

sweep=${1:?usage: sbatch sweep_mpi.sbatch SWEEP_CONFIG [OUT_DIR [PDAMP_ARGS...]]}
out=${2:-results/$(basename "$sweep" .toml)}
shift $(( $# < 2 ? $# : 2 ))  # what follows is passed to pdamp sweep (--set KEY=VALUE, ...)
pdamp=${PDAMP:-$PWD/build/release/bin/pdamp}
# The basis and bed caches on the shared file system, so every rank reads what rank 0 computed.
export PDAMP_CACHE_DIR=${PDAMP_CACHE_DIR:-$PWD/results/.cache}
resume=()
[ "${SWEEP_RESUME:-0}" = 1 ] && resume=(--resume)

srun "$pdamp" sweep "$sweep" --jobs "$SLURM_CPUS_PER_TASK" --out "$out" "${resume[@]}" "$@"
