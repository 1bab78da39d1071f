"""Objects of the coordinate file (guide 4.3-4.5) as LAMMPS fixes: what this version
translates, and a clear 'not supported yet' for the rest.

A plane normal to x, y or z becomes ``fix dp3d/plane``: its contacts use pair dp3d's laws
with the object's material; by default its R follows the strain rate of its axis from
'# loading conditions:' (eq. 66), 'irate'/'srate' lines set (VX VY VZ VR) instead
(eqs. 66-67). An axis bounded by two opposite planes is measured between them: its length
is R(+n) + R(-n), for the relative density and the stresses (docs/outputs.md).
"""

from __future__ import annotations

from dataclasses import dataclass

from .coordfile import CoordFile, CoordObject
from .errors import Dp3dInputError, NotSupportedYet
from .input_dp3d import Case

AXES = "xyz"


@dataclass(frozen=True)
class PlaneFix:
    fix_id: str
    number: int            # the object's number in dp3D's numbering (after the particles)
    axis: int
    sign: int              # +1: normal +axis (upper wall), -1: lower wall
    command: str


def _axis_of(o: CoordObject) -> tuple[int, int] | None:
    n = o.params[:3]
    for k in range(3):
        others = [abs(n[j]) for j in range(3) if j != k]
        if abs(abs(n[k]) - 1.0) < 1e-9 and max(others) < 1e-9:
            return k, 1 if n[k] > 0 else -1
    return None


def plane_fixes(case: Case, coord: CoordFile, scale: float,
                rates: tuple[float, float, float]) -> list[PlaneFix]:
    """The fixes of the coordinate file's objects; NotSupportedYet for what is not yet."""
    out: list[PlaneFix] = []
    where = coord.path or "coordinate file"
    for k, o in enumerate(coord.objects):
        number = coord.n_particles + k + 1
        name = f"object {number} ({o.kind})"
        if o.kind != "plane":
            raise NotSupportedYet(f"not supported yet: {name}: only planes are translated so "
                                  "far (guide 4.3)", where)
        if o.slave_of is not None or o.stress_ref:
            what = "slave" if o.slave_of is not None else "stress_ref"
            raise NotSupportedYet(f"not supported yet: {name}: '{what}' (guide 4.4-4.5)", where)
        ax = _axis_of(o)
        if ax is None:
            raise NotSupportedYet(f"not supported yet: {name}: a plane whose normal is not x, y "
                                  f"or z (normal {o.params[:3]})", where)
        axis, sign = ax
        if case.periodic[axis]:
            raise Dp3dInputError(f"{name} is normal to {AXES[axis]}, which '# periodic "
                                 "conditions:' makes periodic: a wall needs a non-periodic axis "
                                 "(e.g. 1x1y0z for walls normal to z)", case.path)
        # eq. (66): by default the strain rate of the plane's axis
        vx, vy, vz, vr = 0.0, 0.0, 0.0, rates[axis]
        for m in o.motions:
            if m.kind not in ("irate", "srate", "rate"):
                raise NotSupportedYet(f"not supported yet: {name}: '{m.kind}' motion "
                                      "(guide 4.4)", where)
            vx, vy, vz, vr = m.values
        r = o.params[3] * scale
        fid = f"dp3d_obj{number}"
        cmd = (f"fix {fid} all dp3d/plane {o.params[0]:.1f} {o.params[1]:.1f} "
               f"{o.params[2]:.1f} {r:.16e} {o.material + 1} rate {vx:.10e} {vy:.10e} "
               f"{vz:.10e} {vr:.10e}")
        out.append(PlaneFix(fid, number, axis, sign, cmd))
    return out


def walled_lengths(planes: list[PlaneFix]) -> dict[int, str]:
    """Axis -> LAMMPS formula of its length between two opposite planes."""
    lengths: dict[int, str] = {}
    for axis in range(3):
        up = [p for p in planes if p.axis == axis and p.sign > 0]
        down = [p for p in planes if p.axis == axis and p.sign < 0]
        if up and down:
            lengths[axis] = f"(f_{up[0].fix_id}[4]+f_{down[0].fix_id}[4])"
        elif up or down:
            raise NotSupportedYet(f"not supported yet: a single plane normal to {AXES[axis]}: "
                                  "the volume of the packing needs two opposite planes (or a "
                                  "stress_ref volume, guide 4.5)")
    return lengths
