#!/usr/bin/env bash
# The Python package's CI step: a fresh virtual environment, the build and test tools from the
# package index, the wheel built by maturin from this checkout and installed, then pytest.
#
#   python/ci.sh            (PYTHON=python3.11 python/ci.sh to choose the interpreter)
#
# A failed download or build stops the step with a message; nothing is skipped.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)

fail() { echo "python/ci.sh: $*" >&2; exit 1; }

py=${PYTHON:-python3}
command -v "$py" >/dev/null || fail "$py is not on PATH (the Python step needs CPython >= 3.9 with venv and pip)"
"$py" -c 'import sys; sys.exit(sys.version_info < (3, 9))' ||
    fail "$("$py" --version 2>&1) is too old: the package needs Python >= 3.9"

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$py" -m venv "$work/venv" || fail "cannot create a virtual environment with $py -m venv"
pip=("$work/venv/bin/python" -m pip)

# Minimum versions the package and its tests are known to work with.
"${pip[@]}" install --quiet --disable-pip-version-check \
    "maturin>=1.8,<2" "numpy>=1.22" "pytest>=7" "mpmath>=1.3" "dask[distributed]>=2023.1" ||
    fail "installing maturin, numpy, pytest, mpmath and dask[distributed] from the package index failed"

# The bit-for-bit tests compare with the command line built from the same checkout.
cargo build --quiet -p fracosc-cli || fail "cargo build -p fracosc-cli failed"

(cd python && "$work/venv/bin/maturin" build --quiet --out "$work/wheels") ||
    fail "maturin could not build the wheel"
"${pip[@]}" install --quiet --disable-pip-version-check --no-deps "$work"/wheels/fracosc-*.whl ||
    fail "the wheel does not install"

cd python/tests
# run against the installed wheel, not the source folder
"$work/venv/bin/python" -c 'import fracosc, sys; print("fracosc", fracosc.__version__, "from", fracosc.__file__)'
FRACOSC_CLI="${CARGO_TARGET_DIR:-$root/target}/debug/fracosc" "$work/venv/bin/python" -m pytest -q -p no:cacheprovider . ||
    fail "pytest failed"
