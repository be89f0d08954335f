#!/usr/bin/env bash
# The SLURM scripts shipped in scripts/slurm/ (docs/cluster.md), without a scheduler: each is
# valid bash, its #SBATCH lines are well-formed options sbatch knows, and each runs a small
# sweep end to end as SLURM would run it (srun stood in for by a script that runs its command
# once, as a one-task step; the array's tasks one after the other, then --collect), giving
# the tables of a plain `pdamp sweep`.
# Usage: slurm_scripts.sh PDAMP SOURCE_DIR
set -u
pdamp=$1
source_dir=$2
scripts="$source_dir/scripts/slurm"
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"

known="job-name nodes ntasks ntasks-per-node cpus-per-task time output array dependency mem"
for script in "$scripts"/*.sbatch; do
    bash -n "$script" || fail "$script: not valid bash"
    [ "$(head -1 "$script")" = "#!/bin/bash" ] || fail "$script: sbatch needs a #! line first"
    grep -q '^#SBATCH' "$script" || fail "$script: no #SBATCH line"
    while read -r line; do
        option=${line#\#SBATCH }
        [[ $option =~ ^--([a-z-]+)=([^[:space:]]+)$ ]] || { fail "$script: '$line'"; continue; }
        [[ " $known " == *" ${BASH_REMATCH[1]} "* ]] || fail "$script: unknown option $option"
    done < <(grep '^#SBATCH' "$script")
    # sbatch stops reading #SBATCH lines at the first command.
    first_command=$(grep -n -v -E '^(#|$)' "$script" | head -1 | cut -d: -f1)
    last_option=$(grep -n '^#SBATCH' "$script" | tail -1 | cut -d: -f1)
    [ "$last_option" -lt "$first_command" ] || fail "$script: #SBATCH after a command"
done

cat > "$work/tiny.toml" <<TOML
base = "$source_dir/configs/default.toml"
seeds = [1, 2]
[vary]
"particles.mass_ratio" = [0.05, 0.1]
TOML
coarse=(--set mesh.nx=10 --set mesh.ny=10 --set mesh.nz=1 --set modes.count=12
        --set time.duration=0.01 --set time.settle_time=0.05)
without_wall_time() {
    awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i ~ /wall_time/) c[i] = 1 }
             { for (i in c) $i = ""; print }' OFS=, "$1"
}
"$pdamp" sweep "$work/tiny.toml" "${coarse[@]}" --quiet --jobs 1 --out "$work/plain" ||
    fail "the plain sweep exited $?"

mkdir -p "$work/bin"
printf '#!/bin/bash\nexec "$@"\n' > "$work/bin/srun"
chmod +x "$work/bin/srun"
(cd "$work" && PATH="$work/bin:$PATH" PDAMP="$pdamp" SLURM_CPUS_PER_TASK=2 \
    bash "$scripts/sweep_mpi.sbatch" "$work/tiny.toml" "$work/mpi" "${coarse[@]}" --quiet) ||
    fail "sweep_mpi.sbatch exited $?"
cmp -s <(without_wall_time "$work/plain/sweep.csv") <(without_wall_time "$work/mpi/sweep.csv") ||
    fail "sweep_mpi.sbatch gave another sweep.csv"

for task in 0 1 2 3; do
    (cd "$work" && PDAMP="$pdamp" SLURM_ARRAY_TASK_ID=$task \
        bash "$scripts/sweep_array.sbatch" "$work/tiny.toml" "$work/array" "${coarse[@]}") ||
        fail "sweep_array.sbatch task $task exited $?"
done
"$pdamp" sweep "$work/tiny.toml" "${coarse[@]}" --collect --out "$work/array" >/dev/null ||
    fail "--collect after the array exited $?"
for table in sweep.csv sweep_summary.csv; do
    cmp -s <(without_wall_time "$work/plain/$table") <(without_wall_time "$work/array/$table") ||
        fail "the array's $table differs from the plain sweep's"
done

finish slurm_scripts
