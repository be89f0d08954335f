#!/usr/bin/env bash
# pdamp sweep end to end on a coarse plate: the case folders are what `pdamp run` writes,
# sweep.csv does not depend on --jobs (but for wall_time_s), --resume runs only the unfinished
# cases, --case and --collect rebuild the same sweep.csv, a failing case is a row and exit 1,
# and a bad sweep file is exit 2 naming its line and key.
# Usage: sweep_cli.sh PDAMP CONFIG_DIR
set -u
pdamp=$1
configs=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export PDAMP_CACHE_DIR="$work/cache"
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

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
"$pdamp" sweep "$work/failing.toml" "${coarse[@]}" --out "$work/failing"
[ $? -eq 1 ] || fail "a sweep with a failing case should exit 1"
grep -q '^0.9,,,,,,,,failed,0,.*do not fit' "$work/failing/sweep.csv" || fail "no row for the failed case"
grep -q ',completed,1,$' "$work/failing/sweep.csv" || fail "the case after the failed one did not run"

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

if [ "$failures" -eq 0 ]; then
    echo "sweep_cli: all passed"
fi
exit $((failures > 0))
