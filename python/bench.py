"""Overhead of the Python package (a benchmark, not a test):

    python python/bench.py [--bin target/debug/raceway]

1. `scene.modal()` against the CLI's in-process time: `raceway modal --json` (best of N) less the
   start of a CLI process (`raceway --version`, best of N), so what is left is the CLI's own work
   (scene load, analysis, JSON), the work the Python call repeats before it makes numpy arrays;
2. a 1 s run's channels reaching numpy: `open_run(dir)` and every channel read as an array.
"""

import argparse
import subprocess
import tempfile
import time

import numpy as np

import raceway

p = argparse.ArgumentParser()
p.add_argument("--bin", default=str(raceway.example_scene("quickstart-jeffcott").parents[1] / "target" / "debug" / "raceway"))
p.add_argument("--repeat", type=int, default=7)
a = p.parse_args()


def best(f, n):
    t = []
    for _ in range(n):
        s = time.perf_counter()
        f()
        t.append(time.perf_counter() - s)
    return min(t)


path = raceway.example_scene("rotor-table2-ball-bearings")
scene = raceway.load(path)
py = best(lambda: scene.modal(speed="5400 rpm"), a.repeat)
cli = best(lambda: subprocess.run([a.bin, "modal", str(path), "--speed", "5400 rpm", "--json"], check=True, capture_output=True), a.repeat)
start = best(lambda: subprocess.run([a.bin, "--version"], check=True, capture_output=True), a.repeat)
inproc = cli - start
print(
    f"modal ({path.name}, 5400 rpm): Python {py * 1e3:.1f} ms, CLI process {cli * 1e3:.1f} ms "
    f"(start {start * 1e3:.1f} ms, in-process {inproc * 1e3:.1f} ms); Python / CLI in-process {py / inproc:.3f}"
)

with tempfile.TemporaryDirectory() as d:
    r = raceway.load(raceway.example_scene("quickstart-jeffcott")).run(duration="1 s", out=d, progress=False)
    n, m = r.data.shape

    def to_numpy():
        res = raceway.open_run(d)
        return [np.asarray(res.channels[c]).sum() for c in res.channels]

    t = best(to_numpy, a.repeat)
    print(f"1 s run ({n} samples × {m} columns, {n * m * 8 / 1e6:.1f} MB): open_run + every channel as numpy {t * 1e3:.2f} ms")
