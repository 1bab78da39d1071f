"""What a view draws around the particles: the cell (the periodic box where an axis is
periodic, the objects' walls where they bound it, the particles' extent otherwise) and the
coordinate file's objects as 3-D polylines (guide 4.3: a plane n.x = r with n pointing
outward, a cylinder of radius r about an axis through C_cyl, a sphere of radius r)."""

from __future__ import annotations

import numpy as np

from dp3d_lmp.translators.coordfile import CoordFile, CoordObject, ObjectKind
from dp3d_lmp.translators.objects import axis_of, cylinder_holds_particles

CIRCLE_POINTS = 72


def view_cell(c: CoordFile, periodic: tuple[bool, bool, bool]
              ) -> tuple[np.ndarray, np.ndarray]:
    """(lo, hi) of the cell a view shows. A _coord of a walled case holds LAMMPS's
    shrink-wrapped box along its walled axes, the particles' extent, not the container."""
    lo, hi = np.array(c.box[:3], float), np.array(c.box[3:], float)
    x = np.array([[p.x, p.y, p.z] for p in c.particles])
    r = np.array([p.radius for p in c.particles])
    for a in range(3):
        if periodic[a]:
            continue
        low, high = [], []
        for o in c.objects:
            ax = axis_of(o)
            if o.kind == ObjectKind.PLANE and ax is not None and ax[0] == a:
                (high if ax[1] > 0 else low).append(ax[1] * o.params[3])
            elif o.kind == ObjectKind.CYLINDER and cylinder_holds_particles(c, o):
                along = int(np.argmax(np.abs(o.params[:3])))
                if along != a:
                    centre = (o.axis_point or (0.0, 0.0, 0.0))[a]
                    low.append(centre - o.params[3])
                    high.append(centre + o.params[3])
        lo[a] = min(low) if low else float((x[:, a] - r).min())
        hi[a] = max(high) if high else float((x[:, a] + r).max())
    return lo, hi


def _plane_outline(o: CoordObject, lo: np.ndarray, hi: np.ndarray) -> list[np.ndarray]:
    ax = axis_of(o)
    if ax is None:                       # an oblique plane: not drawn (the laws refuse it)
        return []
    a, sign = ax
    u, v = [k for k in range(3) if k != a]
    corners = []
    for cu, cv in ((lo[u], lo[v]), (hi[u], lo[v]), (hi[u], hi[v]), (lo[u], hi[v]),
                   (lo[u], lo[v])):
        p = np.zeros(3)
        p[a], p[u], p[v] = sign * o.params[3], cu, cv
        corners.append(p)
    return [np.array(corners)]


def _circle(centre: np.ndarray, axis: int, radius: float) -> np.ndarray:
    t = np.linspace(0.0, 2.0 * np.pi, CIRCLE_POINTS + 1)
    u, v = [k for k in range(3) if k != axis]
    pts = np.repeat(centre[None, :], len(t), axis=0)
    pts[:, u] += radius * np.cos(t)
    pts[:, v] += radius * np.sin(t)
    return pts


def object_outlines(c: CoordFile, lo: np.ndarray, hi: np.ndarray) -> list[np.ndarray]:
    """Each object as polylines (arrays of 3-D points) inside the cell (lo, hi)."""
    lines: list[np.ndarray] = []
    for o in c.objects:
        if o.kind == ObjectKind.PLANE:
            lines += _plane_outline(o, lo, hi)
        elif o.kind == ObjectKind.CYLINDER:
            along = int(np.argmax(np.abs(o.params[:3])))
            p0 = np.array(o.axis_point or (0.0, 0.0, 0.0), float)
            ends = []
            for end in (lo[along], hi[along]):
                centre = p0.copy()
                centre[along] = end
                ends.append(_circle(centre, along, o.params[3]))
            lines += ends
            for k in range(0, CIRCLE_POINTS, CIRCLE_POINTS // 4):   # four generatrices
                lines.append(np.array([ends[0][k], ends[1][k]]))
        elif o.kind == ObjectKind.SPHERE:
            centre = np.array(o.params[:3], float)
            lines += [_circle(centre, a, o.params[3]) for a in range(3)]
    return lines
