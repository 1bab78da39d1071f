"""Geometry of a packing read from a coordinate file: contacts, coordination, density."""

from __future__ import annotations

import math

import numpy as np

from dp3d_lmp.translators.coordfile import CoordFile
from dp3d_lmp.translators.periodic import nearest_image


def box_size(c: CoordFile) -> np.ndarray:
    return np.array(c.box[3:]) - np.array(c.box[:3])


def relative_density(c: CoordFile) -> float:
    """Summed sphere volumes over the box volume."""
    solid = sum(4.0 / 3.0 * math.pi * p.radius ** 3 for p in c.particles)
    return solid / float(np.prod(box_size(c)))


def contact_pairs(c: CoordFile, periodic: tuple[bool, bool, bool] = (True, True, True)
                  ) -> np.ndarray:
    """Pairs (i, j), i < j (0-based), of overlapping spheres, periodic images included.

    Cells of the largest diameter keep it linear in the number of particles.
    """
    x = np.array([[p.x, p.y, p.z] for p in c.particles])
    r = np.array([p.radius for p in c.particles])
    size = box_size(c)
    lo = np.array(c.box[:3])
    cell = 2.0 * r.max()
    ncell = np.maximum(1, np.floor(size / cell).astype(int))
    idx = np.clip(np.floor((x - lo) / size * ncell).astype(int), 0, ncell - 1)
    cells: dict[tuple[int, ...], list[int]] = {}
    for k, key in enumerate(map(tuple, idx)):
        cells.setdefault(key, []).append(k)
    pairs: set[tuple[int, int]] = set()
    offsets = [(a, b, e) for a in (-1, 0, 1) for b in (-1, 0, 1) for e in (-1, 0, 1)]
    for key, members in cells.items():
        near: set[int] = set()
        for off in offsets:
            nb = []
            for ax in range(3):
                v = key[ax] + off[ax]
                if periodic[ax]:
                    v %= ncell[ax]
                elif not 0 <= v < ncell[ax]:
                    break
                nb.append(v)
            else:
                near.update(cells.get(tuple(nb), ()))
        cand = np.array(sorted(near))
        for i in members:
            d = nearest_image(x[cand] - x[i], size, periodic)
            touch = np.einsum("ij,ij->i", d, d) < (r[cand] + r[i]) ** 2
            for j in cand[touch]:
                if j != i:
                    pairs.add((min(i, int(j)), max(i, int(j))))
    return np.array(sorted(pairs), dtype=int).reshape(-1, 2)


def coordination(c: CoordFile, periodic: tuple[bool, bool, bool] = (True, True, True)
                 ) -> np.ndarray:
    """Number of contacts of each particle."""
    z = np.zeros(c.n_particles, dtype=int)
    for i, j in contact_pairs(c, periodic):
        z[i] += 1
        z[j] += 1
    return z
