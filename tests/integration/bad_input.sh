#!/usr/bin/env bash
# No silent wrong answers: every bad input is refused before any expensive work, with exit
# code 2 and a message naming the file, line, key or option and what was expected; a results
# folder never mixes two runs. One block per kind of bad input (docs/interface.md, "Errors").
# Usage: bad_input.sh PDAMP CONFIG_DIR
set -u
pdamp=$1
configs=$(cd "$2" && pwd)
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
no_basis_computed() {  # nothing expensive ran: no basis in the cache
    if ls "$PDAMP_CACHE_DIR"/basis-* >/dev/null 2>&1; then
        fail "$1: a basis was computed before the refusal"
        rm -f "$PDAMP_CACHE_DIR"/basis-*
    fi
}
default=$configs/default.toml

# Particles: one fit rule (the fill's lattice) for check and run, before the basis; tiny spheres
# no longer overflow the count.
for command in check "run --out $work/refused"; do
    # shellcheck disable=SC2086
    expect 2 "key 'particles.mass_ratio': lambda = 15 % of m1" -- \
        "$pdamp" $command "$configs/fig5_lambda_15.toml" --set particles.diameter=1e-6
    # shellcheck disable=SC2086
    expect 2 "needs 6.98e+12 spheres of 0.001 mm (particles.diameter); pdamp fills at most" -- \
        "$pdamp" $command "$configs/fig5_lambda_15.toml" --set particles.diameter=1e-6
    # shellcheck disable=SC2086
    expect 2 "key 'particles.mass_ratio': lambda = 90 % of m1" -- \
        "$pdamp" $command "$default" --set particles.mass_ratio=0.9
done
no_basis_computed "mass_ratio = 90 %"
sed 's/^mass_ratio = .*/count = 500/' "$default" > "$work/count500.toml"
cp "$configs/materials.toml" "$work/"
for command in check "run --out $work/refused"; do
    # shellcheck disable=SC2086
    expect 2 "key 'particles.count': 500 spheres of 4 mm; at most 448 fit" -- \
        "$pdamp" $command "$work/count500.toml"
done

# Work and memory: estimated by check and before run, refused beyond the budget or the
# machine's memory unless --force.
for command in check "run --out $work/refused"; do
    # shellcheck disable=SC2086
    expect 2 "of memory (143928009 plate DOFs" -- \
        "$pdamp" $command "$default" --set mesh.nx=2000 --set mesh.ny=2000
    # shellcheck disable=SC2086
    expect 2 "would take 5e+11 DEM steps of 1e-12 s" -- \
        "$pdamp" $command "$default" --set time.dt=1e-12
    # shellcheck disable=SC2086
    expect 2 "--force runs it anyway" -- \
        "$pdamp" $command "$default" --set time.duration=1e9
    # shellcheck disable=SC2086
    expect 2 "particle-steps (8" -- \
        "$pdamp" $command "$default" --set particles.diameter=1e-4
done
[ -e "$work/refused" ] && fail "a refused run left a results folder"
expect 0 "valid" -- "$pdamp" check "$default" --set particles.diameter=1e-4 --force
expect 0 "DEM steps" -- "$pdamp" check "$default"
expect 2 "--dt 1e-15: the contact lasts about" -- \
    "$pdamp" contact --materials "$configs/materials.toml" --material steel --diameter 4mm --speed 1 --dt 1e-15
expect 2 "--speed -1: expected a speed of approach > 0" -- \
    "$pdamp" contact --materials "$configs/materials.toml" --material steel --diameter 4mm --speed -1
expect 2 "--restitution 1.5: expected a value > 0 and <= 1" -- \
    "$pdamp" contact --materials "$configs/materials.toml" --material steel --diameter 4mm --speed 1 --restitution 1.5

# The plate steps and the shift the models can take: by check and before the basis.
expect 2 "key 'time.full_dt': a FEM step of one DEM step" -- \
    "$pdamp" check "$default" --set plate.model=full --set time.full_dt=3e-7
expect 2 "key 'time.full_dt'" -- \
    "$pdamp" run "$default" --model full --set time.full_dt=3e-7 --out "$work/f"
expect 2 "key 'modes.shift': -1e+12 rad^2/s^2 is so far below" -- \
    "$pdamp" modes "$default" --set modes.shift=-1e12 --out "$work/s"
expect 2 "key 'modes.shift': 1e+06 rad^2/s^2 lies too close to or above" -- \
    "$pdamp" check "$default" --set modes.shift=1e6
no_basis_computed "time steps and shifts"

# Files: not a regular file, too large, a folder, a sweep where a case is expected.
expect 2 "cannot open case file '/dev/zero': not a regular file" -- "$pdamp" check /dev/zero
expect 2 "it is a folder, not a file" -- "$pdamp" check "$configs"
head -c 2000000 /dev/zero | tr '\0' '#' > "$work/huge.toml"
expect 2 "bytes, over the 1048576 bytes a case file may have" -- "$pdamp" check "$work/huge.toml"
expect 2 "key 'materials_file': cannot open materials file" -- \
    "$pdamp" check "$default" --set "materials_file=\"$configs\""
expect 2 "it is a folder" -- "$pdamp" check "$default" --set "materials_file=\"$configs\""
expect 2 "key 'vary': this is a sweep file" -- "$pdamp" run "$configs/sweeps/fig6_material.toml"
printf 'base = "self.toml"\nseeds = [1, 2]\n' > "$work/self.toml"
expect 2 "key 'base': names this sweep file itself" -- "$pdamp" sweep "$work/self.toml" --list
printf 'base = "%s"\nseeds = [1, 2]\n' "$configs/sweeps/fig6_material.toml" > "$work/nested.toml"
expect 2 "this is a sweep file" -- "$pdamp" sweep "$work/nested.toml" --list

# A Gmsh mesh is read and checked by check.
python3 - "$default" "$work/gmsh.toml" <<'PY'
import re, sys
text = open(sys.argv[1]).read()
mesh = '[mesh]\nsource = "gmsh"\nfile = "bad.msh"\n\n'
open(sys.argv[2], "w").write(re.sub(r"\[mesh\]\n(.*?\n)\n", lambda m: mesh, text, count=1, flags=re.S))
PY
printf '$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 2\n' > "$work/bad.msh"
expect 2 "$work/bad.msh:" -- "$pdamp" check "$work/gmsh.toml"
expect 2 "$work/bad.msh:" -- "$pdamp" run "$work/gmsh.toml" --out "$work/refused"

# A value blamed on its own key.
expect 2 "key 'time.dt': a step of 1 ms is longer than the output interval" -- \
    "$pdamp" check "$default" --set 'time.dt="1 ms"'

# The cache folder, at start.
expect 2 "PDAMP_CACHE_DIR=/proc/x: cannot make or write the cache" -- \
    env PDAMP_CACHE_DIR=/proc/x "$pdamp" run "$default" --out "$work/proc"

# Options: readable ranges, and only where they mean something.
expect 2 "--jobs: expected a whole number >= 1, not 0" -- \
    "$pdamp" sweep "$configs/sweeps/fig6_material.toml" --jobs 0
expect 2 "--window: expected a number of seconds > 0, not -1" -- \
    "$pdamp" compare "$work" "$work" --window -1
out=$("$pdamp" sweep "$configs/sweeps/fig6_material.toml" --jobs 0 2>&1)
grep -q "1797" <<<"$out" && fail "--jobs 0 still prints CLI11's 300-digit range"
expect 2 "--out" -- "$pdamp" check "$default" --out "$work/x"
expect 2 "--set" -- "$pdamp" compare "$work" "$work" --set a=1
[ "$("$pdamp" check "$default" --quiet | wc -l)" -eq 1 ] || fail "check --quiet prints more than its verdict"

# A results folder is replaced as a whole, and never a folder of something else.
mkdir -p "$work/precious" && echo keep > "$work/precious/notes.txt"
expect 2 "holds files that are not pdamp results" -- "$pdamp" run "$default" --out "$work/precious"
[ -f "$work/precious/notes.txt" ] || fail "a run replaced a folder that was not its own"

finish bad_input
