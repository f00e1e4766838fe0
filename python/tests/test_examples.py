"""The examples run and write their figures (on short grids: the full ones take minutes)."""

import subprocess
import sys
from pathlib import Path

EXAMPLES = Path(__file__).resolve().parents[1] / "examples"


def run(tmp_path, script, *args):
    p = subprocess.run([sys.executable, str(EXAMPLES / script), *args], cwd=tmp_path, capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    return p.stdout


def test_campbell_example(tmp_path):
    out = run(tmp_path, "campbell.py", "--speeds", "0:8000:2000rpm")
    assert "critical speeds (rpm)" in out
    assert (tmp_path / "campbell.png").stat().st_size > 10_000 and (tmp_path / "modes.png").exists()


def test_fig14_example(tmp_path):
    out = run(tmp_path, "fig14_preload.py", "--speeds", "5400rpm", "--duration", "1 ms", "--settle", "0.5 ms", "--jobs", "2")
    assert "3 cases" in out
    assert (tmp_path / "fig14_preload.png").stat().st_size > 10_000
