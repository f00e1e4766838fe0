"""raceway from Python: scenes, rotordynamic analyses, runs and sweeps of rolling-element
machines (ball bearings with every ball and cage, elastic rotors), with the CLI's results bit
for bit.

>>> import raceway
>>> scene = raceway.load(raceway.example_scene("rotor-table2-rigid"))
>>> m = scene.modal(speed="3000 rpm", modes=2)
>>> m.frequencies_hz.shape, m.shapes.shape
((2,), (2, 11, 5))
>>> m.whirl.tolist()
['backward', 'forward']
"""

from __future__ import annotations

import os
from pathlib import Path

from ._errors import Error, RunFailed, RunInterrupted, SceneError
from ._results import (
    CampbellResult,
    ModalResult,
    QuasistaticResult,
    Result,
    StaticResult,
    UnbalanceResult,
)
from ._run import RunResult, open_run
from ._scene import Scene, load
from ._sweep import SweepResult, sweep

__all__ = [
    "CampbellResult",
    "Error",
    "ModalResult",
    "QuasistaticResult",
    "Result",
    "RunFailed",
    "RunInterrupted",
    "RunResult",
    "Scene",
    "SceneError",
    "StaticResult",
    "SweepResult",
    "UnbalanceResult",
    "example_scene",
    "load",
    "open_run",
    "sweep",
]


def example_scene(name: str) -> Path:
    """The path of a scene of the repository's ``scenes/`` folder (``RACEWAY_SCENES`` names
    another folder), e.g. ``example_scene("quickstart-jeffcott")``."""
    root = os.environ.get("RACEWAY_SCENES")
    folder = Path(root) if root else Path(__file__).resolve().parents[2] / "scenes"
    p = folder / (name if name.endswith(".toml") else name + ".toml")
    if not p.exists():
        raise FileNotFoundError(f"{p}: no such scene (set RACEWAY_SCENES to the scenes folder)")
    return p
