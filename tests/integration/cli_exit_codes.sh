#!/usr/bin/env bash
# Checks pdamp's exit codes and that its error messages name the file, line and key.
# Usage: cli_exit_codes.sh PDAMP CONFIG_DIR
set -u
pdamp=$1
configs=$2
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"

sed 's/^thickness = "5 mm"/thicknes = "5 mm"/' "$configs/fig8b.toml" > "$work/typo.toml"
cp "$configs/materials.toml" "$work/"
line=$(grep -n '^thicknes' "$work/typo.toml" | cut -d: -f1)

expect 0 "valid" -- "$pdamp" check "$configs/default.toml"
expect 0 'material = "copper"' -- "$pdamp" check "$configs/default.toml" --set particles.material=copper
expect 2 "$work/typo.toml:$line:1: key 'plate.thicknes': unknown key (did you mean 'plate.thickness'?)" \
    -- "$pdamp" check "$work/typo.toml"
expect 2 "key 'time.dt': time step" -- "$pdamp" check "$configs/default.toml" --set time.dt=5e-6
expect 2 "unknown unit 'furlong'" -- "$pdamp" check "$configs/default.toml" --set 'plate.length=3 furlong'
expect 2 "cannot open case file" -- "$pdamp" check "$work/absent.toml"
expect 2 "" -- "$pdamp" no-such-command
expect 2 "" -- "$pdamp" check
expect 0 "" -- "$pdamp" --help

# The online stage end to end on a coarse plate, with its basis cached in the work folder.
coarse=(--set mesh.nx=10 --set mesh.ny=10 --set mesh.nz=1 --set modes.count=12 --set time.duration=0.004)
expect 0 "wrote $work/run" -- "$pdamp" run "$configs/default.toml" "${coarse[@]}" --out "$work/run"
for file in summary.json timeseries.csv damping_per_cycle.csv; do
    [ -s "$work/run/$file" ] || fail "pdamp run wrote no $file"
done
head -1 "$work/run/timeseries.csv" | grep -q '^t_s,w_center_m,v_center_m_s,' ||
    fail "timeseries.csv header"
for key in model particle_count mass_ratio m1_kg f1_hz rayleigh_alpha rayleigh_beta dt_s steps \
    peak_displacement_m equivalent_damping_ratio log_decrement settling_time_s rms_displacement_m \
    dominant_frequency_hz energy input_j kinetic_j potential_j strain_j dissipated_contact_j \
    dissipated_friction_j dissipated_rayleigh_j balance_relative_error wall_time_s phase_times_s \
    particle_steps_per_s fewest_steps_per_contact warnings config; do
    grep -q "\"$key\":" "$work/run/summary.json" ||
        fail "summary.json has no $key"
done
expect 0 "" -- "$pdamp" run "$configs/default.toml" "${coarse[@]}" --out "$work/run2" --quiet
cmp -s "$work/run/timeseries.csv" "$work/run2/timeseries.csv" ||
    fail "the same config and seed gave another timeseries.csv"
# compare writes into a new folder (--out, or results/compare-A-vs-B), never into DIR_A.
(cd "$work" && "$pdamp" compare run run2 >"$work/compare.log" 2>&1) ||
    fail "compare of two runs exited $?"
grep -q '"nrmse": 0.0' "$work/results/compare-run-vs-run2/compare.json" ||
    fail "two identical runs compared as different"
[ ! -e "$work/run/compare.json" ] || fail "compare wrote into DIR_A"
if grep -qw "nan" "$work/compare.log" || grep -q " 0\.00$" "$work/compare.log"; then
    fail "compare printed nan or a zero ratio:"; cat "$work/compare.log"
fi
expect 2 "cannot open '$work/absent/summary.json'" -- "$pdamp" compare "$work/run" "$work/absent" --out "$work/c"
# It refuses a run that did not complete, and an ensemble whose runs differ in more than the seed.
mkdir -p "$work/cut" && cp "$work/run/"* "$work/cut/"
sed -i 's/"status": "completed"/"status": "interrupted"/' "$work/cut/summary.json"
expect 2 "did not complete (status \"interrupted\"" -- "$pdamp" compare "$work/cut" "$work/run" --out "$work/c"
mkdir -p "$work/other" && cp "$work/run/"* "$work/other/"
sed -i 's/"mass_ratio": 0.188/"mass_ratio": 0.1/' "$work/other/summary.json"
expect 2 "differ in more than particles.seed" -- "$pdamp" compare "$work/run" "$work/run2" \
    --ensemble-a "$work/other" --out "$work/c"
expect 0 "A - B over 2 against 1 runs" -- "$pdamp" compare "$work/run" "$work/run2" \
    --ensemble-a "$work/run2" --out "$work/c"
# Options out of range say what they expect, without CLI11's 300-digit bounds.
expect 2 "expected a number of seconds > 0, not -1" -- "$pdamp" compare "$work/run" "$work/run2" --window -1
expect 2 "--window 1e-09: the window holds" -- "$pdamp" compare "$work/run" "$work/run2" --window 1e-9 --out "$work/c"
expect 2 "expected a whole number >= 1, not 0" -- "$pdamp" sweep "$configs/sweeps/fig4_shape.toml" --jobs 0 --list
expect 0 "wrote $work/full" -- "$pdamp" run "$configs/default.toml" "${coarse[@]}" --model full \
    --out "$work/full"
grep -q '"model": "full"' "$work/full/summary.json" ||
    fail "the full run's summary.json does not say model full"
expect 2 "time.full_dt" -- "$pdamp" check "$configs/default.toml" --set time.full_dt=-1e-5
expect 2 "" -- "$pdamp" run "$configs/default.toml" --model wobbly
# Contacts outside the model's validity: refused before any work (a Hertz overlap beyond the
# radius), stopped naming step, time and culprit (the ball through the plate), or warned about
# in summary.json and on stderr (too few steps per contact, an energy balance that does not close).
expect 2 "beyond the sphere radius" -- "$pdamp" contact --materials "$configs/materials.toml" \
    --material steel --target wall --other steel \
    --diameter 4mm --speed 1e6 --out "$work/fast"
expect 1 "the contact of the ball with the plate overlaps" -- "$pdamp" run "$configs/default.toml" \
    "${coarse[@]}" --set impactor.drop_height=1e4 --out "$work/deep" --quiet
grep -q '"status": "failed"' "$work/deep/summary.json" ||
    fail "the stopped run kept no summary"
expect 0 "warning: the energy balance" -- "$pdamp" run "$configs/default.toml" "${coarse[@]}" \
    --set time.max_contact_speed=1e-6 --out "$work/coarse_step" --quiet
grep -q '"warnings": \[$' "$work/coarse_step/summary.json" ||
    fail "summary.json lists no warnings"
grep -q '"warnings": \[\]' "$work/run/summary.json" ||
    fail "the default run has warnings"
# One modal ratio for every vector: the modal model's alone; the full one names the key.
expect 2 "damping.zeta_all" -- "$pdamp" check "$configs/default.toml" --set 'damping.model="modal"'
expect 2 "damping.zeta_all" -- "$pdamp" run "$configs/default.toml" "${coarse[@]}" --model full \
    --set 'damping.model="modal"' --set damping.zeta_all=0.02 --out "$work/modal-full"

finish cli_exit_codes
