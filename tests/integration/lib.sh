# What every integration script sets up, sourced after it has read its arguments:
#     source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
# a scratch folder $work removed on exit, with a cache of its own in it (PDAMP_CACHE_DIR), so
# that a test never reads a basis or bed another build made; a failure count with `fail` and
# `expect`; and `finish`, which ends the script with the verdict.

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export PDAMP_CACHE_DIR="$work/cache"
failures=0

fail() {  # fail MESSAGE...: one more failure, said
    echo "FAIL: $*"
    failures=$((failures + 1))
}

expect() {  # expect CODE PATTERN -- COMMAND...: the exit code, and PATTERN in the output
    local code=$1 pattern=$2
    shift 3
    local output status
    output=$("$@" 2>&1)
    status=$?
    if [ "$status" -ne "$code" ]; then
        fail "'$*' exited $status, expected $code"; echo "$output" | tail -3
    elif [ -n "$pattern" ] && ! grep -qF -- "$pattern" <<<"$output"; then
        fail "'$*' did not print '$pattern'"; echo "$output" | tail -3
    fi
}

finish() {  # finish NAME: "NAME: all passed" when nothing failed; exit 1 when anything did
    if [ "$failures" -eq 0 ]; then
        echo "$1: all passed"
    fi
    exit $((failures > 0))
}
