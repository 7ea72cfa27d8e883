#!/usr/bin/env bash
# Python bindings CI: fresh venv, wheel built with maturin, CLI built with cargo, pytest.
#
#   bash python/ci.sh            # from anywhere; uses python3 (override with PYTHON=...)
#
# Environment: PYTHON (interpreter for the venv, default python3), CARGO_TARGET_DIR (honoured),
# SHIPROUTE_CLI (a `shiproute` binary to test instead of building one; scripts/test-all.sh
# passes the one its cargo test built),
# SHIPROUTE_CI_PIP_SOURCE=1 also checks `pip install ./python` (maturin as PEP 517 backend)
# in a second fresh venv, KEEP_CI_DIR=1 keeps the temporary folder.
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
PYTHON="${PYTHON:-python3}"
command -v cargo >/dev/null || { echo "python/ci.sh: cargo not found on PATH" >&2; exit 1; }
command -v "$PYTHON" >/dev/null || { echo "python/ci.sh: $PYTHON not found" >&2; exit 1; }

WORK="$(mktemp -d "${TMPDIR:-/tmp}/shiproute-pyci.XXXXXX")"
cleanup() { if [[ "${KEEP_CI_DIR:-0}" != 1 ]]; then rm -rf "$WORK"; fi; }
trap cleanup EXIT
step() { printf '\n== %s (%ss)\n' "$1" "$SECONDS"; }

step "fresh venv in $WORK/venv"
"$PYTHON" -m venv "$WORK/venv"
VPY="$WORK/venv/bin/python"
# Everything the tests import (see pyproject's [test] and [distributed] extras): a test skipped
# for a missing module fails the run below. dask + distributed: test_distributed.py runs a
# LocalCluster of 2 worker processes (shiproute.distributed); hypothesis: test_fuzz.py;
# matplotlib: test_plot.py (shiproute.plot, the [plot] extra).
"$VPY" -m pip install -q maturin numpy pytest hypothesis scipy mcap mcap-protobuf-support \
    'tomli; python_version < "3.11"' dask distributed matplotlib

step "maturin build --release"
"$WORK/venv/bin/maturin" build --release -m python/Cargo.toml -o "$WORK/wheels"
"$VPY" -m pip install -q "$WORK"/wheels/shiproute-*.whl

if [[ -n "${SHIPROUTE_CLI:-}" ]]; then
    # scripts/test-all.sh passes the binary its `cargo test --workspace --release` has just
    # built (the CLI's end-to-end tests run it): `cargo build -p shiproute-cli` would rebuild
    # the dependencies without the tests' features, minutes on a fresh machine.
    step "the CLI given in SHIPROUTE_CLI: $SHIPROUTE_CLI"
else
    step "cargo build --release -p shiproute-cli"
    cargo build --release -p shiproute-cli
    TARGET_DIR="$(cargo metadata --format-version 1 --no-deps |
        "$VPY" -c 'import json, sys; print(json.load(sys.stdin)["target_directory"])')"
    export SHIPROUTE_CLI="$TARGET_DIR/release/shiproute"
fi
test -x "$SHIPROUTE_CLI"

if [[ "${SHIPROUTE_CI_PIP_SOURCE:-0}" == 1 ]]; then
    step "pip install ./python in a second venv"
    "$PYTHON" -m venv "$WORK/venv-src"
    "$WORK/venv-src/bin/python" -m pip install -q ./python
    (cd "$WORK" && "$WORK/venv-src/bin/python" -c \
        'import shiproute; r = shiproute.turning_circle("kvlcc2"); print("pip install ./python: ok, advance_L =", r["advance_L"])')
fi

step "pytest python/tests"
# SHIPROUTE_STRICT_SKIPS=1: any skip whose reason is not listed in python/tests/allowed_skips.txt
# fails the run (python/tests/conftest.py); -rs prints every skip with its reason.
SHIPROUTE_STRICT_SKIPS=1 "$VPY" -m pytest python/tests -q -rs -p no:cacheprovider
step "done"
