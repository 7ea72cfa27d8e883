#!/usr/bin/env bash
# Mutation testing with cargo-mutants (crates.io, 27.x: `cargo install cargo-mutants`) over the
# files whose tests claim to check physics, limits and formulas against their sources. Results
# and the surviving mutants, each with why it is harmless, are in MUTANTS.md.
#
#   scripts/mutants.sh                 # full run over FILES (about 2-3 h on 2 cores, see MUTANTS.md)
#   scripts/mutants.sh --diff [BASE]   # only mutants on lines changed since BASE (default main~1;
#                                      # --in-diff is the same option)
#   scripts/mutants.sh --file crates/shipdyn/src/imo.rs   # one file (extra args go to cargo mutants)
#
# Environment: MUTANTS_JOBS (parallel builds, default 1), MUTANTS_TIMEOUT (seconds per test run,
# default 120), MUTANTS_OUT (output folder, default target/mutants), MUTANTS_PROFILE (cargo
# profile of the mutants' builds, default cargo's test profile), MUTANTS_BUDGET_S (--diff
# only: stop after this many seconds and report what was tested, default: no limit). Never
# --in-place: the mutants are built in a copy of the tree.
#
# CI (scripts/test-all.sh) runs `--diff` against the previous main commit when cargo-mutants is
# on PATH, under MUTANTS_BUDGET_S; without cargo-mutants the step is skipped with a message.
# Exit status: 0 all mutants caught (or none to test), 2 a mutant was missed, 3 a test timed
# out, 4 the baseline (unmutated tree) failed; a run stopped by MUTANTS_BUDGET_S exits 0 after
# saying so, unless a mutant had already been missed.
set -euo pipefail
cd "$(dirname "$0")/.."

FILES=(
    crates/shipdyn/src/imo.rs
    crates/shipdyn/src/propulsion.rs
    crates/shipdyn/src/forces/mod.rs
    crates/shipdyn/src/forces/waves.rs
    crates/shipdyn/src/forces/wind.rs
    crates/shipdyn/src/forces/mmg.rs
    crates/wop/src/formulas.rs
)
# The empirical force model (crates/shipdyn/src/forces/empirical*) was being rewritten when
# MUTANTS.md was recorded; add it with MUTANTS_EXTRA="--file crates/shipdyn/src/forces/empirical/**".

command -v cargo-mutants >/dev/null || {
    echo "scripts/mutants.sh: cargo-mutants not found (cargo install cargo-mutants)" >&2
    exit 1
}

common=(--jobs "${MUTANTS_JOBS:-1}" --timeout "${MUTANTS_TIMEOUT:-120}"
    --output "${MUTANTS_OUT:-target/mutants}")
# A cargo profile for the mutants' builds (CI: `release`, whose dependencies test-all.sh has
# already built into the same CARGO_TARGET_DIR, so only the mutated crates are compiled).
if [[ -n "${MUTANTS_PROFILE:-}" ]]; then common+=(--profile "$MUTANTS_PROFILE"); fi

if [[ "${1:-}" == "--diff" || "${1:-}" == "--in-diff" ]]; then
    base="${2:-main~1}"
    diff_file="$(mktemp)"
    trap 'rm -f "$diff_file"' EXIT
    git diff "$base" -- "${FILES[@]}" >"$diff_file"
    if [[ ! -s "$diff_file" ]]; then
        echo "scripts/mutants.sh: no change to the mutated files since $base"
        exit 0
    fi
    args=()
    for f in "${FILES[@]}"; do args+=(--file "$f"); done
    echo "scripts/mutants.sh: mutants on the lines of ${FILES[*]} changed since $base"
    start=$SECONDS
    rc=0
    if [[ -n "${MUTANTS_BUDGET_S:-}" ]]; then
        timeout --signal=INT --kill-after=30 "$MUTANTS_BUDGET_S" \
            cargo mutants "${args[@]}" --in-diff "$diff_file" "${common[@]}" || rc=$?
    else
        cargo mutants "${args[@]}" --in-diff "$diff_file" "${common[@]}" || rc=$?
    fi
    out="${MUTANTS_OUT:-target/mutants}/mutants.out"
    echo "scripts/mutants.sh: $((SECONDS - start)) s; caught $(wc -l <"$out/caught.txt" 2>/dev/null || echo 0)," \
        "missed $(wc -l <"$out/missed.txt" 2>/dev/null || echo 0)," \
        "unviable $(wc -l <"$out/unviable.txt" 2>/dev/null || echo 0)," \
        "timeouts $(wc -l <"$out/timeout.txt" 2>/dev/null || echo 0)"
    if [[ -s "$out/missed.txt" ]]; then
        echo "scripts/mutants.sh: missed mutants (add a test that fails for each, or list it in MUTANTS.md):"
        cat "$out/missed.txt"
        exit 2
    fi
    if [[ $rc == 124 || $rc == 130 || $rc == 137 ]]; then
        echo "scripts/mutants.sh: stopped after MUTANTS_BUDGET_S=$MUTANTS_BUDGET_S s; the mutants not reached were not tested"
        exit 0
    fi
    exit "$rc"
fi

if [[ $# -gt 0 ]]; then
    exec cargo mutants "${common[@]}" "$@"
fi

args=()
for f in "${FILES[@]}"; do args+=(--file "$f"); done
# shellcheck disable=SC2086
exec cargo mutants "${args[@]}" ${MUTANTS_EXTRA:-} "${common[@]}"
