"""Make this example's coordinate file, p4kpartp5 (guide 2.7): particles in a cylinder
along z closed by two pistons, planes normal to z.

The guide's file (4000 particles, its name says a relative density of 0.51) is not
distributed. Ours: N particles (4000 by default) of mean radius R (0.5 mm, +-5 %, uniform)
placed at random without overlap (random sequential addition, as cdp3D -gas does) in a
cylinder of height twice its radius, at a relative density of 0.30 (random addition
stalls well below the guide's 0.51; the compaction starts from a looser gas). The
cylinder (radius Rc, axis z through the origin) and the two pistons (z = +-H/2) are
objects of material 0; the top piston and the cylinder carry '. stress_ref' (guide 4.5:
the axial and the radial stresses of Fig. 10 are theirs).

Run: python make_coord.py [N] [FILE]  (writes p4kpartp5, refuses to overwrite it), then
     dp3d-lmp voronoi p4kpartp5     (p4kpartp5_voronoi_dens, which large_dens needs).
"""

import math
import sys

import numpy as np

from dp3d_lmp.translators.coordfile import (
    CoordFile,
    CoordObject,
    ObjectKind,
    Particle,
    in_millimetres,
    write_coord,
)

R_MEAN, SPREAD, DENSITY, SEED = 0.5e-3, 0.05, 0.30, 7


def place(n: int, rng: np.random.Generator) -> tuple[list[tuple[np.ndarray, float]], float]:
    radii = sorted(R_MEAN * (1.0 + SPREAD * (2.0 * rng.random(n) - 1.0)), reverse=True)
    solid = sum(4.0 / 3.0 * math.pi * r ** 3 for r in radii)
    rc = (solid / (DENSITY * 2.0 * math.pi)) ** (1.0 / 3.0)     # pi Rc^2 (2 Rc) = V / rho
    cell = 2.0 * max(radii)
    grid: dict[tuple[int, int, int], list[int]] = {}
    placed: list[tuple[np.ndarray, float]] = []
    for r in radii:
        for _attempt in range(200000):
            rho = math.sqrt(rng.uniform(0.0, (rc - r) ** 2))    # uniform in the section
            phi = rng.uniform(0.0, 2.0 * math.pi)
            x = np.array([rho * math.cos(phi), rho * math.sin(phi),
                          rng.uniform(-rc + r, rc - r)])
            key = tuple(int(math.floor(v / cell)) for v in x)
            near = (k for dx in (-1, 0, 1) for dy in (-1, 0, 1) for dz in (-1, 0, 1)
                    for k in grid.get((key[0] + dx, key[1] + dy, key[2] + dz), ()))
            if all(np.sum((x - placed[k][0]) ** 2) >= (r + placed[k][1]) ** 2 for k in near):
                grid.setdefault(key, []).append(len(placed))
                placed.append((x, r))
                break
        else:
            raise SystemExit(f"random addition stalled after {len(placed)} particles")
    return placed, rc


def main() -> None:
    n = int(sys.argv[1]) if len(sys.argv) > 1 else 4000
    name = sys.argv[2] if len(sys.argv) > 2 else "p4kpartp5"
    placed, rc = place(n, np.random.default_rng(SEED))
    particles = tuple(Particle(1, "cu", float(x[0]), float(x[1]), float(x[2]), float(r))
                      for x, r in placed)
    objects = (CoordObject(0, ObjectKind.CYLINDER, (0.0, 0.0, 1.0, rc), axis_point=(0.0, 0.0, 0.0),
                           stress_ref=True),
               CoordObject(0, "plane", (0.0, 0.0, 1.0, rc), stress_ref=True),
               CoordObject(0, "plane", (0.0, 0.0, -1.0, rc)))
    packing = CoordFile(box=(-rc, -rc, -rc, rc, rc, rc), particles=particles, objects=objects)
    write_coord(in_millimetres(packing, "m"), name)     # dp3D 3.6's layout, in mm


if __name__ == "__main__":
    main()
