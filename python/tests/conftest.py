"""Fixtures: the CLI binary (RACEWAY_BIN, else target/debug/raceway) to compare against."""

import os
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="session")
def cli():
    exe = Path(os.environ.get("RACEWAY_BIN", ROOT / "target" / "debug" / "raceway"))
    if not exe.exists():
        pytest.fail(f"{exe}: no raceway binary to compare against (cargo build, or set RACEWAY_BIN)")

    def run(*args, check=True):
        p = subprocess.run([str(exe), *map(str, args)], capture_output=True, text=True)
        if check and p.returncode != 0:
            raise AssertionError(f"raceway {' '.join(map(str, args))} exited {p.returncode}: {p.stderr}")
        return p

    return run


@pytest.fixture(scope="session")
def scenes():
    return ROOT / "scenes"
