"""Make the coordinate file of this example: a random gas of non-overlapping spheres.

Random sequential placement in a periodic cube, as `cdp3D -gas` does (guide 2.1):
200 particles of mean radius 50 microm (+-5 %, uniform), relative density 0.30.
Run: python make_coord.py  (writes gas200, refuses to overwrite it).
"""

import math

import numpy as np

from dp3d_lmp.translators.coordfile import CoordFile, Particle, in_millimetres, write_coord

N, R_MEAN, SPREAD, DENSITY, SEED = 200, 50.0e-6, 0.05, 0.30, 2

rng = np.random.default_rng(SEED)
radii = R_MEAN * (1.0 + SPREAD * (2.0 * rng.random(N) - 1.0))
side = (sum(4.0 / 3.0 * math.pi * r**3 for r in radii) / DENSITY) ** (1.0 / 3.0)
placed: list[tuple[np.ndarray, float]] = []
for r in sorted(radii, reverse=True):
    while True:
        x = (rng.random(3) - 0.5) * side
        ok = True
        for y, ry in placed:
            d = x - y
            d -= side * np.round(d / side)  # periodic images
            if d @ d < (r + ry) ** 2:
                ok = False
                break
        if ok:
            placed.append((x, r))
            break
particles = tuple(
    Particle(1, "cu", float(x[0]), float(x[1]), float(x[2]), float(r), tagged=(k < 2))
    for k, (x, r) in enumerate(placed)
)
h = side / 2.0
packing = CoordFile(box=(-h, -h, -h, h, h, h), particles=particles)
write_coord(in_millimetres(packing, "m"), "gas200")     # dp3D 3.6's layout, in mm
