from os import PathLike
from pathlib import Path
from typing import Any, Callable, Mapping, Sequence

import numpy as np
import numpy.typing as npt

_Path = str | PathLike[str]
_Progress = bool | Callable[[float, str], Any] | None

class Error(Exception): ...

class SceneError(Error, ValueError):
    file: str
    line: int | None
    key: str
    from_override: bool
    message: str

class RunFailed(Error):
    message: str
    time: float
    dir: str
    state_entry: str | None
    summary: dict | None
    result: RunResult | None

class RunInterrupted(KeyboardInterrupt):
    time: float
    dir: str
    cause: str | None
    summary: dict | None
    result: RunResult | None

class Result:
    kind: str
    def to_dict(self) -> dict: ...
    def save(self, path: _Path) -> None: ...
    @staticmethod
    def load(path: _Path) -> Result: ...

class ModalResult(Result):
    json_text: str
    speed_rpm: float
    frequencies_hz: npt.NDArray[np.float64]
    damping_ratios: npt.NDArray[np.float64]
    whirl: npt.NDArray[np.str_]
    eigenvalues: npt.NDArray[np.complex128]
    shapes: npt.NDArray[np.complex128]
    nodes: list[str]
    node_x: npt.NDArray[np.float64]
    rigid_body_roots: int
    divergent_roots: list[float]
    def plot(self, modes: Sequence[int] | None = ..., dof: int = ..., backend: str = ...) -> Any: ...

class CampbellResult(Result):
    csv: str
    criticals_text: str
    criticals: dict
    critical_speeds_rpm: npt.NDArray[np.float64]
    speeds_rpm: npt.NDArray[np.float64]
    frequencies_hz: npt.NDArray[np.float64]
    damping_ratios: npt.NDArray[np.float64]
    whirl: npt.NDArray[np.str_]
    def plot(self, orders: Sequence[float] | None = ..., backend: str = ...) -> Any: ...

class UnbalanceResult(Result):
    csv: str
    node: str
    speeds_rpm: npt.NDArray[np.float64]
    u_y: npt.NDArray[np.complex128]
    u_z: npt.NDArray[np.complex128]
    def plot(self, backend: str = ...) -> Any: ...

class StaticResult(Result):
    json_text: str
    csv: str
    speed_rpm: float
    nodes: list[str]
    x: npt.NDArray[np.float64]
    displacement: npt.NDArray[np.float64]
    def plot(self, backend: str = ...) -> Any: ...

class QuasistaticResult(Result):
    json_text: str
    data: dict
    @property
    def bearings(self) -> list[dict]: ...
    def __getitem__(self, k: str) -> Any: ...
    def balls(self, bearing: str) -> dict[str, npt.NDArray[np.float64]]: ...
    def plot(self, bearing: str | None = ..., backend: str = ...) -> Any: ...

class Channels:
    names: list[str]
    units: dict[str, str]
    def __getitem__(self, name: str) -> npt.NDArray[np.float64]: ...
    def __contains__(self, name: object) -> bool: ...
    def __len__(self) -> int: ...
    def keys(self) -> list[str]: ...

class Balls:
    def names(self) -> list[str]: ...
    def columns(self, attr: str) -> list[str]: ...
    def __getattr__(self, attr: str) -> npt.NDArray[np.float64]: ...

class Element:
    name: str
    balls: Balls
    channels: dict[str, npt.NDArray[np.float64]]
    def __getitem__(self, key: str) -> npt.NDArray[np.float64]: ...

class RunResult:
    dir: Path
    data: npt.NDArray[np.float64]
    time: npt.NDArray[np.float64]
    channels: Channels
    rate_hz: float | None
    def __init__(self, dir: _Path) -> None: ...
    @property
    def summary(self) -> dict: ...
    @property
    def status(self) -> str: ...
    @property
    def metrics(self) -> dict: ...
    def element(self, name: str) -> Element: ...
    def bearing(self, name: str) -> Element: ...
    def spectrum(self, channel: str) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.float64]]: ...
    def orbit(self, node: str) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.float64]]: ...
    def plot(self, *channels: str, backend: str = ...) -> Any: ...

class SweepResult:
    dir: Path
    csv: str
    columns: list[str]
    arrays: dict[str, np.ndarray]
    table: Any
    waterfall: npt.NDArray[np.float64] | None
    waterfall_frequencies: npt.NDArray[np.float64] | None
    waterfall_speeds: npt.NDArray[np.float64] | None
    info: dict
    failed: list[tuple[int, str, str]]
    def case(self, index: int) -> RunResult: ...
    def plot_waterfall(self, backend: str = ...) -> Any: ...
    def plot(self, backend: str = ...) -> Any: ...

class Scene:
    @classmethod
    def from_toml(cls, text: str, *, dir: _Path = ..., file: str = ...) -> Scene: ...
    @classmethod
    def from_dict(cls, table: Mapping[str, Any], *, dir: _Path = ...) -> Scene: ...
    def copy(self) -> Scene: ...
    def set(self, key: str, value: Any) -> Scene: ...
    @property
    def overrides(self) -> list[str]: ...
    @property
    def table(self) -> dict: ...
    def to_toml(self) -> str: ...
    def info(self) -> str: ...
    def modal(self, speed: str | float = ..., modes: int = ..., lateral: bool = ...) -> ModalResult: ...
    def campbell(self, speeds: str, modes: int = ..., orders: Sequence[float] = ..., max_damping_ratio: float = ...) -> CampbellResult: ...
    def unbalance(self, speeds: str, node: str | int) -> UnbalanceResult: ...
    def static(self, speed: str | float = ...) -> StaticResult: ...
    def quasistatic(self, bearing: str | None = ..., speed: str | float | None = ..., traction: bool = ...) -> QuasistaticResult: ...
    def run(self, duration: str | float | None = ..., out: _Path | None = ..., progress: _Progress = ...) -> RunResult: ...

def load(path: _Path, set: Mapping[str, Any] | None = ...) -> Scene: ...
def open_run(dir: _Path) -> RunResult: ...
def sweep(
    scene: Scene,
    speeds: str,
    vary: Mapping[str, str | Sequence[Any]] | None = ...,
    jobs: int | None = ...,
    out: _Path | None = ...,
    duration: str | float | None = ...,
    settle: str | float | None = ...,
    channels: Sequence[str] = ...,
    waterfall: str | None = ...,
    progress: _Progress = ...,
) -> SweepResult: ...
def example_scene(name: str) -> Path: ...
