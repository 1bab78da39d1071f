"""Preparing walls, as cdp3D does (guide 3.3): -rmobj, -bc, -cut_cyl.

Each writes a new file beside the input (FILE_rm or FILE_bc) and never touches the input.
"""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path

from dp3d_lmp.translators.coordfile import CoordObject, ObjectKind, read_coord, write_coord
from dp3d_lmp.translators.errors import Dp3dInputError

AXES = "xyz"


def remove_objects(path: Path, overwrite: bool = False) -> Path:
    """cdp3D -rmobj: FILE_rm, the packing without its objects."""
    c = read_coord(path)
    target = path.with_name(f"{path.name}_rm")
    write_coord(dataclasses.replace(c, objects=()), target, overwrite)
    return target


def planes_for_axis(path: Path, axis: str, gap: float = 0.0, material: int = 0,
                    overwrite: bool = False) -> Path:
    """cdp3D -bc: FILE_bc, with two planes normal to the axis, tangent to the furthest
    particles (or `gap` further away); the axis must then be non-periodic in input_dp3D."""
    if axis not in AXES:
        raise Dp3dInputError(f"--axis {axis}: expected x, y or z")
    if gap < 0.0:
        raise Dp3dInputError(f"--gap {gap}: expected a distance >= 0")
    c = read_coord(path)
    k = AXES.index(axis)
    coords = [(p.x, p.y, p.z)[k] for p in c.particles]
    top = max(q + p.radius for q, p in zip(coords, c.particles, strict=True)) + gap
    bottom = -min(q - p.radius for q, p in zip(coords, c.particles, strict=True)) + gap
    n = [0.0, 0.0, 0.0]
    n[k] = 1.0
    up = CoordObject(material, "plane", (n[0], n[1], n[2], top))
    n[k] = -1.0
    down = CoordObject(material, "plane", (n[0], n[1], n[2], bottom))
    box = list(c.box)
    box[k], box[k + 3] = -bottom, top
    target = path.with_name(f"{path.name}_bc")
    write_coord(dataclasses.replace(c, objects=(*c.objects, up, down), box=tuple(box)),
                target, overwrite)
    return target


def cut_cylinder(path: Path, radius: float, inner: float = 0.0, axis: str = "z",
                 material: int = 0, overwrite: bool = False) -> Path:
    """cdp3D -cut_cyl: FILE_rm, keeping the particles that lie wholly inside a cylinder of
    the given radius about the box's axis (and outside the inner one, for a hollow
    cylinder), with the cylinders as objects and the box fitted to the outer one."""
    if axis not in AXES:
        raise Dp3dInputError(f"--axis {axis}: expected x, y or z")
    if radius <= 0.0 or not 0.0 <= inner < radius:
        raise Dp3dInputError(f"--radius {radius} --inner {inner}: expected 0 <= inner < radius")
    c = read_coord(path)
    k = AXES.index(axis)
    others = [j for j in range(3) if j != k]
    centre = [0.5 * (c.box[j] + c.box[j + 3]) for j in range(3)]
    kept = []
    for p in c.particles:
        x = (p.x, p.y, p.z)
        rho = math.hypot(x[others[0]] - centre[others[0]], x[others[1]] - centre[others[1]])
        if rho + p.radius <= radius and (inner == 0.0 or rho - p.radius >= inner):
            kept.append(p)
    if not kept:
        raise Dp3dInputError(f"no particle lies inside a cylinder of radius {radius}",
                             str(path))
    a = [0.0, 0.0, 0.0]
    a[k] = 1.0
    point = (centre[0], centre[1], centre[2])
    objects = [CoordObject(material, ObjectKind.CYLINDER, (a[0], a[1], a[2], radius),
                           axis_point=point)]
    if inner > 0.0:
        objects.append(CoordObject(material, ObjectKind.CYLINDER, (a[0], a[1], a[2], inner),
                                   axis_point=point))
    box = list(c.box)
    for j in others:
        box[j], box[j + 3] = centre[j] - radius, centre[j] + radius
    target = path.with_name(f"{path.name}_rm")
    write_coord(dataclasses.replace(c, particles=tuple(kept), objects=tuple(objects),
                                    box=tuple(box), mean_radius=None), target, overwrite)
    return target
