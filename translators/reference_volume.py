"""Reference volumes (guide 3.1.27-28, 4.5): '<coordinate file>_ref', a sphere or a
rectangular slice in which dp3D measures the relative density and, with 'stress_ref', the
stress.

File format (dp3d-lmp's; the guide does not print dp3D's): comment lines start with '#';
one line, lengths in the coordinate file's unit,

    sphere CX CY CZ R
    slice X1 Y1 Z1 X2 Y2 Z2 NX NY NZ

the slice being the block between the corners (X1, Y1, Z1) and (X2, Y2, Z2), with a normal
(NX, NY, NZ) along x, y or z. 'dp3d-lmp ref_sphere' and 'dp3d-lmp ref_rect' write it
(vdp3D -ref_sphere, -ref_rect).

In the run, the volume deforms with the box: its centre (a slice: its corners) moves
affinely with the box, a sphere's radius scales as the cube root of the box volume. The
density is the volume of the particles whose centre lies inside over the reference volume;
the stress is Love's sum, eq. (63), of those particles' shares (eq. 64, compute
dp3d/particle_virial) over the reference volume.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

from .coordfile import CoordFile
from .errors import Dp3dInputError, NotSupportedYet
from .fortran import read_dp3d_text
from .lammps_syntax import equal, exact, per_atom, reduce, region
from .objects import Packing
from .plugin_columns import TENSOR_COMPONENTS, tensor_ref

AXES = "xyz"


@dataclass(frozen=True)
class ReferenceVolume:
    kind: str                   # sphere | slice | marked (the sphere of two marked particles)
    values: tuple[float, ...]   # coordinate-file unit; marked: the two particles' numbers
    path: str

    def volume(self) -> float:
        if self.kind == "sphere":
            return 4.0 / 3.0 * math.pi * self.values[3] ** 3
        a, b = self.values[:3], self.values[3:6]
        return abs((b[0] - a[0]) * (b[1] - a[1]) * (b[2] - a[2]))


def reference_path(coord: CoordFile) -> Path | None:
    return Path(f"{coord.path}_ref") if coord.path else None


def read_reference(path: Path) -> ReferenceVolume:
    lines = [(n, raw.split("#", 1)[0].split()) for n, raw in
             enumerate(read_dp3d_text(path).splitlines(), start=1)]
    lines = [(n, w) for n, w in lines if w]
    if len(lines) != 1:
        raise Dp3dInputError("expected one line, 'sphere CX CY CZ R' or 'slice X1 Y1 Z1 X2 Y2 "
                             f"Z2 NX NY NZ', found {len(lines)}", str(path))
    n, words = lines[0]
    kind, nums = words[0], words[1:]
    want = {"sphere": 4, "slice": 9}.get(kind)
    if want is None or len(nums) != want:
        raise Dp3dInputError("expected 'sphere CX CY CZ R' or 'slice X1 Y1 Z1 X2 Y2 Z2 NX NY "
                             f"NZ', found '{' '.join(words)}'", str(path), n)
    try:
        values = tuple(float(v.replace("D", "E")) for v in nums)
    except ValueError:
        raise Dp3dInputError(f"expected numbers after '{kind}', found '{' '.join(nums)}'",
                             str(path), n) from None
    ref = ReferenceVolume(kind, values, str(path))
    if kind == "sphere" and values[3] <= 0.0:
        raise Dp3dInputError(f"sphere radius {values[3]}: expected > 0", str(path), n)
    if kind == "slice":
        normal = values[6:9]
        if sum(1 for v in normal if v != 0.0) != 1:
            raise Dp3dInputError(f"slice normal {normal}: expected one along x, y or z",
                                 str(path), n)
        if ref.volume() == 0.0:
            raise Dp3dInputError("slice: its two corners bound no volume", str(path), n)
    return ref


# dp3D 3.6's reference sphere marked on two particles of the coordinate file: the labels
# with a 1 and a 2 appended ('cu1', 'cu2' in the release's buckling bar and sinter_cylinder).
# dp3D's log: "Particle 13936 used as reference for volume" for both, "Type of ref: sphere".
# Measured on the release's buckling bar (16550 particles, 2026-12-25): its first density,
# 0.752831, is the sphere centred on the '1' particle through the '2' particle's centre,
# each particle counted by the volume of its intersection with that sphere (0.7528313;
# counting the particles whose centre is inside gives 0.7724, the other centre 0.7472).
MARKED_CENTRE, MARKED_EDGE = "1", "2"


def marked_reference(coord: CoordFile) -> ReferenceVolume | None:
    """The reference sphere marked on two particles, or None where no label is numbered."""
    marks: dict[str, list[int]] = {}
    for n, p in enumerate(coord.particles, start=1):
        if p.label[-1:].isdigit():
            marks.setdefault(p.label[2:], []).append(n)
    if not marks:
        return None
    if sorted(marks) != [MARKED_CENTRE, MARKED_EDGE] or any(len(v) != 1 for v in marks.values()):
        found = ", ".join(f"'{m}' on particle(s) {' '.join(map(str, v))}"
                          for m, v in sorted(marks.items()))
        raise Dp3dInputError("a reference sphere is marked by one particle labelled with a 1 "
                             "(its centre) and one with a 2 (on its surface), e.g. cu1 and cu2; "
                             f"found {found}", coord.path)
    return ReferenceVolume("marked", (marks[MARKED_CENTRE][0], marks[MARKED_EDGE][0]),
                           str(coord.path))


def check_marked(ref: ReferenceVolume, periodic: tuple[bool, bool, bool],
                 stress: bool) -> None:
    if any(periodic):
        raise NotSupportedYet("not supported yet: a reference sphere marked on particles in a "
                              "periodic box: its periodic images are not measured in dp3D",
                              ref.path)
    if stress:
        raise NotSupportedYet("not supported yet: stress_ref with a reference sphere marked on "
                              "particles: which particles' stress dp3D 3.6 sums in it is not "
                              "measured", ref.path)


def marked_commands(ref: ReferenceVolume) -> tuple[list[str], dict[str, str]]:
    """The density in the sphere centred on particle i through particle j, both where they
    are now, each particle counted by the volume of its lens with the sphere."""
    i, j = (int(v) for v in ref.values)
    d = "sqrt((x-v_dp3d_ref_cx)^2+(y-v_dp3d_ref_cy)^2+(z-v_dp3d_ref_cz)^2)"
    big, r = "v_dp3d_ref_r", "radius"
    # the lens of two spheres of radii R and r at distance d < R + r (d >= |R - r|)
    lens = (f"PI*({big}+{r}-v_dp3d_ref_d)^2*(v_dp3d_ref_d^2+2*v_dp3d_ref_d*{r}-3*{r}^2"
            f"+2*v_dp3d_ref_d*{big}+6*{r}*{big}-3*{big}^2)/(12*(v_dp3d_ref_d+1.0e-300))")
    out = [f"# the reference sphere marked on particles {i} (centre) and {j} (surface), as dp3D",
           "# 3.6 has it: its density counts each particle's lens with the sphere",
           equal("dp3d_ref_cx", f"x[{i}]"), equal("dp3d_ref_cy", f"y[{i}]"),
           equal("dp3d_ref_cz", f"z[{i}]"),
           equal("dp3d_ref_r", f"sqrt((x[{j}]-x[{i}])^2+(y[{j}]-y[{i}])^2+(z[{j}]-z[{i}])^2)"),
           equal("dp3d_ref_volume", "4.0/3.0*PI*v_dp3d_ref_r^3"),
           per_atom("dp3d_ref_d", d),
           per_atom("dp3d_ref_lens",
                    f"ternary(v_dp3d_ref_d>={big}+{r},0.0,ternary(v_dp3d_ref_d<={big}-{r},"
                    f"4.0/3.0*PI*{r}^3,ternary(v_dp3d_ref_d<={r}-{big},4.0/3.0*PI*{big}^3,"
                    f"{lens})))"),
           reduce("dp3d_ref_solid", "sum", ["v_dp3d_ref_lens"])]
    return out, {"density": "c_dp3d_ref_solid/v_dp3d_ref_volume"}


def format_reference(ref: ReferenceVolume) -> str:
    head = "# dp3d-lmp reference volume (guide 3.1.27-28): lengths in the coordinate file's unit"
    return f"{head}\n{ref.kind} " + " ".join(f"{v:.12e}" for v in ref.values) + "\n"


def check_inside(ref: ReferenceVolume, coord: CoordFile) -> None:
    """The reference volume must lie inside the box: particles are counted by their
    centre, and the images of a periodic box are not."""
    lo, hi = coord.box[:3], coord.box[3:]
    if ref.kind == "sphere":
        c, r = ref.values[:3], ref.values[3]
        inside = all(lo[k] <= c[k] - r and c[k] + r <= hi[k] for k in range(3))
    else:
        pts = (ref.values[:3], ref.values[3:6])
        inside = all(lo[k] <= p[k] <= hi[k] for p in pts for k in range(3))
    if not inside:
        raise Dp3dInputError(f"the reference {ref.kind} leaves the box of {coord.path}: "
                             "particles are counted by their centre inside it, within the box",
                             ref.path)


def reference_commands(ref: ReferenceVolume, scale: float, frame: Packing, stress: bool
                       ) -> tuple[list[str], dict[str, str]]:
    """LAMMPS commands of the reference volume, and the formulas they define: 'density',
    and with stress the six components 'sig_xx' ... (dp3D's sign, tension positive)."""
    if ref.kind == "marked":
        return marked_commands(ref)
    mid0, len0 = frame.mid0, frame.len0

    def affine(k: int, x0: float) -> str:      # a point that moves with the packing
        return (f"{frame.mids[k]}+({exact(x0 * scale - mid0[k])})*{frame.lengths[k]}/"
                f"{exact(len0[k])}")

    out = ["# reference volume of guide 3.1.27-28 (" + Path(ref.path).name + "), deforming with "
           "the box: the density", "# (and the stress) of the particles whose centre is inside"]
    if ref.kind == "sphere":
        for k in range(3):
            out.append(equal(f"dp3d_ref_c{AXES[k]}", affine(k, ref.values[k])))
        out += [equal("dp3d_ref_r", f"{exact(ref.values[3] * scale)}*(({frame.volume})/"
                                    f"{exact(frame.vol0)})^(1.0/3.0)"),
                equal("dp3d_ref_volume", "4.0/3.0*PI*v_dp3d_ref_r^3"),
                region("dp3d_ref", "sphere", ("v_dp3d_ref_cx", "v_dp3d_ref_cy",
                                              "v_dp3d_ref_cz", "v_dp3d_ref_r"))]
    else:
        a, b = ref.values[:3], ref.values[3:6]
        bounds = []
        for k in range(3):
            x1, x2 = sorted((a[k], b[k]))
            out.append(equal(f"dp3d_ref_{AXES[k]}1", affine(k, x1)))
            out.append(equal(f"dp3d_ref_{AXES[k]}2", affine(k, x2)))
            bounds += [f"v_dp3d_ref_{AXES[k]}1", f"v_dp3d_ref_{AXES[k]}2"]
        out += [equal("dp3d_ref_volume", "(v_dp3d_ref_x2-v_dp3d_ref_x1)*"
                                         "(v_dp3d_ref_y2-v_dp3d_ref_y1)*(v_dp3d_ref_z2-v_dp3d_ref_z1)"),
                region("dp3d_ref", "block", (*bounds, "units", "box"))]
    out += [per_atom("dp3d_pvol", "4.0/3.0*PI*radius^3"),
            reduce("dp3d_ref_solid", "sum", ["v_dp3d_pvol"], region="dp3d_ref")]
    formulas = {"density": "c_dp3d_ref_solid/v_dp3d_ref_volume"}
    if stress:
        # compute dp3d_pvirial: each particle's share of Love's sum (translators/lammps_input)
        out += [reduce("dp3d_ref_w", "sum",
                       [tensor_ref("c_dp3d_pvirial", c) for c in TENSOR_COMPONENTS],
                       region="dp3d_ref")]
        for c in TENSOR_COMPONENTS:    # compute reduce keeps its inputs' order
            formulas[f"sig_{c}"] = f"-{tensor_ref('c_dp3d_ref_w', c)}/v_dp3d_ref_volume"
    return out, formulas


def reference_from_particles(coord: CoordFile, kind: str, i: int, j: int,
                             normal: tuple[float, float, float] | None = None
                             ) -> ReferenceVolume:
    """vdp3D -ref_sphere / -ref_rect with particle numbers instead of rasmol picks: the
    sphere centred on particle i through particle j's centre, or the slice with corners
    at the centres of i and j."""
    n = coord.n_particles
    for k in (i, j):
        if not 1 <= k <= n:
            raise Dp3dInputError(f"particle {k}: expected a number in 1..{n}", coord.path)
    p, q = coord.particles[i - 1], coord.particles[j - 1]
    path = f"{coord.path}_ref"
    if kind == "sphere":
        r = math.dist((p.x, p.y, p.z), (q.x, q.y, q.z))
        return ReferenceVolume("sphere", (p.x, p.y, p.z, r), path)
    assert normal is not None
    return ReferenceVolume("slice", (p.x, p.y, p.z, q.x, q.y, q.z, *normal), path)
