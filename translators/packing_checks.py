"""Physical sanity of a packing before a run (issue 17 d.4, docs/architecture.md "Inputs
checked before a run"): centres that coincide, particles on the wrong side of an object,
centres outside a periodic box, and a _histc that is not this packing's."""

from __future__ import annotations

import numpy as np

from .coordfile import CoordFile, CoordObject, ObjectKind
from .errors import Dp3dInputError
from .objects import axis_of, cylinder_holds_particles
from .periodic import nearest_image

# centres closer than this fraction of the smaller radius are the same point: the contact
# normal is undefined
COINCIDENT = 1e-9
# an overlap with an object deeper than this fraction of the radius gets a warning
DEEP_IN_OBJECT = 0.5


def particle_line(coord: CoordFile, number: int) -> int:
    """The coordinate-file line of particle number (1-based): after the header, the box
    line and dp3D 3.6's column header."""
    return number + 2 + (coord.column_header is not None)


def _centres(coord: CoordFile) -> tuple[np.ndarray, np.ndarray]:
    xyz = np.array([(p.x, p.y, p.z) for p in coord.particles], dtype=float)
    radii = np.array([p.radius for p in coord.particles], dtype=float)
    return xyz, radii


def check_coincident_centres(coord: CoordFile) -> None:
    """Two particles at the same centre: an error naming both (their lines)."""
    xyz, radii = _centres(coord)
    if len(xyz) < 2:
        return
    tol = COINCIDENT * float(radii.min())
    order = np.lexsort((xyz[:, 2], xyz[:, 1], xyz[:, 0]))
    s = xyz[order]
    for k in range(1, len(s)):
        near = np.nonzero(s[k:, 0] - s[:-k, 0] <= tol)[0]
        if near.size == 0:
            break
        d = np.linalg.norm(s[near + k] - s[near], axis=1)
        hit = near[d <= tol]
        if hit.size:
            i, j = sorted((int(order[hit[0]]) + 1, int(order[hit[0] + k]) + 1))
            raise Dp3dInputError(
                f"particles {i} (line {particle_line(coord, i)}) and {j} (line "
                f"{particle_line(coord, j)}) have the same centre: their contact has no "
                "normal; move or remove one", coord.path)


def _signed_gaps(coord: CoordFile, o: CoordObject, xyz: np.ndarray) -> np.ndarray | None:
    """Each centre's distance to the object's surface, positive on the particles' side;
    None for an object whose side is not known here."""
    n = np.array(o.params[:3], dtype=float)
    if o.kind == ObjectKind.PLANE and axis_of(o) is not None:
        return o.params[3] - xyz @ n          # particles lie on the side opposite the normal
    if o.kind == ObjectKind.CYLINDER:
        axis = int(np.argmax(np.abs(n)))
        others = [a for a in range(3) if a != axis]
        p0 = np.array(o.axis_point or (0.0, 0.0, 0.0))
        r = np.linalg.norm(xyz[:, others] - p0[others], axis=1)
        return o.params[3] - r if cylinder_holds_particles(coord, o) else r - o.params[3]
    if o.kind == ObjectKind.SPHERE:
        r = np.linalg.norm(xyz - n, axis=1)
        inside = np.sum(r < o.params[3]) * 2 >= len(r)
        return o.params[3] - r if inside else r - o.params[3]
    return None


def check_objects(coord: CoordFile) -> list[str]:
    """A particle whose centre lies beyond an object's surface is an error; one that overlaps
    it by more than DEEP_IN_OBJECT of its radius gets a warning."""
    if not coord.objects or not coord.particles:
        return []
    xyz, radii = _centres(coord)
    n = coord.n_particles
    out = []
    for k, o in enumerate(coord.objects, start=1):
        gaps = _signed_gaps(coord, o, xyz)
        if gaps is None:
            continue
        number = n + k
        beyond = np.nonzero(gaps < 0.0)[0]
        if beyond.size:
            i = int(beyond[0]) + 1
            raise Dp3dInputError(
                f"particle {i} (line {particle_line(coord, i)}) has its centre beyond object "
                f"{number} ({o.kind}, {-gaps[i - 1]:.4g} past its surface), on the other side "
                f"from the rest of the packing ({beyond.size} particle(s) in all): the object "
                "cuts through the packing", coord.path)
        deep = np.nonzero(radii - gaps > DEEP_IN_OBJECT * radii)[0]
        if deep.size:
            i = int(deep[0]) + 1
            out.append(f"WARNING: {coord.path}: {deep.size} particle(s) overlap object {number} "
                       f"({o.kind}) by more than {DEEP_IN_OBJECT:g} of their radius (particle "
                       f"{i}, line {particle_line(coord, i)}: {(radii - gaps)[i - 1]:.4g}): "
                       "the first steps push them out hard")
    return out


def outside_periodic_box(coord: CoordFile, periodic: tuple[bool, bool, bool]) -> list[str]:
    """Centres outside the box on a periodic axis: LAMMPS wraps them in (a warning)."""
    if not coord.particles:
        return []
    xyz, _ = _centres(coord)
    out = []
    for a, name in enumerate("xyz"):
        if not periodic[a]:
            continue
        lo, hi = coord.box[a], coord.box[a + 3]
        bad = np.nonzero((xyz[:, a] < lo) | (xyz[:, a] >= hi))[0]
        if bad.size:
            i = int(bad[0]) + 1
            out.append(f"WARNING: {coord.path}: {bad.size} particle centre(s) outside the "
                       f"periodic box on {name} (particle {i}, line {particle_line(coord, i)}: "
                       f"{name} = {xyz[i - 1, a]:.6g}, box {lo:.6g} to {hi:.6g}): they are "
                       "wrapped into the box")
    return out


# the share of contacts whose overlap may differ from the positions' in a _histc of the
# same step: dp3D 3.6 writes a few a step apart (its frictionless large_dens compaction of
# 300 particles to 0.90: 2 of 1332, by up to 1.4e-3 R)
HISTORY_OVERLAP_SLACK = 0.01


def check_history_overlaps(coord: CoordFile, rows, periodic: tuple[bool, bool, bool],
                           histc_path: str) -> list[str]:
    """A _histc written with this coordinate file gives each particle pair the overlap its
    positions give (to the digits both files keep); one where more than 1 % of them differ
    is another packing's (an error), a few that differ get a warning (returned)."""
    xyz, radii = _centres(coord)
    box = np.array(coord.box[3:]) - np.array(coord.box[:3])
    bad = []
    for r in rows:
        if r.j > coord.n_particles:
            continue
        d = nearest_image(xyz[r.i - 1] - xyz[r.j - 1], box, periodic)
        overlap = radii[r.i - 1] + radii[r.j - 1] - float(np.linalg.norm(d))
        if abs(overlap - r.delta) > 1e-3 * min(radii[r.i - 1], radii[r.j - 1]):
            bad.append((r, overlap))
    if not bad:
        return []
    r, overlap = bad[0]
    if len(bad) <= HISTORY_OVERLAP_SLACK * len(rows):
        return [f"WARNING: {histc_path}: {len(bad)} of {len(rows)} contacts have another "
                f"overlap than the coordinate file's (contact {r.i}-{r.j}: {r.delta:.6g} "
                f"there, {overlap:.6g} from the positions): the positions are used"]
    raise Dp3dInputError(
        f"contact {r.i}-{r.j} has the overlap {r.delta:.6g} there, but the coordinate file "
        f"{coord.path} gives {overlap:.6g} ({len(bad)} of {len(rows)} contacts differ): this "
        "_histc was not written with this packing; restart from a _coordNNNN and the "
        "_NNNN_histc of the same step (guide 2.5)", histc_path)
