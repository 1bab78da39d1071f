"""stress_ref (guide 4.5): objects whose stress is the reference stress of their axes, and
stress control through them.

A plane normal to x, y or z marked '. stress_ref' gives the stress of its axis; a cylinder
along a box axis gives the radial stress, that of the two axes across it. With the general
key word 'stress_ref', these stresses replace Love's stress of eq. (63) for those axes in
the stop conditions, the output schedules and tstress. Where '# loading conditions:' asks
for the stress of such an axis (sigzz= ...), the object's own strain rate (eq. 66) is the
one the controller drives, with the law of the box controller; the plane opposite a
controlled plane moves with it.
"""

from __future__ import annotations

from .coordfile import CoordFile, ObjectKind
from .errors import Dp3dInputError, NotSupportedYet
from .input_dp3d import Case
from .lammps_syntax import object_control_words
from .objects import AXES, ObjectFix, stress_references
from .reference_volume import reference_path
from .scene import Controller

# PID_controller: dp3d-lmp's standard gains (P, I, D), which P_fact, I_fact, D_fact multiply,
# and its time constant: the time the given strain rate takes to strain the box by 1e-3
# (docs/contact_laws.md).
PID_STANDARD_GAINS = (1.0, 1.0, 0.1)
PID_STRAIN_SCALE = 1.0e-3


def controller(case: Case, r0: float) -> Controller:
    """The stress controller: its proportional gain, and under PID_controller its integral
    and derivative gains and its time constant (the time r0 takes to strain by 1e-3)."""
    gain = PID_STANDARD_GAINS[0] * case.value("numerical parameters", "P_fact")
    if "PID_controller" not in case.flags("general key words"):
        for name in ("I_fact", "D_fact"):
            if case.value("numerical parameters", name) != 1.0:
                raise Dp3dInputError(f"{name}= acts only with PID_controller under "
                                     "'# general key words:' (guide 6)", case.path)
        return Controller(gain)
    ki = PID_STANDARD_GAINS[1] * case.value("numerical parameters", "I_fact")
    kd = PID_STANDARD_GAINS[2] * case.value("numerical parameters", "D_fact")
    return Controller(gain, (ki, kd, PID_STRAIN_SCALE / r0))


def check_stress_ref(case: Case, coord: CoordFile) -> None:
    """The general key word and the objects' '. stress_ref' lines go together (guide 4.5)."""
    flag = "stress_ref" in case.flags("general key words")
    marked = [coord.n_particles + k + 1 for k, o in enumerate(coord.objects) if o.stress_ref]
    where = coord.path or "coordinate file"
    if marked and not flag:
        raise Dp3dInputError(f"object {marked[0]} is marked '. stress_ref' but '# general key "
                             "words:' of input_dp3D lacks 'stress_ref': give both (guide 4.5)",
                             where)
    ref = reference_path(coord)
    if flag and not marked:
        if ref is not None and ref.exists():
            return      # the reference volume's stress (reference_volume.py)
        raise Dp3dInputError("'stress_ref' under '# general key words:' needs an object "
                             f"marked '. stress_ref' in {where} (guide 4.5) or a reference "
                             f"volume file {where}_ref", case.path)


def object_stress_control(case: Case, objects: list[ObjectFix], rates: tuple[float, float, float]
                          ) -> tuple[list[ObjectFix], set[int]]:
    """The objects with 'control' (and 'scale_with' for the planes opposite), and the axes
    whose stress control they take over from the box."""
    refs = stress_references(objects)
    sig = {k: case.value("loading conditions", f"sig{a}{a}") for k, a in enumerate(AXES)}
    b = case.block("loading conditions")
    line = b.line if b else None
    pressure = case.value("loading conditions", "pressure")
    if pressure is not None and refs:
        raise NotSupportedYet("not supported yet: pressure= with stress_ref objects; give "
                              "sigxx= ... for the axes they load (guide 4.5)", case.path, line)
    fixes = {o.fix_id: o for o in objects}
    controlled: set[int] = set()
    for ref in {o.fix_id: o for o in refs.values()}.values():
        axes = [k for k, o in refs.items() if o is ref and sig[k] is not None]
        if not axes:
            continue      # a reference stress only (stop conditions, outputs)
        targets = {sig[k] for k in axes}
        if ref.kind == "cylinder" and (len(axes) != 2 or len(targets) != 1):
            raise Dp3dInputError(f"object {ref.number} (cylinder along {AXES[ref.axis]}) "
                                 "controls the radial stress: give the same sig"
                                 + "".join(f"{AXES[k]}{AXES[k]}= " for k in range(3)
                                           if k != ref.axis)
                                 + "(guide 4.5)", case.path, line)
        target = targets.pop()
        if target == 0.0:
            raise NotSupportedYet("not supported yet: a stress_ref target of 0 needs a stress "
                                  "scale for its controller (guide 2.16)", case.path, line)
        r0 = max(abs(rates[k]) for k in axes)
        if r0 == 0.0 or not ref.default_motion:
            raise Dp3dInputError(f"sig{AXES[axes[0]] * 2}= on object {ref.number} needs the "
                                 f"strain rate eps{AXES[axes[0]]}dot= of its axis, and no "
                                 "irate line on it, to set the rate of its controller "
                                 "(guide 4.5, 6)", case.path, line)
        fixes[ref.fix_id] = fixes[ref.fix_id].with_keyword(
            *object_control_words(target, controller(case, r0)))
        controlled.update(axes)
        if ref.kind == ObjectKind.PLANE:
            for o in objects:      # the opposite plane moves with the controlled one
                if (o.kind == ObjectKind.PLANE and o.axis == ref.axis and o is not ref
                        and o.default_motion):
                    fixes[o.fix_id] = fixes[o.fix_id].with_keyword("scale_with", ref.fix_id)
    return [fixes[o.fix_id] for o in objects], controlled
