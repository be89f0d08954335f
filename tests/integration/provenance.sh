#!/usr/bin/env bash
# Every results folder says how it was made and holds case.toml, which reruns the run bit for
# bit; summary.json and modes.json record pdamp_version, command_line, started_at and
# config_hash; a results folder never mixes two runs (a second run replaces the first as a
# whole, an interrupted or failed one says so in its summary).
# Usage: provenance.sh PDAMP CONFIG_DIR
set -u
pdamp=$1
configs=$2
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
key() {  # key FILE KEY: the JSON value of a top-level key
    /usr/bin/env python3 -c 'import json,sys; v = json.load(open(sys.argv[1])).get(sys.argv[2]); print(v if isinstance(v, str) else json.dumps(v))' "$1" "$2"
}
coarse=(--set mesh.nx=10 --set mesh.ny=10 --set mesh.nz=1 --set modes.count=12
        --set time.duration=0.004 --set time.settle_time=0.02 --quiet)

# A run with VTK frames, then its case.toml run again elsewhere: the same series, bit for bit.
"$pdamp" run "$configs/default.toml" "${coarse[@]}" --set output.vtk_interval=1e-3 \
    --out "$work/first" || fail "the first run exited $?"
[ -s "$work/first/case.toml" ] || fail "no case.toml"
[ -s "$work/first/vtk/run.pvd" ] || fail "no VTK frames"
grep -q '^materials_file = ""' "$work/first/case.toml" || fail "case.toml depends on a library file"
grep -q '^\[materials.steel\]' "$work/first/case.toml" || fail "case.toml lacks its materials"
cp "$work/first/case.toml" "$work/moved.toml"  # runnable as is, from anywhere
"$pdamp" run "$work/moved.toml" --quiet --set output.vtk_interval=0 --out "$work/again" ||
    fail "case.toml did not run: exit $?"
cmp -s "$work/first/timeseries.csv" "$work/again/timeseries.csv" ||
    fail "case.toml's run differs from the run that wrote it"
[ "$(key "$work/first/summary.json" config_hash)" != "$(key "$work/again/summary.json" config_hash)" ] ||
    fail "the VTK interval is part of the case, yet the hashes agree"
"$pdamp" run "$work/first/case.toml" --quiet --out "$work/same" || fail "exit $?"
[ "$(key "$work/first/summary.json" config_hash)" = "$(key "$work/same/summary.json" config_hash)" ] ||
    fail "case.toml gives another config_hash"

# A comparison window too short for the runs' output names the option (exit 2).
out=$("$pdamp" compare "$work/first" "$work/again" --window 1e-9 --out "$work/cmp" 2>&1)
status=$?
[ "$status" -eq 2 ] || fail "compare --window 1e-9 exited $status, expected 2"
grep -qF -- "--window 1e-09: the window holds" <<<"$out" || fail "compare --window 1e-9: $out"

# What made it.
version=$("$pdamp" --version | sed 's/^pdamp //')
[ "$(key "$work/first/summary.json" pdamp_version)" = "$version" ] ||
    fail "pdamp_version $(key "$work/first/summary.json" pdamp_version), expected $version"
case "$(key "$work/first/summary.json" command_line)" in
    *" run $configs/default.toml "*"--out $work/first"*) ;;
    *) fail "command_line: $(key "$work/first/summary.json" command_line)" ;;
esac
key "$work/first/summary.json" started_at | grep -Eq '^[0-9]{4}-[0-9]{2}-[0-9]{2}T[0-9:]{8}Z$' ||
    fail "started_at: $(key "$work/first/summary.json" started_at)"
[ "$(key "$work/first/summary.json" config_hash | wc -c)" -eq 17 ] || fail "config_hash"

# modes.json likewise, and its folder holds case.toml.
"$pdamp" modes "$configs/default.toml" "${coarse[@]}" --out "$work/modes" || fail "modes: exit $?"
for k in pdamp_version command_line started_at config_hash; do
    [ "$(key "$work/modes/modes.json" $k)" != "null" ] || fail "modes.json has no $k"
done
[ -s "$work/modes/case.toml" ] || fail "the modes folder has no case.toml"

# A second run into the folder replaces the first as a whole: no VTK frames of the first stay.
"$pdamp" run "$configs/default.toml" "${coarse[@]}" --out "$work/first" || fail "exit $?"
[ -e "$work/first/vtk" ] && fail "the first run's vtk/ stayed beside the second run's results"
[ "$(key "$work/modes/modes.json" config_hash)" = "$(key "$work/first/summary.json" config_hash)" ] ||
    fail "modes.json and summary.json of one case differ in config_hash"
ls -a "$work" | grep -q '\.partial-' && fail "a staging folder was left behind"

# An interrupted run replaces it too, and says so.
"$pdamp" run "$configs/default.toml" "${coarse[@]}" --set time.duration=5 --force \
    --out "$work/first" &
runner=$!
for _ in $(seq 1 600); do
    ls -a "$work" | grep -q '\.first\.partial-' && break
    sleep 0.1
done
sleep 2
kill -INT "$runner"
wait "$runner"
[ "$(key "$work/first/summary.json" status)" = "interrupted" ] ||
    fail "an interrupted run's summary says $(key "$work/first/summary.json" status)"

# A run refused at its start leaves the folder as it was.
before=$(key "$work/first/summary.json" started_at)
"$pdamp" run "$configs/default.toml" "${coarse[@]}" --set modes.shift=-1e12 --out "$work/first" \
    >/dev/null 2>&1 && fail "the refused run exited 0"
[ "$(key "$work/first/summary.json" started_at)" = "$before" ] || fail "a refused run touched the folder"

finish provenance
