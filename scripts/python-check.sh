#!/usr/bin/env bash
# Builds the Python package (python/, distribution raceway-dynamics, import raceway) in a venv
# under target/ and runs its pytest suite. Run by tests/suite/python_package.rs, so the README's one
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
# The build reuses the test build's crates only while python/Cargo.toml names the features the
# workspace unifies (its "feature alignment"); say so when that list has gone stale.
stale=$("$python" - <<'PY'
import subprocess
def tree(*sel):
    out = subprocess.run(["cargo", "tree", "-e", "features", "--prefix", "none", "-f", "{p} {f}", *sel],
                         capture_output=True, text=True, check=True).stdout
    return {" ".join(l.split()[:2]): l.replace(" (*)", "").split()[2:3]
            for l in out.splitlines() if " v" in l and not l.startswith(("raceway", "["))}
py, ws = tree("-p", "raceway-python"), tree("--workspace")
print(" ".join(k for k in sorted(py) if k in ws and py[k] != ws[k]))
PY
) || stale="(cargo tree failed)"
[ -z "$stale" ] || echo "python-check: WARNING: python/Cargo.toml's feature alignment is stale ($stale): the build recompiles shared crates" >&2
(cd python && maturin develop 2> "$venv/build.log") || { cat "$venv/build.log" >&2; fail "maturin develop could not build the package"; }
compiled=$(grep -c '^ *Compiling' "$venv/build.log" || true)
built=$(date +%s)
cd python
MPLBACKEND=Agg RACEWAY_SCENES=$root/scenes "$venv/bin/python" -m pytest -q tests --doctest-modules raceway \
    || fail "the pytest suite of python/ failed"
echo "python-check: passed (setup and build $((built - started)) s, $compiled crates compiled, tests $(($(date +%s) - built)) s)"
