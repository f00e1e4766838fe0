"""A Campbell diagram of the Table 2 rotor on its linearised ball bearings, with the critical
speeds of the 1× line, and the mode shapes at 5400 rpm.

    python python/examples/campbell.py            # writes campbell.png and modes.png
"""

import argparse

import matplotlib

matplotlib.use("Agg")

import raceway  # noqa: E402

p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
p.add_argument("--speeds", default="0:10000:250rpm")
a = p.parse_args()

scene = raceway.load(raceway.example_scene("rotor-table2-ball-bearings"))
c = scene.campbell(speeds=a.speeds, modes=6)
print("critical speeds (rpm):", ", ".join(f"{s:.0f}" for s in c.critical_speeds_rpm))
c.plot().savefig("campbell.png", dpi=110)
m = scene.modal(speed="5400 rpm", modes=4, lateral=True)
for f, z, w in zip(m.frequencies_hz, m.damping_ratios, m.whirl):
    print(f"{f:9.2f} Hz  ζ = {z:.4f}  {w}")
m.plot().savefig("modes.png", dpi=110)
print("wrote campbell.png and modes.png")
