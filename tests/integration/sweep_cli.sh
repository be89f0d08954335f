#!/usr/bin/env bash
# pdamp sweep end to end on a coarse plate: the case folders are what `pdamp run` writes,
# sweep.csv does not depend on --jobs (but for wall_time_s), nor does a precision-driven
# sweep's choice of seeds, --resume runs only the unfinished cases and those whose config
# changed, --collect refuses these, --case and --collect rebuild the same sweep.csv and
# sweep_summary.csv, a case that cannot run is refused before any runs, and a bad sweep file is
# exit 2 naming its line and key.
# Usage: sweep_cli.sh PDAMP CONFIG_DIR
set -u
pdamp=$1
configs=$2
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"

loud=(--set mesh.nx=10 --set mesh.ny=10 --set mesh.nz=1 --set modes.count=12
      --set time.duration=0.01 --set time.settle_time=0.05)
coarse=("${loud[@]}" --quiet)
cat > "$work/tiny.toml" <<TOML
base = "$configs/default.toml"
seeds = [1, 2]
[vary]
"particles.mass_ratio" = [0.05, 0.1]
TOML
without_wall_time() {  # sweep.csv without its wall_time_s column
    awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "wall_time_s") c = i }
             { $c = ""; print }' OFS=, "$1"
}

"$pdamp" sweep "$work/tiny.toml" "${coarse[@]}" --jobs 1 --out "$work/one" || fail "--jobs 1 exited $?"
"$pdamp" sweep "$work/tiny.toml" "${coarse[@]}" --jobs 2 --out "$work/two" || fail "--jobs 2 exited $?"
[ "$(wc -l < "$work/one/sweep.csv")" -eq 5 ] || fail "sweep.csv should hold a header and 4 rows"
head -1 "$work/one/sweep.csv" | grep -q '^particles.mass_ratio,particles.seed,particle_count,mass_ratio,equivalent_damping_ratio,settling_time_s,peak_displacement_m,rms_displacement_m,wall_time_s,status' ||
    fail "sweep.csv header: $(head -1 "$work/one/sweep.csv")"
cmp -s <(without_wall_time "$work/one/sweep.csv") <(without_wall_time "$work/two/sweep.csv") ||
    fail "--jobs 1 and --jobs 2 gave different sweep.csv"

# Case 3 is lambda = 0.1, seed 2: `pdamp run` of the same config writes the same series.
"$pdamp" run "$configs/default.toml" "${coarse[@]}" --set particles.mass_ratio=0.1 \
    --set particles.seed=2 --out "$work/run" || fail "pdamp run exited $?"
cmp -s "$work/run/timeseries.csv" "$work/two/case-0003/timeseries.csv" ||
    fail "case 3's timeseries.csv differs from pdamp run's"

rm "$work/two/case-0002/summary.json"
output=$("$pdamp" sweep "$work/tiny.toml" "${loud[@]}" --jobs 2 --out "$work/two" --resume 2>&1) ||
    fail "--resume exited $?"
grep -q "1 run (1 completed, 0 failed), 3 already completed" <<<"$output" || fail "--resume: $output"

# sweep_summary.csv: one row per lambda over its two seeds, rebuilt the same by --collect.
[ "$(wc -l < "$work/two/sweep_summary.csv")" -eq 3 ] || fail "sweep_summary.csv should hold a header and 2 rows"
head -1 "$work/two/sweep_summary.csv" | grep -q '^particles.mass_ratio,n,n_failed,equivalent_damping_ratio_mean,equivalent_damping_ratio_sd,equivalent_damping_ratio_sem,equivalent_damping_ratio_ci95_low,equivalent_damping_ratio_ci95_high,' ||
    fail "sweep_summary.csv header: $(head -1 "$work/two/sweep_summary.csv")"
cp "$work/two/sweep_summary.csv" "$work/summary_before"
"$pdamp" sweep "$work/tiny.toml" "${coarse[@]}" --collect --out "$work/two" >/dev/null || fail "--collect exited $?"
cmp -s "$work/two/sweep_summary.csv" "$work/summary_before" || fail "--collect rebuilt another sweep_summary.csv"

# A --set changed since the cases ran: --collect refuses them by name, --resume runs them again.
changed=("${coarse[@]}" --set time.output_interval=2e-4)
output=$("$pdamp" sweep "$work/tiny.toml" "${changed[@]}" --collect --out "$work/two" 2>&1)
[ $? -eq 2 ] || fail "--collect over results of another config should exit 2: $output"
grep -q "case 3 (particles.mass_ratio = 0.1, particles.seed = 2): run with config hash" <<<"$output" || fail "--collect should name the changed cases: $output"
output=$("$pdamp" sweep "$work/tiny.toml" "${loud[@]}" --set time.output_interval=2e-4 --jobs 2 --out "$work/two" --resume 2>&1) ||
    fail "--resume after a changed --set exited $?"
grep -q "4 run (4 completed, 0 failed; 4 because their config changed), 0 already completed" <<<"$output" ||
    fail "--resume after a changed --set: $output"

# Precision-driven seeding: the same seeds, rows and summary whatever --jobs.
cat > "$work/target.toml" <<TOML
base = "$configs/default.toml"
target_ci = "20 %"
min_seeds = 2
max_seeds = 5
[vary]
"particles.mass_ratio" = [0.05, 0.1]
TOML
"$pdamp" sweep "$work/target.toml" "${coarse[@]}" --jobs 1 --out "$work/t1" || fail "target --jobs 1 exited $?"
"$pdamp" sweep "$work/target.toml" "${coarse[@]}" --jobs 2 --out "$work/t2" || fail "target --jobs 2 exited $?"
cmp -s <(without_wall_time "$work/t1/sweep.csv") <(without_wall_time "$work/t2/sweep.csv") ||
    fail "a precision-driven sweep ran other seeds with --jobs 2"
cmp -s "$work/t1/sweep_summary.csv" "$work/t2/sweep_summary.csv" || fail "its summary depends on --jobs"
grep -q ',finished,' "$work/t1/sweep_summary.csv" || fail "precision-driven points did not finish"

# Two points compared over their seeds: other lambdas settle other beds (Welch); other drop
# heights share each seed's bed (paired).
output=$("$pdamp" sweep "$work/tiny.toml" "${loud[@]}" --compare 0 1 --out "$work/one" 2>&1) ||
    fail "--compare exited $?: $output"
grep -q "A - B over 2 against 2 runs, unpaired" <<<"$output" || fail "--compare 0 1: $output"
[ -s "$work/one/compare-points-0-1.json" ] || fail "--compare wrote no compare-points-0-1.json"
cat > "$work/drop.toml" <<TOML
base = "$configs/default.toml"
seeds = [1, 2]
[vary]
"impactor.drop_height" = [0.5, 0.99]
TOML
"$pdamp" sweep "$work/drop.toml" "${coarse[@]}" --jobs 2 --out "$work/drop" || fail "drop sweep exited $?"
output=$("$pdamp" sweep "$work/drop.toml" "${loud[@]}" --compare 1 0 --out "$work/drop" 2>&1) ||
    fail "--compare of drop heights exited $?: $output"
grep -q "A - B over 2 against 2 runs, paired" <<<"$output" || fail "--compare 1 0 should pair: $output"
output=$("$pdamp" sweep "$work/drop.toml" "${coarse[@]}" --compare 0 2 --out "$work/drop" 2>&1)
[ $? -eq 2 ] || fail "--compare of a point out of range should exit 2: $output"

for i in 0 1 2 3; do
    "$pdamp" sweep "$work/tiny.toml" "${coarse[@]}" --case "$i" --out "$work/array" ||
        fail "--case $i exited $?"
done
[ ! -e "$work/array/sweep.csv" ] || fail "--case wrote sweep.csv"
"$pdamp" sweep "$work/tiny.toml" "${coarse[@]}" --collect --out "$work/array" || fail "--collect exited $?"
cmp -s <(without_wall_time "$work/one/sweep.csv") <(without_wall_time "$work/array/sweep.csv") ||
    fail "--case and --collect gave another sweep.csv"

cat > "$work/failing.toml" <<TOML
base = "$configs/default.toml"
[vary]
"particles.mass_ratio" = [0.9, 0.05]
TOML
# A case that cannot run is refused before any case starts, naming the case and its key (the
# runner's own handling of a case failing midway: tests/unit/study, SweepRun).
out=$("$pdamp" sweep "$work/failing.toml" "${coarse[@]}" --out "$work/failing" 2>&1)
[ $? -eq 2 ] || fail "a sweep with a case that cannot run should exit 2"
grep -q "case 0 (.*particles.mass_ratio=0.9): .*key 'particles.mass_ratio'" <<<"$out" ||
    fail "the refusal does not name the case and its key: $out"
[ -e "$work/failing/sweep.csv" ] && fail "a refused sweep ran cases"

cat > "$work/bad.toml" <<TOML
base = "$configs/default.toml"
[vary]
"particles.mass_ratio" = [0.1, 1.5]
TOML
output=$("$pdamp" sweep "$work/bad.toml" --list 2>&1)
[ $? -eq 2 ] || fail "a refused value should exit 2"
grep -qF "$work/bad.toml:3:" <<<"$output" && grep -qF "key 'vary.particles.mass_ratio'" <<<"$output" ||
    fail "the error should name the sweep's line and key: $output"
output=$("$pdamp" sweep "$work/tiny.toml" --case 4 --out "$work/none" 2>&1)
[ $? -eq 2 ] || fail "--case out of range should exit 2: $output"

finish sweep_cli
