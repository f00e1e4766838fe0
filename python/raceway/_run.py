"""``RunResult``: a run folder (``raceway run --out DIR``) as numpy arrays.

``channels.npy`` is loaded once (memory-mapped); ``channels[name]`` and the per-element groups
are views into it: no copy per channel and no Python object per sample.
"""

from __future__ import annotations

import json
import re
from pathlib import Path

import numpy as np

from . import _native

_BALL = re.compile(r"^(?P<element>.+?)\.(?P<group>[^.]+)\.ball(?P<k>\d+)\.(?P<q>[^.]+)$")


class Channels:
    """The recorded channels by name (``channels["disk.position.y"]``), each a read-only view
    of a column of ``channels.npy``; ``units[name]`` its SI unit."""

    def __init__(self, data, names, units):
        self._data, self._index = data, {n: i for i, n in enumerate(names)}
        self.names, self.units = list(names), dict(zip(names, units))

    def __getitem__(self, name) -> np.ndarray:
        try:
            return self._data[:, self._index[name]]
        except KeyError:
            near = [n for n in self.names if n.startswith(name)][:8]
            raise KeyError(f"no channel {name!r}" + (f"; channels starting so: {near}" if near else "")) from None

    def __contains__(self, name):
        return name in self._index

    def __iter__(self):
        return iter(self.names)

    def __len__(self):
        return len(self.names)

    def keys(self):
        return list(self.names)


class Balls:
    """The per-ball channels of an element as arrays shaped (samples, balls). An attribute is
    ``<quantity>_<race>`` for the race contacts (``load_inner``, ``contact_angle_outer``,
    ``slip_speed_inner``) and the quantity itself for the other groups (``pocket_force``,
    ``orbital_speed``); ``names()`` lists them, ``columns(attr)`` the channels behind one."""

    def __init__(self, data, groups):
        self._data, self._groups = data, groups

    def names(self):
        return sorted(self._groups)

    def columns(self, attr):
        return [c for _, c, _ in sorted(self._groups[attr])]

    def __getattr__(self, attr):
        if attr.startswith("_"):
            raise AttributeError(attr)
        try:
            cols = [i for _, _, i in sorted(self._groups[attr])]
        except KeyError:
            raise AttributeError(f"no ball quantity {attr!r}; have {self.names()}") from None
        return self._data[:, cols]

    def __dir__(self):
        return self.names()


class Element:
    """The channels of one component or element (``result.bearing("left")``): ``balls`` per
    ball as (samples, balls) arrays, ``channels`` the others by their name after the element's
    (``result.bearing("left")["land.cage_speed"]``)."""

    def __init__(self, name, data, names):
        self.name = name
        groups: dict = {}
        self.channels = {}
        for i, n in enumerate(names):
            m = _BALL.match(n)
            if m and m["element"] == name:
                g = m["group"]
                attr = f"{m['q']}_{g[:-5]}" if g.endswith("_race") else m["q"]
                groups.setdefault(attr, []).append((int(m["k"]), n, i))
            elif n.startswith(name + "."):
                self.channels[n[len(name) + 1 :]] = data[:, i]
        if not groups and not self.channels:
            raise KeyError(f"the run recorded no channel of {name!r}")
        self.balls = Balls(data, groups)

    def __getitem__(self, key):
        return self.channels[key]


class RunResult:
    """A run folder: ``time``, ``channels``, ``summary`` (summary.json), ``metrics``
    (metrics.json: the report's numbers), ``status``; ``bearing(name)``, ``spectrum(channel)``,
    ``orbit(node)``, ``plot(...)``. ``raceway.open_run(dir)`` opens any CLI run folder."""

    def __init__(self, dir):
        self.dir = Path(dir)
        index = json.loads((self.dir / "index.json").read_text())
        cols = index["columns"]
        path = self.dir / index.get("file", "channels.npy")
        data = np.load(path, mmap_mode="r")
        if data.ndim == 1:
            data = data.reshape(-1, len(cols))
        self.data = data
        self.rate_hz = index.get("rate_hz")
        names = [c["name"] for c in cols]
        self.time = data[:, 0]
        self.channels = Channels(data[:, 1:], names[1:], [c["unit"] for c in cols[1:]])
        self._metrics = None

    @property
    def summary(self) -> dict:
        p = self.dir / "summary.json"
        return json.loads(p.read_text()) if p.exists() else {}

    @property
    def status(self) -> str:
        return self.summary.get("status", "unknown")

    @property
    def metrics(self) -> dict:
        """metrics.json (written by a completed run), else computed now the same way."""
        if self._metrics is None:
            p = self.dir / "metrics.json"
            self._metrics = json.loads(p.read_text()) if p.exists() else json.loads(_native.metrics(str(self.dir)))
        return self._metrics

    def element(self, name) -> Element:
        """The channels of the component or element ``name``, grouped."""
        return Element(name, self.channels._data, self.channels.names)

    bearing = element

    def spectrum(self, channel):
        """(frequencies Hz, amplitudes) of the Hann amplitude spectrum (mean removed) of a
        channel, as ``raceway sweep`` takes it."""
        return _native.spectrum(str(self.dir), channel)

    def orbit(self, node):
        """(u_y, u_z) of a node (``"rotor.n5"``), views of ``channels``."""
        return self.channels[f"{node}.u_y"], self.channels[f"{node}.u_z"]

    def plot(self, *channels, backend="matplotlib"):
        """Time traces of the channels named (ms on the x axis)."""
        from ._results import _figure

        fig = _figure(backend)
        for c in channels:
            if backend == "plotly":
                fig.add_scatter(x=self.time * 1e3, y=self.channels[c], name=c)
            else:
                fig.gca().plot(self.time * 1e3, self.channels[c], label=c)
        if backend != "plotly":
            fig.gca().set_xlabel("time (ms)")
            fig.gca().legend(fontsize=8)
        return fig

    def __repr__(self):
        return f"<raceway.RunResult {self.dir} {self.status}: {len(self.time)} samples of {len(self.channels)} channels>"


def open_run(dir) -> RunResult:
    """Open a run folder written by ``raceway run`` or ``Scene.run``."""
    return RunResult(dir)
