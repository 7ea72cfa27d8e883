#!/usr/bin/env bash
# Makes a venv (benches/compare/.venv), installs shipmmg 0.0.11, scipy, cma, numpy and maturin,
# builds and installs the shiproute wheel (release, the workspace target folder), and runs
# compare.py once; its figures go to stdout and benches/compare/results.json.
#
#   bash benches/compare/run.sh [--quick]
set -euo pipefail
HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
ROOT="$(cd "$HERE/../.." && pwd)"
PYTHON="${PYTHON:-python3}"
VENV="$HERE/.venv"
[[ -x "$VENV/bin/python" ]] || "$PYTHON" -m venv "$VENV"
"$VENV/bin/pip" install -q maturin numpy scipy cma 'shipmmg==0.0.11'
rm -rf "$HERE/.wheels"
"$VENV/bin/maturin" build --release -q -m "$ROOT/python/Cargo.toml" -o "$HERE/.wheels"
"$VENV/bin/pip" install -q --force-reinstall --no-deps "$HERE"/.wheels/shiproute-*.whl
cd "$HERE"
"$VENV/bin/python" compare.py --json "$HERE/results.json" "$@"
