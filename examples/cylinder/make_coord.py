"""Make this example's coordinate file, cyl_p51 (guide 2.6): particles between two
concentric cylinders along z, periodic along z.

The guide's file (400 particles of radius 1 mm, made with cdp3D -cut_cyl) is not
distributed. Ours: 400 particles of mean radius 1 mm (+-5 %, uniform) placed at random
without overlap (random sequential addition, as cdp3D -gas does) in the annulus between
an inner cylinder of radius 2.5 mm and an outer one of radius 8.47 mm (the guide's box
half-width), periodic along z, at a relative density of 0.25 (a gas: random addition
in a 3-diameter-wide annulus stalls well below the guide's 0.51). The cylinders are
objects of material 0.
Run: python make_coord.py  (writes cyl_p51, refuses to overwrite it).
"""

import math

import numpy as np

from dp3d_lmp.translators.coordfile import (
    CoordFile,
    CoordObject,
    ObjectKind,
    Particle,
    in_millimetres,
    write_coord,
)

N, R_MEAN, SPREAD, DENSITY, SEED = 400, 1.0e-3, 0.05, 0.25, 4
R_OUT, R_IN = 8.47e-3, 2.5e-3

rng = np.random.default_rng(SEED)
radii = R_MEAN * (1.0 + SPREAD * (2.0 * rng.random(N) - 1.0))
solid = sum(4.0 / 3.0 * math.pi * r ** 3 for r in radii)
length = solid / (DENSITY * math.pi * (R_OUT ** 2 - R_IN ** 2))
placed: list[tuple[np.ndarray, float]] = []
for r in sorted(radii, reverse=True):
    for _attempt in range(200000):
        rho = math.sqrt(rng.uniform((R_IN + r) ** 2, (R_OUT - r) ** 2))   # uniform in area
        phi = rng.uniform(0.0, 2.0 * math.pi)
        x = np.array([rho * math.cos(phi), rho * math.sin(phi),
                      (rng.random() - 0.5) * length])
        ok = True
        for y, ry in placed:
            d = x - y
            d[2] -= length * round(d[2] / length)      # periodic along z
            if d @ d < (r + ry) ** 2:
                ok = False
                break
        if ok:
            placed.append((x, r))
            break
    else:
        raise SystemExit(f"random addition stalled after {len(placed)} particles")
particles = tuple(Particle(1, "cu", float(x[0]), float(x[1]), float(x[2]), float(r))
                  for x, r in placed)
walls = (CoordObject(0, ObjectKind.CYLINDER, (0.0, 0.0, 1.0, R_OUT), axis_point=(0.0, 0.0, 0.0)),
         CoordObject(0, ObjectKind.CYLINDER, (0.0, 0.0, 1.0, R_IN), axis_point=(0.0, 0.0, 0.0)))
h = length / 2.0
packing = CoordFile(box=(-R_OUT, -R_OUT, -h, R_OUT, R_OUT, h), particles=particles,
                    objects=walls)
write_coord(in_millimetres(packing, "m"), "cyl_p51")     # dp3D 3.6's layout, in mm
