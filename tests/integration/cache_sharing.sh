#!/usr/bin/env bash
# Processes that share a cache compute each entry once: two `pdamp run`s of one case started
# together on a fresh cache compute the basis and settle the bed once between them
# (summary.json's basis_from_cache, bed_from_cache), and give the same series.
# Usage: cache_sharing.sh PDAMP CONFIG_DIR
set -u
pdamp=$1
configs=$2
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
coarse=(--set mesh.nx=10 --set mesh.ny=10 --set mesh.nz=1 --set modes.count=12
        --set time.duration=0.005 --set time.settle_time=0.05 --quiet)

"$pdamp" run "$configs/default.toml" "${coarse[@]}" --out "$work/a" &
first=$!
"$pdamp" run "$configs/default.toml" "${coarse[@]}" --out "$work/b" &
second=$!
wait $first || fail "the first run exited $?"
wait $second || fail "the second run exited $?"

count() {  # how many of the two summaries have KEY true
    /usr/bin/python3 -c "
import json, sys
print(sum(json.load(open(f))['$1'] for f in sys.argv[1:]))" "$work/a/summary.json" "$work/b/summary.json"
}
[ "$(count basis_from_cache)" = 1 ] || fail "the basis was computed $((2 - $(count basis_from_cache))) times"
[ "$(count bed_from_cache)" = 1 ] || fail "the bed was settled $((2 - $(count bed_from_cache))) times"
cmp -s "$work/a/timeseries.csv" "$work/b/timeseries.csv" || fail "the two runs' series differ"
ls "$PDAMP_CACHE_DIR"/*.lock >/dev/null 2>&1 || fail "no lock files in the cache"

finish cache_sharing
