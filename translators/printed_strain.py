"""The strains dp3D 3.6 prints and stops on: tstress's C2epsx C3epsy C4epsz (and the same
columns of zave, cstatus, object, _tag, _spy and the log), the `epsilon>=` termination and
the `epsilon=` output schedules. Measured on dp3D_seq (docs/outputs.md, "Strains"):

- an axis that the box or two planes deform: ln(L/L0), the packing's own strain;
- an axis along cylinders: that strain times (1 + the number of cylinders along it). With
  one cylinder around a column of two spheres between two planes, dp3D prints twice the
  planes' strain, with two cylinders three times it; its density follows the true volume;
- an axis across a cylinder that holds the particles and does not move: ln of the
  particles' extent, max(x + R) - min(x - R), over its value at the start (the release's
  large_dens unloading, to 4 digits);
- an axis across a cylinder that moves: ln(Rc/Rc0), the cylinder's strain (also where the
  particles' extent is smaller than its diameter and sets the volume);
- an axis between two planes that move: the planes' strain ln(gap/gap0) (the column above,
  the spheres between planes of tests/test_wall_affine.py), whatever the particles' extent;
  between two planes at rest: that of the smaller of the gap and the particles' extent,
  which the volume divides by (the release's buckling bar, whose planes stand away from it:
  its C2epsx C3epsy follow the bar's lateral extent).

Our named columns eps_xx eps_yy eps_zz keep the packing's own strain, that of the lengths
the density divides by."""

from __future__ import annotations

from collections.abc import Sequence

from .coordfile import ObjectKind
from .lammps_syntax import equal, exact, per_atom, reduce
from .objects import AXES, ObjectFix, holder_cylinders, object_ref, walled_lengths


def is_fixed(c: ObjectFix, rates: Sequence[float], controlled: set[int]) -> bool:
    """A cylinder whose radius does not move: no motion line, no strain rate on the axes
    across it, no stress control on them."""
    across = [k for k in range(3) if k != c.axis]
    return (c.default_motion and all(rates[k] == 0.0 for k in across)
            and not controlled.intersection(across))


def printed_strain_commands(objects: Sequence[ObjectFix], rates: Sequence[float],
                            controlled: set[int],
                            spheres: Sequence[tuple[float, float, float, float]]) -> list[str]:
    """LAMMPS commands defining v_dp3d_epsx v_dp3d_epsy v_dp3d_epsz (dp3D's printed strains)
    and v_dp3d_epsmax, the largest of their magnitudes (dp3D's `epsilon`), from the packing's
    v_dp3d_eps_xx ...; spheres: the particles' x y z R at the start (m)."""
    across: dict[int, ObjectFix] = {}
    for c in holder_cylinders(objects):
        across.update({k: c for k in range(3) if k != c.axis})
    extent = sorted(k for k, c in across.items() if is_fixed(c, rates, controlled))
    planes = [o for o in objects if o.kind == ObjectKind.PLANE]
    moving_planes = {k: gap for k, gap in walled_lengths(planes).items()
                     if rates[k] != 0.0 or k in controlled
                     or not all(p.default_motion for p in planes if p.axis == k)}
    out = ["# the strains dp3D 3.6 prints and stops on (translators/printed_strain.py)"]
    if extent:
        out.append("# across a fixed cylinder: the particles' extent max(x+R)-min(x-R)")
        out += [per_atom(f"dp3d_{s}_{AXES[k]}", f"{AXES[k]}{op}radius")
                for k in extent for s, op in (("hi", "+"), ("lo", "-"))]
        out += [reduce(f"dp3d_extent_{s}", m, [f"v_dp3d_{s}_{AXES[k]}" for k in extent])
                for s, m in (("hi", "max"), ("lo", "min"))]
    for k in range(3):
        a = AXES[k]
        if k in extent:
            n = extent.index(k) + 1
            start = max(s[k] + s[3] for s in spheres) - min(s[k] - s[3] for s in spheres)
            formula = f"ln((c_dp3d_extent_hi[{n}]-c_dp3d_extent_lo[{n}])/{exact(start)})"
        elif k in across:
            c = across[k]
            formula = f"ln({object_ref(c.fix_id, 'r')}/{exact(c.size0)})"
        else:
            along = sum(1 for o in objects if o.kind == ObjectKind.CYLINDER and o.axis == k)
            strain = f"v_dp3d_eps_{a}{a}"
            if k in moving_planes:
                gap0 = sum(p.size0 for p in planes if p.axis == k)
                strain = f"ln({moving_planes[k]}/{exact(gap0)})"
            formula = (f"{1 + along}*" if along else "") + strain
        out.append(equal(f"dp3d_eps{a}", formula))
    out += [equal("dp3d_epsmax_xy", "ternary(abs(v_dp3d_epsx)>abs(v_dp3d_epsy),"
                                    "abs(v_dp3d_epsx),abs(v_dp3d_epsy))"),
            equal("dp3d_epsmax", "ternary(v_dp3d_epsmax_xy>abs(v_dp3d_epsz),"
                                 "v_dp3d_epsmax_xy,abs(v_dp3d_epsz))")]
    return out
