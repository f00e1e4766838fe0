"""Results of the analyses: numpy arrays, ``to_dict()``, ``save()``/``load()``, ``plot()``.

Each result keeps the text the CLI writes for it (``json_text`` or ``csv``), so that what Python
and the CLI produce can be compared byte for byte.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np


def _plain(v):
    """A JSON-able copy: arrays as lists, complex numbers as [re, im]."""
    if isinstance(v, np.ndarray):
        if np.iscomplexobj(v):
            return np.stack([v.real, v.imag], axis=-1).tolist()
        return v.tolist()
    if isinstance(v, dict):
        return {k: _plain(x) for k, x in v.items()}
    if isinstance(v, (list, tuple)):
        return [_plain(x) for x in v]
    return v


def _complex(v) -> np.ndarray:
    """The inverse of ``_plain`` for complex arrays ([re, im] pairs), signs of zeros kept."""
    a = np.asarray(v, dtype=float)
    out = np.empty(a.shape[:-1], dtype=complex)
    out.real, out.imag = a[..., 0], a[..., 1]
    return out


def _figure(backend):
    if backend == "plotly":
        import plotly.graph_objects as go

        return go.Figure()
    if backend != "matplotlib":
        raise ValueError(f"backend {backend!r}: use 'matplotlib' or 'plotly'")
    import matplotlib

    if matplotlib.get_backend().lower() not in ("agg",) and not _interactive():
        matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt.figure(figsize=(9, 5))


def _interactive():
    import sys

    return hasattr(sys, "ps1") or "IPython" in sys.modules


class Result:
    """Common behaviour of the results."""

    kind = "result"

    def to_dict(self) -> dict:
        """Everything the result holds, JSON-able (complex values as [re, im])."""
        return _plain(self._fields())

    def save(self, path) -> None:
        """Write the result as JSON (``load`` reads it back)."""
        Path(path).write_text(json.dumps({"kind": self.kind, "data": self._state()}) + "\n")

    @staticmethod
    def load(path) -> "Result":
        """Read a result written by ``save``."""
        d = json.loads(Path(path).read_text())
        cls = {c.kind: c for c in Result.__subclasses__()}[d["kind"]]
        return cls._from_state(d["data"])

    def __repr__(self):
        return f"<raceway.{type(self).__name__}>"


class ModalResult(Result):
    """Modal analysis at one speed (``raceway modal``).

    Attributes: ``speed_rpm``; per mode ``frequencies_hz``, ``damping_ratios``, ``whirl``
    (str), ``eigenvalues`` (complex, 1/s); ``shapes`` complex (modes, nodes, 5) with the DOFs
    (u_x, u_y, u_z, θ_y, θ_z) of each node of ``nodes`` at axial position ``node_x`` (m);
    ``json_text`` is what ``raceway modal --json`` prints.
    """

    kind = "modal"

    @classmethod
    def _make(cls, text, shapes, details):
        r = cls()
        r.json_text = text
        d = json.loads(text)
        r.speed_rpm = d["speed_rpm"]
        r.frequencies_hz = np.array([m["frequency_hz"] for m in d["modes"]], dtype=float)
        r.damping_ratios = np.array([m["damping_ratio"] for m in d["modes"]], dtype=float)
        r.whirl = np.array([m["whirl"] for m in d["modes"]], dtype=str)
        r.shapes = np.asarray(shapes)
        r.nodes = list(details["nodes"])
        r.node_x = np.array(details["node_x"], dtype=float)
        r.eigenvalues = _complex(np.array(details["eigenvalues"], dtype=float).reshape(-1, 2))
        r.rigid_body_roots = details["rigid_body_roots"]
        r.divergent_roots = list(details["divergent_roots"])
        return r

    def _fields(self):
        return {k: getattr(self, k) for k in ("speed_rpm", "frequencies_hz", "damping_ratios", "whirl", "eigenvalues", "shapes", "nodes", "node_x", "rigid_body_roots", "divergent_roots")}

    def _state(self):
        d = self.to_dict()
        d["json_text"] = self.json_text
        d["details"] = {"nodes": d["nodes"], "node_x": d["node_x"], "eigenvalues": d["eigenvalues"], "rigid_body_roots": d["rigid_body_roots"], "divergent_roots": d["divergent_roots"]}
        return d

    @classmethod
    def _from_state(cls, d):
        shapes = _complex(d["shapes"]) if d["shapes"] else np.zeros((0, len(d["nodes"]), 5), complex)
        return cls._make(d["json_text"], shapes, d["details"])

    def plot(self, modes=None, dof=1, backend="matplotlib"):
        """The mode shapes: |u_y| (``dof`` 1; 2 for u_z) along the rotor, one line per mode."""
        fig = _figure(backend)
        modes = range(len(self.frequencies_hz)) if modes is None else modes
        x = self.node_x * 1e3
        for k in modes:
            y = self.shapes[k, :, dof]
            amp = np.abs(y) / (np.abs(y).max() or 1.0)
            label = f"{k + 1}: {self.frequencies_hz[k]:.1f} Hz ({self.whirl[k]})"
            if backend == "plotly":
                fig.add_scatter(x=x, y=amp, name=label)
            else:
                fig.gca().plot(x, amp, marker="o", label=label)
        if backend == "plotly":
            fig.update_layout(xaxis_title="x (mm)", yaxis_title="|shape| (normalised)", title=f"Mode shapes at {self.speed_rpm} rpm")
        else:
            ax = fig.gca()
            ax.set_xlabel("x (mm)")
            ax.set_ylabel("|shape| (normalised)")
            ax.set_title(f"Mode shapes at {self.speed_rpm} rpm")
            ax.legend(fontsize=8)
        return fig


class CampbellResult(Result):
    """A Campbell diagram (``raceway campbell``): ``speeds_rpm`` (S,), ``frequencies_hz``,
    ``damping_ratios`` (S, modes; NaN where a speed has fewer modes), ``whirl`` (S, modes,
    str), ``criticals`` (the dict of criticals.json), ``critical_speeds_rpm``; ``csv`` and
    ``criticals_text`` are campbell.csv and criticals.json as the CLI writes them."""

    kind = "campbell"

    @classmethod
    def _make(cls, csv, criticals, table):
        r = cls()
        r.csv, r.criticals_text = csv, criticals
        r.criticals = json.loads(criticals)
        r.critical_speeds_rpm = np.array(r.criticals.get("critical_speeds_rpm", []), dtype=float)
        r.speeds_rpm = np.array(table["speeds_rpm"], dtype=float)
        n = max((len(row) for row in table["frequency_hz"]), default=0)

        def grid(rows, fill, dtype):
            a = np.full((len(rows), n), fill, dtype=dtype)
            for i, row in enumerate(rows):
                a[i, : len(row)] = row
            return a

        r.frequencies_hz = grid(table["frequency_hz"], np.nan, float)
        r.damping_ratios = grid(table["damping_ratio"], np.nan, float)
        r.whirl = grid(table["whirl"], "", object).astype(str)
        r._table = table
        return r

    def _fields(self):
        return {k: getattr(self, k) for k in ("speeds_rpm", "frequencies_hz", "damping_ratios", "whirl", "criticals")}

    def _state(self):
        return {"csv": self.csv, "criticals": self.criticals_text, "table": self._table}

    @classmethod
    def _from_state(cls, d):
        return cls._make(d["csv"], d["criticals"], d["table"])

    def plot(self, orders=None, backend="matplotlib"):
        """Frequencies against speed (forward whirl solid, backward dashed), the order lines
        and the critical speeds."""
        fig = _figure(backend)
        orders = self.criticals.get("orders", [1]) if orders is None else orders
        for k in range(self.frequencies_hz.shape[1]):
            f = self.frequencies_hz[:, k]
            if backend == "plotly":
                fig.add_scatter(x=self.speeds_rpm, y=f, name=f"mode {k + 1}")
            else:
                fig.gca().plot(self.speeds_rpm, f, lw=1.2, label=f"mode {k + 1}")
        for o in orders:
            line = o * self.speeds_rpm / 60.0
            if backend == "plotly":
                fig.add_scatter(x=self.speeds_rpm, y=line, name=f"{o}×", line=dict(dash="dot", color="black"))
            else:
                fig.gca().plot(self.speeds_rpm, line, "k:", label=f"{o}×")
        if backend == "plotly":
            fig.update_layout(xaxis_title="speed (rpm)", yaxis_title="frequency (Hz)", title="Campbell diagram")
        else:
            ax = fig.gca()
            for c in self.critical_speeds_rpm:
                ax.axvline(c, color="red", lw=0.8, alpha=0.6)
            top = np.nanmax(self.frequencies_hz) if self.frequencies_hz.size else 1.0
            ax.set_ylim(0, 1.05 * top)
            ax.set_xlabel("speed (rpm)")
            ax.set_ylabel("frequency (Hz)")
            ax.set_title("Campbell diagram")
            ax.legend(fontsize=7, ncol=2)
        return fig


class UnbalanceResult(Result):
    """Steady unbalance response (``raceway unbalance``): ``node``, ``speeds_rpm``, complex
    ``u_y``, ``u_z`` (m); ``csv`` is response.csv as the CLI writes it."""

    kind = "unbalance"

    @classmethod
    def _make(cls, csv, node, rpm, y, z):
        r = cls()
        r.csv, r.node = csv, node
        r.speeds_rpm, r.u_y, r.u_z = np.asarray(rpm), np.asarray(y), np.asarray(z)
        return r

    def _fields(self):
        return {"node": self.node, "speeds_rpm": self.speeds_rpm, "u_y": self.u_y, "u_z": self.u_z}

    def _state(self):
        d = self.to_dict()
        d["csv"] = self.csv
        return d

    @classmethod
    def _from_state(cls, d):
        c = lambda v: _complex(np.array(v, dtype=float).reshape(-1, 2))  # noqa: E731
        return cls._make(d["csv"], d["node"], np.array(d["speeds_rpm"]), c(d["u_y"]), c(d["u_z"]))

    def plot(self, backend="matplotlib"):
        """Amplitudes |u_y| and |u_z| (µm) against speed."""
        fig = _figure(backend)
        for name, u in (("u_y", self.u_y), ("u_z", self.u_z)):
            if backend == "plotly":
                fig.add_scatter(x=self.speeds_rpm, y=np.abs(u) * 1e6, name=name)
            else:
                fig.gca().plot(self.speeds_rpm, np.abs(u) * 1e6, label=name)
        if backend != "plotly":
            ax = fig.gca()
            ax.set_xlabel("speed (rpm)")
            ax.set_ylabel(f"amplitude at {self.node} (µm)")
            ax.legend()
        return fig


class StaticResult(Result):
    """Static deflection (``raceway static``): ``nodes``, ``x`` (m), ``displacement`` (nodes,
    5); ``json_text`` is what ``raceway static --json`` prints."""

    kind = "static"

    @classmethod
    def _make(cls, text, csv):
        r = cls()
        r.json_text, r.csv = text, csv
        d = json.loads(text)
        r.speed_rpm, r.nodes = d["speed_rpm"], d["nodes"]
        r.x = np.array(d["x"], dtype=float)
        r.displacement = np.array(d["displacement"], dtype=float).reshape(-1, 5)
        return r

    def _fields(self):
        return json.loads(self.json_text)

    def _state(self):
        return {"json_text": self.json_text, "csv": self.csv}

    @classmethod
    def _from_state(cls, d):
        return cls._make(d["json_text"], d["csv"])

    def plot(self, backend="matplotlib"):
        """u_y and u_z (µm) along the rotor."""
        fig = _figure(backend)
        for j, name in ((1, "u_y"), (2, "u_z")):
            if backend == "plotly":
                fig.add_scatter(x=self.x * 1e3, y=self.displacement[:, j] * 1e6, name=name)
            else:
                fig.gca().plot(self.x * 1e3, self.displacement[:, j] * 1e6, marker="o", label=name)
        if backend != "plotly":
            ax = fig.gca()
            ax.set_xlabel("x (mm)")
            ax.set_ylabel("deflection (µm)")
            ax.legend()
        return fig


class QuasistaticResult(Result):
    """The bearings' quasi-static equilibrium: the dict ``raceway quasistatic --json`` prints
    (``result["bearings"]``), with per bearing numpy arrays of its balls via ``balls(name)``;
    ``json_text`` is the CLI's text."""

    kind = "quasistatic"

    @classmethod
    def _make(cls, text):
        r = cls()
        r.json_text = text
        r.data = json.loads(text)
        return r

    def __getitem__(self, k):
        return self.data[k]

    @property
    def bearings(self) -> list:
        return self.data["bearings"]

    def balls(self, bearing: str) -> dict:
        """The per-ball values of ``bearing`` as arrays (one entry per ball)."""
        b = next(b for b in self.bearings if b["name"] == bearing)
        rows = b.get("balls", [])
        keys = rows[0].keys() if rows else []
        return {k: np.array([row[k] if row[k] is not None else np.nan for row in rows], dtype=float) for k in keys}

    def _fields(self):
        return self.data

    def _state(self):
        return {"json_text": self.json_text}

    @classmethod
    def _from_state(cls, d):
        return cls._make(d["json_text"])

    def plot(self, bearing=None, backend="matplotlib"):
        """Inner and outer contact loads against ball azimuth."""
        fig = _figure(backend)
        names = [b["name"] for b in self.bearings] if bearing is None else [bearing]
        for n in names:
            b = self.balls(n)
            if not b:
                continue
            for k in ("load_inner_n", "load_outer_n"):
                if backend == "plotly":
                    fig.add_scatter(x=b["azimuth_deg"], y=b[k], name=f"{n} {k}")
                else:
                    fig.gca().plot(b["azimuth_deg"], b[k], marker="o", label=f"{n} {k}")
        if backend != "plotly":
            ax = fig.gca()
            ax.set_xlabel("azimuth (°)")
            ax.set_ylabel("contact load (N)")
            ax.legend(fontsize=8)
        return fig
