#!/usr/bin/env bash
# pdamp sweep on MPI ranks (study/sweep_mpi.hpp), oversubscribed on this machine:
# - `mpirun -n 3` and `-n 2` give the files of `--jobs 1` on one machine, bit for bit
#   (sweep.csv and sweep_summary.csv but for wall times, every case's timeseries.csv,
#   summary.json but for run_by and timings), with the cases spread over the ranks and each
#   basis and bed computed once (rank 0 prepares the bases; two cases of one bed never settle
#   it at once);
# - a rank killed mid-way under plain mpirun (which then stops the job) leaves the finished
#   rows, and `--resume` completes the sweep to the same files;
# - under `mpirun --enable-recovery` the other ranks finish, the dead rank's case is an
#   interrupted row, and `--resume` reruns only that one.
# Usage: mpi_sweep.sh PDAMP CONFIG_DIR
set -u
pdamp=$1
configs=$2
command -v mpirun >/dev/null || { echo "no mpirun: skipped"; exit 77; }
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
# Containers often forbid the cross-memory attach of Open MPI's shared-memory transport.
export OMPI_MCA_btl_vader_single_copy_mechanism=none
mpi=(mpirun --allow-run-as-root --oversubscribe)
loud=(--set mesh.nx=10 --set mesh.ny=10 --set mesh.nz=1 --set modes.count=12
      --set time.duration=0.02 --set time.settle_time=0.05)
coarse=("${loud[@]}" --quiet)
# The sweeps that lose a rank run cases 25 times longer, so that the rank is killed inside a
# case however fast the machine is; their reference is a local sweep of the same cases.
long_loud=("${loud[@]}" --set time.duration=0.5)
long=("${long_loud[@]}" --quiet)
# Two damping values share each settled bed: 4 beds for 8 cases.
cat > "$work/sw.toml" <<TOML
combine = "grid"
seeds = [1, 2]
[vary]
"particles.mass_ratio" = ["10 %", "20 %"]
"damping.zeta" = [[0.01, 0.01], [0.02, 0.02]]
base = ["$configs/fig8b.toml"]
TOML

same_files() {  # same_files A B: the two sweep folders hold the same results
    /usr/bin/python3 - "$1" "$2" <<'PY'
import csv, filecmp, glob, json, os, sys
a, b = sys.argv[1:3]
bad = []
def rows(path):
    return [{k: v for k, v in r.items() if "wall" not in k} for r in csv.DictReader(open(path))]
for table in ("sweep.csv", "sweep_summary.csv"):
    if rows(f"{a}/{table}") != rows(f"{b}/{table}"):
        bad.append(table)
skip = {"run_by", "wall_time_s", "phase_times_s", "plate_time_s", "plate_time_share",
        "particle_steps_per_s", "started_at", "command_line", "basis_from_cache", "bed_from_cache"}
cases = sorted(os.path.basename(c) for c in glob.glob(f"{a}/case-*"))
if cases != sorted(os.path.basename(c) for c in glob.glob(f"{b}/case-*")):
    bad.append("case folders")
for c in cases:
    if not filecmp.cmp(f"{a}/{c}/timeseries.csv", f"{b}/{c}/timeseries.csv", shallow=False):
        bad.append(f"{c}/timeseries.csv")
    sa, sb = (json.load(open(f"{x}/{c}/summary.json")) for x in (a, b))
    if {k: v for k, v in sa.items() if k not in skip} != {k: v for k, v in sb.items() if k not in skip}:
        bad.append(f"{c}/summary.json")
print("differ: " + ", ".join(bad) if bad else "same")
sys.exit(1 if bad else 0)
PY
}

PDAMP_CACHE_DIR="$work/cache-local" "$pdamp" sweep "$work/sw.toml" "${coarse[@]}" --jobs 1 \
    --out "$work/local" || { echo "FAIL: the local sweep exited $?"; exit 1; }
PDAMP_CACHE_DIR="$work/cache-local" "$pdamp" sweep "$work/sw.toml" "${long[@]}" --jobs 1 \
    --out "$work/local-long" || { echo "FAIL: the long local sweep exited $?"; exit 1; }

# 1. Three ranks against one machine.
PDAMP_CACHE_DIR="$work/cache-mpi" timeout 600 "${mpi[@]}" -n 3 "$pdamp" sweep "$work/sw.toml" \
    "${coarse[@]}" --jobs 1 --out "$work/mpi" || fail "mpirun -n 3 exited $?"
same_files "$work/local" "$work/mpi" || fail "mpirun -n 3 and --jobs 1 differ"
/usr/bin/python3 - "$work/mpi" <<'PY' || fail "run_by or the caches"
import glob, json, sys
s = [json.load(open(f)) for f in sorted(glob.glob(f"{sys.argv[1]}/case-*/summary.json"))]
ranks = {x["run_by"]["rank"] for x in s}
ok = all(x["run_by"]["ranks"] == 3 and x["run_by"]["host"] for x in s) and len(ranks) > 1
settled = sum(not x["bed_from_cache"] for x in s)
computed = sum(not x["basis_from_cache"] for x in s)
print(f"ranks {sorted(ranks)}, beds settled {settled} (4 distinct), bases computed by cases {computed}")
sys.exit(0 if ok and settled == 4 and computed == 0 else 1)
PY

# Two ranks on two cores: mpirun binds each to its core, and OpenBLAS then runs one thread
# where it ran two (the basis's bits must not follow).
PDAMP_CACHE_DIR="$work/cache-mpi2" timeout 600 "${mpi[@]}" -n 2 "$pdamp" sweep "$work/sw.toml" \
    "${coarse[@]}" --jobs 1 --out "$work/mpi2" || fail "mpirun -n 2 exited $?"
same_files "$work/local" "$work/mpi2" || fail "mpirun -n 2 and --jobs 1 differ"

# 2. A rank killed under plain mpirun: the job stops; --resume completes it.
kill_rank_when_running() {  # kill_rank_when_running RANK DIR JOB: SIGKILL the rank once it runs
    for _ in $(seq 1 1200); do
        kill -0 "$3" 2>/dev/null || return 1
        for pid in $(pgrep -f "pdamp sweep $work/sw.toml"); do
            if { tr "\0" "\n" < "/proc/$pid/environ"; } 2>/dev/null | grep -qx "OMPI_COMM_WORLD_RANK=$1" &&
                [ -n "$(ls -d "$2"/case-* 2>/dev/null)" ]; then
                sleep 0.5  # every rank has its first case by now
                kill -9 "$pid"
                return 0
            fi
        done
        sleep 0.1
    done
    return 1
}
PDAMP_CACHE_DIR="$work/cache-kill" timeout 600 "${mpi[@]}" -n 3 "$pdamp" sweep "$work/sw.toml" \
    "${long[@]}" --jobs 1 --out "$work/killed" >/dev/null 2>&1 &
job=$!
kill_rank_when_running 1 "$work/killed" $job || fail "rank 1 never ran"
wait $job && fail "a sweep whose rank was killed exited 0"
PDAMP_CACHE_DIR="$work/cache-kill" "$pdamp" sweep "$work/sw.toml" "${long[@]}" --jobs 1 \
    --out "$work/killed" --resume || fail "--resume after the kill exited $?"
same_files "$work/local-long" "$work/killed" || fail "killed and resumed differs from --jobs 1"

# 3. Under --enable-recovery the others finish and only the dead rank's case is rerun.
PDAMP_CACHE_DIR="$work/cache-recover" timeout 600 "${mpi[@]}" --enable-recovery -n 3 "$pdamp" \
    sweep "$work/sw.toml" "${long_loud[@]}" --jobs 1 --rank-timeout 3 --out "$work/recovered" \
    >"$work/recovered.log" 2>&1 &
job=$!
kill_rank_when_running 2 "$work/recovered" $job || fail "rank 2 never ran"
# Open MPI 4.1's mpirun exits 0 under --enable-recovery whatever its ranks return: rank 0's
# summary line says what happened.
wait $job
grep -Eq '^8 cases: 8 run \([0-9]+ completed, [1-9][0-9]* failed\)' "$work/recovered.log" ||
    fail "rank 0 did not report the dead rank's case as failed: $(tail -3 "$work/recovered.log")"
interrupted=$(grep -c ',interrupted,' "$work/recovered/sweep.csv")
completed=$(grep -c ',completed,' "$work/recovered/sweep.csv")
[ "$interrupted" -ge 1 ] || fail "no interrupted row after rank 2 died"
[ $((interrupted + completed)) -eq 8 ] || fail "$interrupted interrupted + $completed completed rows, not 8"
output=$(PDAMP_CACHE_DIR="$work/cache-recover" "$pdamp" sweep "$work/sw.toml" \
    "${long_loud[@]}" --jobs 1 --out "$work/recovered" --resume 2>/dev/null) ||
    fail "--resume after recovery exited $?"
grep -q "$interrupted run ($interrupted completed, 0 failed), $completed already completed" <<<"$output" ||
    fail "--resume after recovery: $output"
same_files "$work/local-long" "$work/recovered" || fail "recovered and resumed differs from --jobs 1"

finish mpi_sweep
