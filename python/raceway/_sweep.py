"""``raceway.sweep``: ``raceway sweep`` from Python, and ``SweepResult``."""

from __future__ import annotations

import csv
import json
import os
import tempfile
from pathlib import Path

import numpy as np

from . import _native


def _values(v):
    if isinstance(v, str):
        return v
    return ",".join(x if isinstance(x, str) else repr(x) for x in v)


def _speeds(s):
    if isinstance(s, str):
        return s
    raise TypeError("speeds: give the CLI's grid text, e.g. '2000:10000:100rpm' or '5400rpm'")


def sweep(scene, speeds, vary=None, jobs=None, out=None, duration=None, settle=None, channels=(), waterfall=None, progress=True):
    """``raceway sweep SCENE --speeds ... --vary KEY=V1,V2 ... --jobs N --out OUT`` (no report).

    ``vary`` maps a key (keys joined by ``+`` vary together) to its values (a list, or the
    CLI's ``"V1,V2"``). ``out=None`` sweeps into a new temporary folder. Returns a
    ``SweepResult``; a failed case's row is NaN (as in sweep.csv) and listed in ``failed``.
    """
    from ._scene import Scene, _progress_line

    if not isinstance(scene, Scene):
        raise TypeError("sweep: give a raceway.Scene")
    out = Path(tempfile.mkdtemp(prefix="raceway-sweep-") if out is None else out)
    varies = [f"{k}={_values(v)}" for k, v in (vary or {}).items()]
    dur = f"{float(duration)!r} s" if isinstance(duration, (int, float)) else duration
    st = f"{float(settle)!r} s" if isinstance(settle, (int, float)) else settle
    cb = _progress_line if progress is True else (progress or None)
    try:
        o = _native.sweep_run(scene._file_for_sweep(out), scene.overrides, os.fspath(out), _speeds(speeds), varies, dur, st, list(channels), waterfall, jobs, cb)
    finally:
        if cb is _progress_line:
            _progress_line.end()
    return SweepResult(out, json.loads(o)["failed"])


class SweepResult:
    """A sweep folder: ``table`` (sweep.csv: a pandas DataFrame if pandas is installed, else a
    dict of numpy columns), ``columns``, ``waterfall`` (speeds × frequencies amplitudes of the
    waterfall channel) with ``waterfall_frequencies`` and ``waterfall_speeds``, ``info``
    (sweep.json), ``failed`` [(index, label, message)], ``case(i)`` the RunResult of a case."""

    def __init__(self, dir, failed=None):
        self.dir = Path(dir)
        self.csv = (self.dir / "sweep.csv").read_text()
        rows = list(csv.reader(self.csv.splitlines()))
        self.columns = rows[0]
        cols = list(zip(*rows[1:])) if len(rows) > 1 else [()] * len(self.columns)
        self.arrays = {}
        for name, col in zip(self.columns, cols):
            try:
                self.arrays[name] = np.array([float(x) if x != "" else np.nan for x in col])
            except ValueError:
                self.arrays[name] = np.array(col, dtype=str)
        try:
            import pandas as pd

            self.table = pd.DataFrame(self.arrays)
        except ImportError:
            self.table = self.arrays
        load = lambda n: np.load(self.dir / n) if (self.dir / n).exists() else None  # noqa: E731
        self.waterfall = load("waterfall.npy")
        self.waterfall_frequencies = load("waterfall_frequencies.npy")
        self.waterfall_speeds = load("waterfall_speeds.npy")
        p = self.dir / "sweep.json"
        self.info = json.loads(p.read_text()) if p.exists() else {}
        self.failed = [tuple(f) for f in (failed or [])]

    def case(self, index):
        from ._run import RunResult

        dirs = sorted((self.dir / "cases").glob(f"{index}_*"))
        if not dirs:
            raise KeyError(f"no case {index} in {self.dir}")
        return RunResult(dirs[0])

    def plot_waterfall(self, backend="matplotlib"):
        """The waterfall: amplitude (colour) against frequency and speed."""
        from ._results import _figure

        fig = _figure(backend)
        if self.waterfall is None:
            raise ValueError("the sweep wrote no waterfall")
        if backend == "plotly":
            fig.add_heatmap(x=self.waterfall_frequencies, y=self.waterfall_speeds, z=self.waterfall)
            return fig
        ax = fig.gca()
        m = ax.pcolormesh(self.waterfall_frequencies, self.waterfall_speeds, self.waterfall, shading="auto")
        fig.colorbar(m, ax=ax, label="amplitude")
        ax.set_xlabel("frequency (Hz)")
        ax.set_ylabel("speed (rpm)")
        return fig

    plot = plot_waterfall

    def __repr__(self):
        return f"<raceway.SweepResult {self.dir}: {len(next(iter(self.arrays.values()), []))} cases>"
