"""The paper's Fig. 14: vibration of the rotor disk (horizontal, vertical, axial) against speed
for the preloads 250, 590 and 1180 N of both bearings of the asymmetric Table 2 system.

    python python/examples/fig14_preload.py                      # 2000:10000:2000rpm, 0.1 s per case
    python python/examples/fig14_preload.py --speeds 5400rpm --duration "5 ms" --settle "2 ms"

Each case is a full dynamic run (every ball and both cages as bodies), so the default grid
takes a while; the figure is fig14_preload.png (amplitude = half peak-to-peak after the settle
phase, as sweep.csv gives it).
"""

import argparse

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import raceway  # noqa: E402

p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
p.add_argument("--speeds", default="2000:10000:2000rpm")
p.add_argument("--duration", default="0.1 s")
p.add_argument("--settle", default="0.05 s")
p.add_argument("--jobs", type=int, default=None)
p.add_argument("--out", default="fig14_preload.png")
a = p.parse_args()

scene = raceway.load(raceway.example_scene("paper-table2-asymmetric"))
preloads = ["250 N", "590 N", "1180 N"]
result = raceway.sweep(
    scene,
    speeds=a.speeds,
    vary={"left.dynamics.preload+right.dynamics.preload": preloads},
    duration=a.duration,
    settle=a.settle,
    channels=["rotor.n5.u_y", "rotor.n5.u_z", "rotor.n5.u_x"],
    jobs=a.jobs,
)
t = result.arrays
key = "left.dynamics.preload+right.dynamics.preload"
labels = t.get(key, t.get("left.dynamics.preload"))
fig, axes = plt.subplots(1, 3, figsize=(13, 4))
for ax, (ch, title) in zip(axes, [("u_y", "a horizontal"), ("u_z", "b vertical"), ("u_x", "c axial")]):
    for pre in preloads:
        rows = np.array([str(v).replace(" ", "") == pre.replace(" ", "") for v in labels])
        ax.plot(t["speed_rpm"][rows], t[f"rotor.n5.{ch}.amplitude"][rows] * 1e6, marker="o", label=f"preload {pre}")
    ax.set_title(f"{title} vibration of the disk")
    ax.set_xlabel("speed (rpm)")
    ax.set_ylabel("amplitude (µm)")
    ax.legend(fontsize=8)
fig.tight_layout()
fig.savefig(a.out, dpi=110)
print(f"wrote {a.out} ({len(t['speed_rpm'])} cases in {result.dir})")
