#!/usr/bin/env bash
# Every test of the project, on a fresh machine: formatting, lints, docs, all Rust tests, the
# fuzz crate compiled, then the Python wheel built with maturin into a fresh virtual
# environment and its pytest suite (which also checks optim against scipy, the WOP statistics
# against scipy.stats, and that the CLI and Python give the same message for every file of the
# error corpus). Installs what it needs (maturin, numpy, scipy, pytest) into that venv only.
#
# Compiles as little as possible: the tests run with `--release`, the profile of the README's
# `cargo run --release` and of maturin's wheel, all in the one target folder (python/ci.sh
# reuses it), and the fuzz crate is checked into that folder too. Expected on a fresh 2-core
# machine: about 20 min in all (19 min 31 s on a fresh clone, 2 GHz EPYC, 2026-12-16), most of
# it compiling (clippy, rustdoc, the optimised build, the wheel), plus up to 8 min of mutants
# when a commit changes the force, limit or formula files (MUTANTS_BUDGET_S).
set -euo pipefail
cd "$(dirname "$0")/.."
export CARGO_TARGET_DIR="${CARGO_TARGET_DIR:-$PWD/target}"

echo "== cargo fmt --check"
cargo fmt --all -- --check
echo "== cargo clippy"
cargo clippy --workspace --all-targets -- -D warnings
echo "== cargo doc (warnings are errors)"
RUSTDOCFLAGS="-D warnings" cargo doc --workspace --no-deps -q
echo "== cargo check of the fuzz crate"
cargo check --manifest-path fuzz/Cargo.toml -q
echo "== cargo test --release"
cargo test --workspace --release
# The CLI binary that cargo test has just built for its end-to-end tests, kept aside for the
# Python tests: the mutants step below builds mutated crates into the same target folder.
mkdir -p "$CARGO_TARGET_DIR/ci"
cp "$CARGO_TARGET_DIR/release/shiproute" "$CARGO_TARGET_DIR/ci/shiproute"
echo "== mutants on the lines changed since the previous main commit"
# cargo-mutants over the lines of the force, limit and formula files (scripts/mutants.sh FILES)
# that this commit changed; a missed mutant fails CI. The base is MUTANTS_BASE, else HEAD~1
# when HEAD is on main, else the merge base with main. Costs nothing when none of those files
# changed; otherwise one incremental release build (CARGO_INCREMENTAL=1, the dependencies
# reused from the release build above) and one test run per mutant, capped by
# MUTANTS_BUDGET_S (default 480 s; see MUTANTS.md). Skipped, saying why, where cargo-mutants
# is not installed: installing it (`cargo install --locked cargo-mutants@27.1.0`) takes
# longer than this step is allowed, so CI machines that want the step preinstall it.
if ! command -v cargo-mutants >/dev/null; then
    echo "skipped: cargo-mutants is not on PATH (cargo install --locked cargo-mutants@27.1.0)"
elif ! git rev-parse -q --verify HEAD~1 >/dev/null; then
    echo "skipped: no previous commit to compare with"
else
    if [[ -n "${MUTANTS_BASE:-}" ]]; then
        base="$MUTANTS_BASE"
    elif ! git rev-parse -q --verify main >/dev/null \
        || git merge-base --is-ancestor HEAD main; then
        base="$(git rev-parse HEAD~1)"
    else
        base="$(git merge-base HEAD main)"
    fi
    CARGO_INCREMENTAL=1 MUTANTS_PROFILE=release MUTANTS_BUDGET_S="${MUTANTS_BUDGET_S:-480}" \
        scripts/mutants.sh --in-diff "$base"
fi
echo "== python wheel + pytest"
# The CLI binary kept aside after cargo test (fresh: cargo rebuilds it for the end-to-end
# tests); python/ci.sh would otherwise build it again with the dependencies' non-test features
# (3–4 min on a fresh 2-core machine).
SHIPROUTE_CLI="$CARGO_TARGET_DIR/ci/shiproute" bash python/ci.sh
echo "== all tests passed"
