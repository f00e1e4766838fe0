#!/usr/bin/env bash
# Builds the Python package (python/, distribution raceway-dynamics, import raceway) in a venv
# under target/ and runs its pytest suite. Run by tests/python_package.rs, so the README's one
# test command (`cargo test --workspace`) runs it; it can run alone too:
#
#   bash scripts/python-check.sh
#
# It fails loudly (never skips) when Python, pip, PyPI or the build is missing or broken.
# Environment: RACEWAY_BIN the CLI to compare against (default target/debug/raceway);
# PYTHON the interpreter (default python3, ≥ 3.10); RACEWAY_PY_VENV the venv (default
# target/python-venv, kept between runs: pip only installs what is missing).
# The package builds into CARGO_TARGET_DIR (default target/, sharing what `cargo test` built:
# cargo releases the target dir's lock once the tests are built, before they run).
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
python=${PYTHON:-python3}
venv=${RACEWAY_PY_VENV:-$root/target/python-venv}
export CARGO_TARGET_DIR=${CARGO_TARGET_DIR:-$root/target}
export RACEWAY_BIN=${RACEWAY_BIN:-$root/target/debug/raceway}

fail() { echo "python-check: FAILED: $*" >&2; exit 1; }

command -v "$python" >/dev/null || fail "no $python (install Python ≥ 3.10)"
"$python" -c 'import sys; sys.exit(sys.version_info < (3, 10))' || fail "$python is older than 3.10"
[ -x "$RACEWAY_BIN" ] || fail "$RACEWAY_BIN: no raceway binary to compare against (cargo build first)"
started=$(date +%s)
if [ ! -x "$venv/bin/python" ]; then
    "$python" -m venv "$venv" || fail "cannot make a venv in $venv (python3-venv missing?)"
fi
"$venv/bin/python" -m pip install --quiet --disable-pip-version-check \
    "maturin>=1.16,<1.17" numpy pytest matplotlib || fail "pip could not install maturin, numpy, pytest, matplotlib"
export VIRTUAL_ENV=$venv PATH=$venv/bin:$PATH
(cd python && maturin develop --quiet) || fail "maturin develop could not build the package"
built=$(date +%s)
cd python
MPLBACKEND=Agg RACEWAY_SCENES=$root/scenes "$venv/bin/python" -m pytest -q tests --doctest-modules raceway \
    || fail "the pytest suite of python/ failed"
echo "python-check: passed (setup and build $((built - started)) s, tests $(($(date +%s) - built)) s)"
