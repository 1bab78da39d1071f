"""Objects of the coordinate file (guide 4.3-4.5) as LAMMPS fixes: what this version
translates, and a clear 'not supported yet' for the rest.

Each object becomes a ``fix dp3d/object``: its contacts use pair dp3d's laws with the
object's material. A plane normal to x, y or z: by default its R follows the strain rate of
its axis from '# loading conditions:' (eq. 66); 'irate'/'srate' lines set (VX VY VZ VR)
instead (eqs. 66-67). A sphere stays put unless a motion line moves it (eq. 68). A
cylinder along x, y or z keeps the particles on the side where most of them are; its
radius follows the common strain rate of the two other axes, or VR; 'irota' spins it
(eq. 70). An axis bounded by two opposite planes is measured between them: its length is
R(+n) + R(-n), for the relative density and the stresses (docs/outputs.md).
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Sequence
from dataclasses import dataclass

from .coordfile import CoordFile, CoordObject, ObjectKind
from .errors import Dp3dInputError, NotSupportedYet
from .input_dp3d import Case
from .lammps_syntax import exact, fix, rounded
from .plugin_columns import OBJECT_VECTOR, ref

CENTRE = ("centre_x", "centre_y", "centre_z")


def object_ref(fix_id: str, name: str) -> str:
    """A LAMMPS reference to one element of fix dp3d/object's vector (plugin_columns.py)."""
    return ref(f"f_{fix_id}", OBJECT_VECTOR, name)

AXES = "xyz"


@dataclass(frozen=True)
class ObjectFix:
    fix_id: str
    number: int            # the object's number in dp3D's numbering (after the particles)
    axis: int              # the box axis of a plane's normal or a cylinder's axis; -1: none
    sign: int              # plane: +1 normal +axis (upper wall), -1 lower wall; cylinder:
                           # +1 particles inside, -1 outside; sphere: 0
    args: tuple[str, ...]  # fix dp3d/object's arguments: kind, geometry, material, motion
    kind: ObjectKind = ObjectKind.PLANE
    size0: float = 0.0     # R of a plane, radius of a sphere or cylinder, at the start (m)
    stress_ref: bool = False       # '. stress_ref': its stress is the axis's reference
    default_motion: bool = True    # R follows its axis's strain rate (no motion line)
    point: tuple[float, float, float] = (0.0, 0.0, 0.0)   # a cylinder's axis point (m)
    keywords: tuple[str, ...] = ()   # its optional keywords, each with its values

    def with_keyword(self, *words: str) -> ObjectFix:
        """The fix with one more optional keyword (follow, control, history_file, ...)."""
        return dataclasses.replace(self, keywords=(*self.keywords, " ".join(words)))

    def command(self) -> str:
        return fix(self.fix_id, "dp3d/object", (*self.args, *self.keywords))


@dataclass(frozen=True)
class Packing:
    """The packing's frame: per axis the LAMMPS formulas of its mid-point and length and
    their values at the start (m), and its volume (formula and start value). The box, or
    what the objects bound; lengths and volume give the density and strains, the whole
    frame is what a reference volume deforms with."""

    mids: tuple[str, str, str]
    mid0: tuple[float, float, float]
    lengths: tuple[str, str, str]
    len0: tuple[float, float, float]
    volume: str
    vol0: float
    commands: tuple[str, ...] = ()    # what the formulas read (the particles' radial extent)


def axis_of(o: CoordObject) -> tuple[int, int] | None:
    n = o.params[:3]
    for k in range(3):
        others = [abs(n[j]) for j in range(3) if j != k]
        if abs(abs(n[k]) - 1.0) < 1e-9 and max(others) < 1e-9:
            return k, 1 if n[k] > 0 else -1
    return None


def cylinder_holds_particles(coord: CoordFile, o: CoordObject) -> bool:
    """A cylinder holds the particles when most of their centres lie inside it (the
    concentric cylinders of guide 2.6: inside the outer one, outside the inner one)."""
    p0 = o.axis_point or (0.0, 0.0, 0.0)
    axis = max(range(3), key=lambda a: abs(o.params[a]))
    others = [a for a in range(3) if a != axis]
    votes = sum(1 if sum(((p.x, p.y, p.z)[a] - p0[a]) ** 2 for a in others) < o.params[3] ** 2
                else -1 for p in coord.particles)
    return votes >= 0


def plane_fixes(case: Case, coord: CoordFile, scale: float,
                rates: tuple[float, float, float]) -> list[ObjectFix]:
    """The fixes of the coordinate file's objects; NotSupportedYet for what is not yet."""
    out: list[ObjectFix] = []
    for k, o in enumerate(coord.objects):
        # errors name the object's own line of the coordinate file
        where = f"{coord.path or 'coordinate file'}" + (f":{o.line}" if o.line else "")
        number = coord.n_particles + k + 1
        name = f"object {number} ({o.kind})"
        if o.stress_ref and o.kind == ObjectKind.SPHERE:
            raise Dp3dInputError(f"{name}: '. stress_ref' is for planes normal to x, y or z and "
                                 "cylinders (guide 4.5), not spheres", where)
        if o.slave_of is not None and o.motions:
            raise Dp3dInputError(f"{name} is a slave (guide 4.4, eq. 69): it moves with its "
                                 "master only, so it takes no motion line of its own", where)
        follow = (_follow_master(case, coord, o, name, where, scale, rates)
                  if o.slave_of is not None else "")
        if o.kind == ObjectKind.SPHERE:
            out.append(_sphere(o, number, name, where, scale, follow))
            continue
        if o.kind == ObjectKind.CYLINDER:
            out.append(_cylinder(case, coord, o, number, name, where, scale, rates, follow))
            continue
        ax = axis_of(o)
        if ax is None:
            raise NotSupportedYet(f"not supported yet: {name}: a plane whose normal is not x, y "
                                  f"or z (normal {o.params[:3]})", where)
        axis, sign = ax
        if case.periodic[axis]:
            block = case.block("periodic conditions")
            said = f" ({case.path}:{block.line})" if block is not None else ""
            raise Dp3dInputError(f"{name} is normal to {AXES[axis]}, which '# periodic "
                                 f"conditions:'{said} makes periodic: a wall needs a "
                                 "non-periodic axis (e.g. 1x1y0z for walls normal to z)", where)
        # a slave moves by its master's displacement only (eq. 69)
        vx, vy, vz, vr = (0.0, 0.0, 0.0, 0.0) if follow else _plane_rates(o, axis, rates,
                                                                          name, where)
        r = o.params[3] * scale
        args = ("plane", *_direction(o), exact(r), str(o.material + 1), "rate",
                *map(rounded, (vx, vy, vz, vr)))
        out.append(ObjectFix(f"dp3d_obj{number}", number, axis, sign, args, ObjectKind.PLANE,
                             r, o.stress_ref, not o.motions and not follow,
                             keywords=_keywords(follow)))
    return out


def _direction(o: CoordObject) -> tuple[str, ...]:
    """A plane's normal or a cylinder's axis, x, y or z (checked by axis_of)."""
    return tuple(f"{v:.1f}" for v in o.params[:3])


def _keywords(follow: str) -> tuple[str, ...]:
    return (follow,) if follow else ()


def _plane_rates(o: CoordObject, axis: int, rates: tuple[float, float, float], name: str,
                 where: str) -> tuple[float, float, float, float]:
    """A plane's (VX VY VZ VR): by default the strain rate of its axis (eq. 66), else its
    irate/srate line (eqs. 66-67)."""
    got = (0.0, 0.0, 0.0, rates[axis])
    for m in o.motions:
        if m.kind not in ("irate", "srate", "rate"):
            raise NotSupportedYet(f"not supported yet: {name}: '{m.kind}' motion "
                                  "(guide 4.4)", where)
        got = m.values
    return got


def _motion(o: CoordObject, name: str, where: str, allowed: tuple[str, ...]
            ) -> dict[str, tuple[float, float, float, float]]:
    got: dict[str, tuple[float, float, float, float]] = {}
    for m in o.motions:
        kind = "irate" if m.kind == "srate" else m.kind     # no controller drives objects yet
        if kind not in allowed:
            raise NotSupportedYet(f"not supported yet: {name}: '{m.kind}' motion (guide 4.4)",
                                  where)
        got[kind] = m.values
    return got


def _follow_master(case: Case, coord: CoordFile, o: CoordObject, name: str, where: str,
                   scale: float, rates: tuple[float, float, float]) -> str:
    """'follow VX VY VZ WX WY WZ' of a slave (eq. 69): it moves at its master's velocity
    V exp(W t), per component. A master sphere translates at its irate rates (eq. 68):
    V = rates x centre, W = rates; a master plane along its normal at its VR (eq. 66) and
    across it at (VX, VY, VZ) R (eq. 67): V = R (VR n + (VX, VY, VZ)), W = VR; a cylinder
    does not translate."""
    k = o.slave_of - coord.n_particles - 1
    master = coord.objects[k] if 0 <= k < len(coord.objects) else None
    if master is None or master.slave_of is not None:
        raise Dp3dInputError(f"{name}: 'slave {o.slave_of}' must name a master object, not a "
                             f"slave (objects are numbered {coord.n_particles + 1} to "
                             f"{coord.n_particles + len(coord.objects)})", where)
    if master.stress_ref and "stress_ref" in case.flags("general key words"):
        raise NotSupportedYet(f"not supported yet: {name}: a slave of the stress_ref object "
                              f"{o.slave_of}, whose controlled motion is not a fixed rate", where)
    v, w = (0.0, 0.0, 0.0), (0.0, 0.0, 0.0)
    if master.kind == ObjectKind.SPHERE:
        w = _motion(master, name, where, ("irate",)).get("irate", (0.0, 0.0, 0.0, 0.0))[:3]
        v = tuple(wk * c * scale for wk, c in zip(w, master.params[:3], strict=True))
    elif master.kind == ObjectKind.PLANE:
        ax = axis_of(master)
        slide_x, slide_y, slide_z, vr = (_plane_rates(master, ax[0], rates, name, where)
                                         if ax else (0.0, 0.0, 0.0, 0.0))
        r0 = master.params[3] * scale
        v = tuple(r0 * (vr * n + sk) for n, sk in zip(master.params[:3],
                                                      (slide_x, slide_y, slide_z), strict=True))
        w = (vr, vr, vr)
    elif any(m.kind == "irota" for m in master.motions):
        return _orbit_master(master, o, name, where, scale)
    return " ".join(("follow", *map(exact, v), *map(rounded, w)))


def _orbit_master(master: CoordObject, o: CoordObject, name: str, where: str,
                  scale: float) -> str:
    """'orbit PX PY PZ WX WY WZ' of a slave of a spinning cylinder (eqs. 69-70): it turns
    rigidly with the cylinder about its axis. A plane must be normal to the axis and a
    cylinder parallel to it (both keep their shape as they turn)."""
    spin = _motion(master, name, where, ("irate", "irota"))["irota"][:3]
    if o.kind in (ObjectKind.PLANE, ObjectKind.CYLINDER):
        d = o.params[:3]
        norm = math.sqrt(sum(x * x for x in d)) * math.sqrt(sum(x * x for x in spin))
        if norm == 0.0 or abs(abs(sum(a * b for a, b in zip(d, spin, strict=True))) - norm) \
                > 1e-9 * norm:
            what = "normal" if o.kind == ObjectKind.PLANE else "axis"
            raise NotSupportedYet(f"not supported yet: {name}: a {o.kind} slave of the spinning "
                                  f"cylinder {o.slave_of} whose {what} is not along the spin "
                                  f"{tuple(spin)} (it would turn out of the x, y, z axes)",
                                  where)
    p0 = tuple(x * scale for x in (master.axis_point or (0.0, 0.0, 0.0)))
    return " ".join(("orbit", *map(exact, p0), *map(rounded, spin)))


def _sphere(o: CoordObject, number: int, name: str, where: str, scale: float,
            follow: str = "") -> ObjectFix:
    vx, vy, vz, vr = _motion(o, name, where, ("irate",)).get("irate", (0.0, 0.0, 0.0, 0.0))
    c = [v * scale for v in o.params[:3]]
    args = ("sphere", *map(exact, c), exact(o.params[3] * scale), str(o.material + 1), "rate",
            *map(rounded, (vx, vy, vz, vr)))
    return ObjectFix(f"dp3d_obj{number}", number, -1, 0, args, ObjectKind.SPHERE,
                     o.params[3] * scale, default_motion=not o.motions and not follow,
                     keywords=_keywords(follow))


def _cylinder(case: Case, coord: CoordFile, o: CoordObject, number: int, name: str,
              where: str, scale: float, rates: tuple[float, float, float],
              follow: str = "") -> ObjectFix:
    ax = axis_of(o)
    if ax is None:
        raise NotSupportedYet(f"not supported yet: {name}: a cylinder whose axis is not x, y "
                              f"or z (axis {o.params[:3]})", where)
    axis = ax[0]
    others = [k for k in range(3) if k != axis]
    if any(case.periodic[k] for k in others):
        raise Dp3dInputError(f"{name} runs along {AXES[axis]}: the two other axes must not be "
                             "periodic ('# periodic conditions:')", case.path)
    p0 = o.axis_point or (0.0, 0.0, 0.0)
    inside = 1 if cylinder_holds_particles(coord, o) else -1
    motion = _motion(o, name, where, ("irate", "irota"))
    r_other = {rates[k] for k in others}
    if follow:
        vr = 0.0                 # a slave: its master's rigid motion only (eq. 69)
    elif "irate" in motion:
        vr = motion["irate"][3]
    elif len(r_other) == 1:
        vr = r_other.pop()       # eq. (66) for a cylinder: the radial strain rate
    else:
        raise NotSupportedYet(f"not supported yet: {name}: the strain rates of "
                              f"{AXES[others[0]]} and {AXES[others[1]]} differ, so the radius "
                              "has no single rate; give it an irate line", where)
    spin = motion.get("irota", (0.0, 0.0, 0.0, 0.0))[:3]
    args = ("cylinder", *_direction(o), exact(o.params[3] * scale),
            *(exact(x * scale) for x in p0), str(o.material + 1),
            "inside" if inside >= 0 else "outside", "rate", "0", "0", "0", rounded(vr),
            "spin", *map(rounded, spin))
    if o.stress_ref and inside < 0:
        raise Dp3dInputError(f"{name}: '. stress_ref' on a cylinder the particles surround: "
                             "its radial stress is that of the cylinder holding them "
                             "(guide 4.5)", where)
    return ObjectFix(f"dp3d_obj{number}", number, axis, 1 if inside >= 0 else -1, args,
                     ObjectKind.CYLINDER, o.params[3] * scale, o.stress_ref,
                     "irate" not in motion and not follow,
                     (p0[0] * scale, p0[1] * scale, p0[2] * scale), _keywords(follow))


def _rates(o: ObjectFix) -> tuple[float, float, float, float]:
    """The (VX VY VZ VR) of fix dp3d/object's 'rate' words."""
    k = o.args.index("rate")
    return tuple(float(v) for v in o.args[k + 1:k + 5])    # type: ignore[return-value]


def rate_factor_refusal(o: ObjectFix) -> str | None:
    """Why this object's motion cannot go with a strain-rate control's multiplier (guide 6:
    kin_energy=, ferror=, vmax=), or None. dp3D 3.6 scales the objects whose motion is
    their axis's strain rate (measured: the release's crushing, whose planes move at its
    tstress C20epsxdot) and leaves a motion line of the coordinate file (guide 4.4) as it is
    (measured: a plane with 'irate ... -1e-5' beside a default one under kin_energy=, its
    multiplier at 1/100: the gap closes at -0.505e-5 /s, the irate plane's half and the
    other's); what it does with a slave or a stress-controlled object is not measured."""
    name = f"object {o.number}"
    if o.stress_ref or any(w.split()[0] in ("control", "scale_with") for w in o.keywords):
        return f"{name} is stress-controlled (stress_ref, guide 4.5)"
    if any(w.split()[0] in ("follow", "orbit") for w in o.keywords):
        return f"{name} is a slave (guide 4.4, eq. 69)"
    return None


def follow_rate_factor(o: ObjectFix, box_fix: str) -> ObjectFix:
    """The object with fix dp3d/object's 'rate_factor BOX', its VR times the box's rate
    multiplier, where its motion is its axis's strain rate; an object at rest or with a
    motion line of its own is left as it is (rate_factor_refusal)."""
    return o.with_keyword("rate_factor", box_fix) if o.default_motion and _rates(o)[3] else o


def opposite_planes(objects: Sequence[ObjectFix]) -> dict[int, tuple[ObjectFix, ObjectFix]]:
    """Axis -> its two opposite planes (the upper at +R_up, the lower at -R_down)."""
    pairs: dict[int, tuple[ObjectFix, ObjectFix]] = {}
    planes = [p for p in objects if p.kind == ObjectKind.PLANE]
    for axis in range(3):
        up = [p for p in planes if p.axis == axis and p.sign > 0]
        down = [p for p in planes if p.axis == axis and p.sign < 0]
        if up and down:
            pairs[axis] = (up[0], down[0])
        elif up or down:
            raise NotSupportedYet(f"not supported yet: a single plane normal to {AXES[axis]}: "
                                  "the volume of the packing needs two opposite planes (or a "
                                  "stress_ref volume, guide 4.5)")
    return pairs


def walled_lengths(planes: Sequence[ObjectFix]) -> dict[int, str]:
    """Axis -> LAMMPS formula of the gap between its two opposite planes."""
    return {axis: f"({object_ref(up.fix_id, 'r')}+{object_ref(down.fix_id, 'r')})"
            for axis, (up, down) in opposite_planes(planes).items()}


def walled_strain_rates(objects: list[ObjectFix]) -> dict[int, str]:
    """Axis -> LAMMPS formula of the strain rate the objects load it at, d ln L / dt, as
    dp3D 3.6's tstress writes it (C20epsxdot ...: its loading rate on the release's large_dens
    case, whose pistons move): between two planes at +R_up and -R_down, each R growing at
    its VR R (R = R0 exp(VR t), eqs. 66-67), (VR_up R_up + VR_down R_down) / (R_up + R_down);
    across a cylinder that holds the particles, its VR (a master's displacement, eq. 69, is
    not counted)."""
    rates: dict[int, str] = {}
    planes = [p for p in objects if p.kind == ObjectKind.PLANE]
    for axis in walled_lengths(objects):
        up = next(p for p in planes if p.axis == axis and p.sign > 0)
        down = next(p for p in planes if p.axis == axis and p.sign < 0)
        r_up, r_down = object_ref(up.fix_id, "r"), object_ref(down.fix_id, "r")
        rates[axis] = (f"(({object_ref(up.fix_id, 'radial_rate')}*{r_up}+"
                       f"{object_ref(down.fix_id, 'radial_rate')}*{r_down})/({r_up}+{r_down}))")
    for c in holder_cylinders(objects):
        for k in range(3):
            if k != c.axis and k not in rates:
                rates[k] = object_ref(c.fix_id, "radial_rate")
    return rates


def holder_cylinders(objects: Sequence[ObjectFix]) -> list[ObjectFix]:
    """The cylinders that hold the particles (inside them)."""
    return [c for c in objects if c.kind == ObjectKind.CYLINDER and c.sign > 0]


def with_opposites(objects: list[ObjectFix]) -> list[ObjectFix]:
    """The objects, the upper plane of each walled axis with fix dp3d/object's 'opposite
    ID' naming the lower one (its span is the axis's length, packing_frame)."""
    uppers = {up.fix_id: down.fix_id for up, down in opposite_planes(objects).values()}
    return [o.with_keyword("opposite", uppers[o.fix_id]) if o.fix_id in uppers else o
            for o in objects]


def packing_frame(objects: list[ObjectFix], box: list[float],
                  spheres: Sequence[tuple[float, float, float, float]] = ()) -> Packing:
    """The packing's mid-points, lengths and volume (box: xlo ylo zlo xhi yhi zhi, m;
    spheres: the particles' x y z R at the start, m). An axis between two planes: half-way
    between them (the upper at +R_up, the lower at -R_down), the smaller of their distance
    and the particles' extent between them, max(x + R) - min(x - R). The two axes
    across a cylinder that holds the particles: its axis, and twice the smaller of its
    radius and the particles' radial extent max(r + R) (what dp3D 3.6 divides by, measured:
    docs/outputs.md, "Strains"); the volume is then that cross-section (less that of
    coaxial cylinders the particles surround) times the length along it. Otherwise: the
    box."""
    mids = [f"(0.5*({lo}+{hi}))" for lo, hi in (("xlo", "xhi"), ("ylo", "yhi"),
                                                  ("zlo", "zhi"))]
    mid0 = [0.5 * (box[k] + box[k + 3]) for k in range(3)]
    lengths = ["lx", "ly", "lz"]
    len0 = [box[k + 3] - box[k] for k in range(3)]
    for axis, (up, down) in opposite_planes(objects).items():
        if f"opposite {down.fix_id}" not in up.keywords:
            raise ValueError(f"{up.fix_id}: packing_frame needs with_opposites' planes")
        mids[axis] = (f"(0.5*({object_ref(up.fix_id, 'r')}-"
                      f"{object_ref(down.fix_id, 'r')}))")
        mid0[axis] = 0.5 * (up.size0 - down.size0)
        # the smaller of the planes' gap and the particles' extent between them (what dp3D
        # 3.6 divides by: the release's crushing and buckling, docs/outputs.md "Strains"),
        # as fix dp3d/object's span (with 'opposite', with_opposites): a single reference,
        # since LAMMPS parses a formula at each evaluation (every step for a termination)
        lengths[axis] = object_ref(up.fix_id, "span")
        extent0 = (max((s[axis] + s[3] for s in spheres), default=up.size0)
                   + max((s[3] - s[axis] for s in spheres), default=down.size0))
        len0[axis] = min(up.size0 + down.size0, extent0)
    volume = "*".join(lengths)
    vol0 = len0[0] * len0[1] * len0[2]
    holders = holder_cylinders(objects)
    if len(holders) > 1:
        raise NotSupportedYet("not supported yet: several cylinders holding the particles")
    commands: list[str] = []
    if holders:
        c = holders[0]
        cores = [p for p in objects
                 if p.kind == ObjectKind.CYLINDER and p.sign < 0 and p.axis == c.axis]
        a, b = (k for k in range(3) if k != c.axis)
        # the particles' reach from the axis, max(distance + R), reduced by the fix itself
        # (an atom-style variable and compute reduce cost 10 % of a large_dens run, evaluated
        # at every step for the termination and the tessellations' rule)
        reach = object_ref(c.fix_id, "particles_reach")
        size = object_ref(c.fix_id, "r")
        radius = f"ternary({size}<{reach},{size},{reach})"
        extent0 = max((math.hypot(s[a] - c.point[a], s[b] - c.point[b]) + s[3]
                       for s in spheres), default=c.size0)
        r0 = min(c.size0, extent0)
        for k in (a, b):
            mids[k] = object_ref(c.fix_id, CENTRE[k])
            mid0[k] = c.point[k]
            lengths[k] = f"(2.0*{radius})"
            len0[k] = 2.0 * r0
        section = f"PI*{radius}^2" + "".join(f"-PI*{object_ref(p.fix_id, 'r')}^2"
                                             for p in cores)
        volume = f"({section})*{lengths[c.axis]}"
        vol0 = (math.pi * r0 ** 2 - sum(math.pi * p.size0 ** 2 for p in cores)) \
            * len0[c.axis]
    return Packing(tuple(mids), tuple(mid0), tuple(lengths), tuple(len0), volume, vol0,
                   tuple(commands))


def wall_affine_commands(planes: list[ObjectFix], affine: tuple[bool, bool, bool],
                         controlled: set[int]) -> list[str]:
    """The particles' affine motion along each affine axis between two planes that move at
    the axis's strain rate (guide 6), as dp3D 3.6 moves them with the planes (measured:
    docs/contact_laws.md). Planes under stress control or with a motion line of their own
    are not measured: the particles are left to their push there."""
    out = []
    for axis in walled_lengths(planes):
        if not affine[axis] or axis in controlled:
            continue
        walls = [p for p in planes if p.kind == ObjectKind.PLANE and p.axis == axis]
        up = next(p for p in walls if p.sign > 0)
        down = next(p for p in walls if p.sign < 0)
        if not (up.default_motion and down.default_motion):
            continue
        out.append(fix(f"dp3d_wall_affine_{AXES[axis]}", "dp3d/wall_affine",
                       (up.fix_id, down.fix_id, AXES[axis])))
    return out


def bounded_axes(objects: list[ObjectFix]) -> tuple[int, ...]:
    """Axes that objects load instead of the box: between two planes, across a cylinder."""
    axes = set(walled_lengths(objects))
    for c in holder_cylinders(objects):
        axes.update(k for k in range(3) if k != c.axis)
    return tuple(sorted(axes))


def stress_ref_objects(objects: list[ObjectFix]) -> dict[int, list[ObjectFix]]:
    """Axis -> the '. stress_ref' objects that load it, in the file's order (guide 4.5): a
    plane its normal's axis, a cylinder the two axes across it."""
    loaded: dict[int, list[ObjectFix]] = {}
    for o in objects:
        if o.stress_ref:
            axes = [o.axis] if o.kind == ObjectKind.PLANE else [k for k in range(3)
                                                                 if k != o.axis]
            for k in axes:
                loaded.setdefault(k, []).append(o)
    return loaded


def stress_references(objects: list[ObjectFix]) -> dict[int, ObjectFix]:
    """Axis -> the first '. stress_ref' object that loads it: the one a stress control
    drives (reference_stress_formula gives the axis's reference stress)."""
    return {k: refs[0] for k, refs in stress_ref_objects(objects).items()}


def reference_stress_formula(axis: int, objects: list[ObjectFix], controlled: set[int]
                             ) -> str:
    """The LAMMPS formula of an axis's reference stress (guide 4.5): the mean of the
    stresses of every '. stress_ref' object that loads it, as dp3D 3.6's log shows it
    (measured on the release's large_dens case: its 'refsigzz' is the mean of its two
    pistons' stresses to 4 digits, docs/outputs.md); the first object's where an object
    controls the axis's stress (the others follow it)."""
    refs = stress_ref_objects(objects)[axis]
    if axis in controlled or len(refs) == 1:
        return object_ref(refs[0].fix_id, "stress")
    return "(" + "+".join(object_ref(o.fix_id, "stress") for o in refs) + f")/{len(refs)}"


def shared_references(objects: list[ObjectFix]) -> list[str]:
    """The axes that more than one '. stress_ref' object loads (the release's large_dens
    marks both pistons; dp3D 3.6 runs it), said in the log."""
    return [f"stress_ref: objects {', '.join(str(o.number) for o in refs)} are all "
            f"'. stress_ref' for axis {AXES[k]}: its reference stress (guide 4.5) is their "
            f"mean, as dp3D 3.6's; under a stress control the first, {refs[0].number}, gives "
            "it and the others follow it"
            for k, refs in sorted(stress_ref_objects(objects).items()) if len(refs) > 1]


def area_formulas(objects: list[ObjectFix], length: list[str], volume: str) -> dict[str, str]:
    """Fix id -> LAMMPS formula of the area its stress divides by: a plane normal to an
    axis, the packing's cross-section (its volume over its length along that axis); a
    cylinder, its side 2 pi Rc L."""
    out: dict[str, str] = {}
    for o in objects:
        if o.kind == ObjectKind.PLANE:
            out[o.fix_id] = f"({volume})/{length[o.axis]}"
        elif o.kind == ObjectKind.CYLINDER:
            out[o.fix_id] = f"2.0*PI*{object_ref(o.fix_id, 'r')}*{length[o.axis]}"
    return out
