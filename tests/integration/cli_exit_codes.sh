#!/usr/bin/env bash
# Checks pdamp's exit codes and that its error messages name the file, line and key.
# Usage: cli_exit_codes.sh PDAMP CONFIG_DIR
set -u
pdamp=$1
configs=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0

expect() {  # expect CODE PATTERN -- COMMAND...
    local code=$1 pattern=$2
    shift 3
    local output status
    output=$("$@" 2>&1)
    status=$?
    if [ "$status" -ne "$code" ]; then
        echo "FAIL: '$*' exited $status, expected $code"; echo "$output" | tail -3
        failures=$((failures + 1))
    elif [ -n "$pattern" ] && ! grep -qF -- "$pattern" <<<"$output"; then
        echo "FAIL: '$*' did not print '$pattern'"; echo "$output" | tail -3
        failures=$((failures + 1))
    fi
}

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

if [ "$failures" -eq 0 ]; then
    echo "cli_exit_codes: all passed"
fi
exit $((failures > 0))
