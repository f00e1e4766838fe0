"""``Scene``: a scene file (or text, or dict) with ``--set`` overrides, and its analyses."""

from __future__ import annotations

import json
import os
import tempfile
from pathlib import Path
from typing import Any, Mapping

from . import _native
from ._results import (
    CampbellResult,
    ModalResult,
    QuasistaticResult,
    StaticResult,
    UnbalanceResult,
)


def _override_text(value: Any) -> str:
    """The ``--set`` value text of a Python value: a str as typed on the command line (TOML if
    it parses, else a string: ``"3 kg"``, ``"1e-9"``), anything else as its TOML literal."""
    if isinstance(value, str):
        return value
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, (int, float)):
        return repr(value)  # shortest round-trip text; TOML reads it back exactly (inf, nan too)
    return _native.json_to_toml(json.dumps(value), False)


class Scene:
    """A scene: the TOML the CLI reads, plus overrides with the keys and units of ``--set``.

    >>> import raceway
    >>> s = raceway.load(raceway.example_scene("quickstart-jeffcott"))
    >>> s.set("simulation.rtol", 1e-9).table["simulation"]["rtol"]
    1e-09
    >>> s.set("disk.mass", "3 kg").overrides
    ['simulation.rtol=1e-09', 'disk.mass=3 kg']
    """

    def __init__(self, *, path=None, text=None, file="<scene>", dir="."):
        self._path = None if path is None else os.fspath(path)
        self._text = text
        self._file = self._path if self._path is not None else file
        self._dir = os.fspath(dir)
        self._sets: list[str] = []
        _native.check(self)

    # --- construction ---------------------------------------------------------------------
    @classmethod
    def from_toml(cls, text: str, *, dir: str | os.PathLike = ".", file: str = "<toml>") -> "Scene":
        """A scene from TOML text; relative file paths in it resolve against ``dir``."""
        return cls(text=text, file=file, dir=dir)

    @classmethod
    def from_dict(cls, table: Mapping[str, Any], *, dir: str | os.PathLike = ".") -> "Scene":
        """A scene from a dict shaped as the TOML file (``{"simulation": {...}, "component":
        [...]}``)."""
        return cls(text=_native.json_to_toml(json.dumps(table), True), file="<dict>", dir=dir)

    def copy(self) -> "Scene":
        """An independent copy (its own overrides)."""
        c = Scene.__new__(Scene)
        c.__dict__.update(self.__dict__)
        c._sets = list(self._sets)
        return c

    # --- overrides ------------------------------------------------------------------------
    def set(self, key: str, value: Any) -> "Scene":
        """Override ``key`` as ``--set key=value`` does (checked at once; raises SceneError
        naming the key). Returns the scene, so calls chain."""
        text = f"{key}={_override_text(value)}"
        self._sets.append(text)
        try:
            _native.check(self)
        except Exception:
            self._sets.pop()
            raise
        return self

    @property
    def overrides(self) -> list[str]:
        """The overrides in force, as ``--set`` arguments."""
        return list(self._sets)

    @property
    def table(self) -> dict:
        """The scene after overrides, as a dict (what ``summary.json`` echoes)."""
        return json.loads(_native.table_json(self))

    def to_toml(self) -> str:
        """The scene after overrides as TOML text."""
        return _native.json_to_toml(_native.table_json(self), True)

    def info(self) -> str:
        """What ``raceway info`` prints: bodies, nodes, elements, channels."""
        return _native.info(self)

    def __repr__(self):
        sets = "".join(f" --set {s}" for s in self._sets)
        return f"<raceway.Scene {self._file}{sets}>"

    # --- analyses -------------------------------------------------------------------------
    def modal(self, speed: str | float = "0 rpm", modes: int = 8, lateral: bool = False) -> ModalResult:
        """``raceway modal --speed SPEED --modes N [--lateral]``. A number is rpm."""
        text, shapes, details = _native.modal(self, _speed(speed), modes, lateral)
        return ModalResult._make(text, shapes, json.loads(details))

    def campbell(self, speeds: str, modes: int = 8, orders=(1,), max_damping_ratio: float = 0.5) -> CampbellResult:
        """``raceway campbell --speeds START:STOP:STEPunit``."""
        csv, criticals, table = _native.campbell(self, speeds, modes, [float(o) for o in orders], max_damping_ratio)
        return CampbellResult._make(csv, criticals, json.loads(table))

    def unbalance(self, speeds: str, node: str | int) -> UnbalanceResult:
        """``raceway unbalance --speeds ... --node NODE``: steady response to the scene's
        unbalance elements."""
        csv, name, rpm, y, z = _native.unbalance(self, speeds, str(node))
        return UnbalanceResult._make(csv, name, rpm, y, z)

    def static(self, speed: str | float = "0 rpm") -> StaticResult:
        """``raceway static --speed SPEED``: deflection under gravity and constant loads."""
        text, csv = _native.statics(self, _speed(speed))
        return StaticResult._make(text, csv)

    def quasistatic(self, bearing: str | None = None, speed: str | float | None = None, traction: bool = False) -> QuasistaticResult:
        """``raceway quasistatic --json``: the bearings' quasi-static equilibrium."""
        text = _native.quasistatic(self, bearing, None if speed is None else _speed(speed), traction)
        return QuasistaticResult._make(text)

    # --- runs -----------------------------------------------------------------------------
    def run(self, duration: str | float | None = None, out: str | os.PathLike | None = None, progress=True):
        """``raceway run SCENE --out OUT [--duration T]`` (no report). ``out=None`` runs into a
        new temporary folder (kept: ``result.dir``). ``progress``: True shows a line on
        stderr, False nothing, a callable gets ``(fraction, message)``. Ctrl-C stops the run
        cleanly (``RunInterrupted``); a failure raises ``RunFailed`` with the partial result."""
        from ._run import RunResult
        from ._errors import RunFailed, RunInterrupted

        if out is None:
            out = tempfile.mkdtemp(prefix="raceway-run-")
        out = os.fspath(out)
        if isinstance(duration, (int, float)):
            duration = f"{float(duration)!r} s"
        cb = _progress_line if progress is True else (progress or None)
        try:
            _native.run(self, out, duration, cb)
        except (RunFailed, RunInterrupted) as e:
            e.result = RunResult(out)
            raise
        finally:
            if cb is _progress_line:
                _progress_line.end()
        return RunResult(out)

    def _file_for_sweep(self, out: Path) -> str:
        if self._path is not None:
            return self._path
        out.mkdir(parents=True, exist_ok=True)
        p = out / "input-scene.toml"
        p.write_text(self._text)
        return str(p)


def _speed(s) -> str:
    return f"{float(s)!r} rpm" if isinstance(s, (int, float)) else s


class _ProgressLine:
    """A one-line progress display on stderr."""

    def __init__(self):
        self.shown = False

    def __call__(self, fraction, message):
        import sys

        sys.stderr.write(f"\r[{'=' * int(40 * fraction):<40}] {100 * fraction:3.0f}%  {message}")
        sys.stderr.flush()
        self.shown = True

    def end(self):
        import sys

        if self.shown:
            sys.stderr.write("\n")
            self.shown = False


_progress_line = _ProgressLine()


def load(path: str | os.PathLike, set: Mapping[str, Any] | None = None) -> Scene:
    """Read a scene file as ``raceway CMD PATH --set K=V ...`` does.

    >>> import raceway
    >>> s = raceway.load(raceway.example_scene("quickstart-jeffcott"))
    >>> s
    <raceway.Scene ...quickstart-jeffcott.toml>
    """
    s = Scene(path=path)
    for k, v in (set or {}).items():
        s.set(k, v)
    return s
