"""'# control of strain-rates for quasi-static conditions:' (guide 2.9, section 6).

kin_energy= is a proportional control of every loading rate on the normalised kinetic
energy of eq. (24), the multiplier bounded by ctrl_fact; ferror= the same on dp3D's force
error (tstress C28ferror, compute dp3d/force_error); vmax= the same on the largest particle
speed in dp3D's units (mean radius per time unit, measured); epsilon= divides every rate
by ctrl_fact once a strain passes it. All are done by fix dp3d/box (laws/box_control.h,
kinetic_rate_factor; 'strain_limit'); docs/numerics.md gives the update rule and its
interval.
"""

from __future__ import annotations

from .errors import Dp3dInputError, NotSupportedYet
from .input_dp3d import Case
from .scene import RateControl
from .units import DP3D_TIME_UNIT

CONTROL = "control of strain-rates for quasi-static conditions"

# Time between two updates of the multiplier, in Rayleigh times: the kinetic energy of the
# packing has answered the last change by then (docs/numerics.md: 10 holds the target to
# 2 % on the close-die compaction, 2 and 0.5 to 14 % and 17 %).
KIN_ENERGY_RAYLEIGH_TIMES = 10.0
# factor <- factor (target/measured)^KIN_ENERGY_EXPONENT: 1/2 because the kinetic energy of
# a quasi-static flow grows as the square of its rate (the guide prints 1, which overshoots
# by as much as it corrects: docs/numerics.md)
KIN_ENERGY_EXPONENT = 0.5
# equal-style variable the control reads: eq. (24), or -1 where it is undefined
KIN_ENERGY_VARIABLE = "dp3d_ekin_ctrl"
# ferror=: factor <- factor (target/measured)^FERROR_EXPONENT every FERROR_RAYLEIGH_TIMES;
# 0 without contacts leaves the factor. The force error answers a rate change within a few
# steps, and dp3D 3.6 updates at every step: measured on the close-die compaction, RMS of
# log10(C28/target) 0.185 at 10 Rayleigh times, 0.118 at 0.1, 0.097 at every step (0.164
# at 0.1 with the exponent 1/2); docs/numerics.md
FERROR_EXPONENT = 1.0
FERROR_RAYLEIGH_TIMES = 0.1
FERROR_VARIABLE = "dp3d_ferror_ctrl"
# vmax=: factor <- factor (target/measured)^VMAX_EXPONENT every VMAX_RAYLEIGH_TIMES, the
# measure the largest |v| of a particle in dp3D's units, the mean radius per its time unit
# (units.DP3D_TIME_UNIT; docs/numerics.md): the particles' speeds grow as the rate, hence
# the exponent 1
VMAX_EXPONENT = 1.0
VMAX_RAYLEIGH_TIMES = 10.0
VMAX_VARIABLE = "dp3d_vmax_ctrl"
CRITERIA = ("kin_energy", "ferror", "vmax", "epsilon")


def _criterion(case: Case) -> str | None:
    """'kin_energy', 'ferror', 'vmax' or 'epsilon', the one criterion given, or None;
    ctrl_fact= needs one."""
    given = [n for n in CRITERIA if case.value(CONTROL, n) is not None]
    if len(given) > 1:
        raise NotSupportedYet(f"not supported yet: {given[0]}= and {given[1]}= together "
                              "(guide 6 allows several criteria, but not how they combine)",
                              case.path, _line(case, given[1]))
    if not given:
        if case.value(CONTROL, "ctrl_fact") is not None:
            raise Dp3dInputError("ctrl_fact= bounds the multiplier of a strain-rate control: "
                                 "give kin_energy=, ferror=, vmax= or epsilon= with it, or "
                                 "remove it (guide 6)",
                                 case.path, _line(case, "ctrl_fact"))
        return None
    return given[0]


def rate_control(case: Case) -> tuple[str, float, float] | None:
    """(criterion, its value, ctrl_fact) of the strain-rate control, or None."""
    name = _criterion(case)
    if name is None:
        return None
    value, ctrl = case.value(CONTROL, name), case.value(CONTROL, "ctrl_fact")
    line = _line(case, name)
    if value <= 0.0:
        what = {"kin_energy": "a positive normalised kinetic energy, eq. (24) (the guide "
                              "suggests 1e-8 to 1e-7)",
                "ferror": "a positive force error (tstress C28ferror, between 0 and 1)",
                "vmax": "a positive particle speed in dp3D's units (mean radii per time "
                        "unit; the guide suggests 50 to 200)",
                "epsilon": "a positive strain"}[name]
        raise Dp3dInputError(f"{name}={value}: expected {what}", case.path, line)
    if ctrl is None:
        raise Dp3dInputError(f"{name}= needs ctrl_fact=, the largest factor by which the "
                             "strain rates may be multiplied or divided (guide 2.9, 6)",
                             case.path, line)
    if ctrl < 1.0:
        raise Dp3dInputError(f"ctrl_fact={ctrl}: expected a factor >= 1 (guide 6)",
                             case.path, _line(case, "ctrl_fact"))
    return name, value, ctrl


def kin_energy_target(case: Case) -> tuple[float, float] | None:
    """(target normalised kinetic energy, ctrl_fact), or None without kin_energy=."""
    control = rate_control(case)
    return (control[1], control[2]) if control and control[0] == "kin_energy" else None


def ferror_target(case: Case) -> tuple[float, float] | None:
    """(target force error, ctrl_fact), or None without ferror=."""
    control = rate_control(case)
    return (control[1], control[2]) if control and control[0] == "ferror" else None


def vmax_target(case: Case) -> tuple[float, float] | None:
    """(target largest particle speed in dp3D's units, ctrl_fact), or None without vmax=."""
    control = rate_control(case)
    return (control[1], control[2]) if control and control[0] == "vmax" else None


def vmax_time_unit(case: Case) -> float:
    """dp3D's unit of time (s), which with the mean radius makes vmax='s unit of speed."""
    return DP3D_TIME_UNIT[upscaled(case)]


def upscaled(case: Case) -> bool:
    """Whether dp3D upscales the masses (upscale(1) other than 0)."""
    return case.material_value("numerical parameters", "upscale", 1) != 0.0


def kin_energy_every(critical_time: float, timestep: float) -> int:
    """Steps between two updates of the kin_energy or ferror multiplier."""
    return max(1, round(KIN_ENERGY_RAYLEIGH_TIMES * critical_time / timestep))


def box_rate_control(case: Case, objects_refusal: str | None, every: int,
                     has_objects: bool = False) -> RateControl | None:
    """The strain-rate control fix dp3d/box applies (its 'strain_limit' or 'kin_energy'),
    or None; every: steps between two updates of the kin_energy multiplier. With objects,
    their motion follows the multiplier (fix dp3d/object rate_factor) unless
    objects_refusal says why one cannot."""
    control = rate_control(case)
    if control is None:
        return None
    name, value, ctrl = control
    if has_objects and name == "epsilon":
        raise NotSupportedYet("not supported yet: epsilon= with objects in the coordinate file "
                              "(guide 4.3): its strain is the periodic box's, and the objects "
                              "bound the loaded axes", case.path, _line(case, name))
    if objects_refusal:
        raise NotSupportedYet(f"not supported yet: {name}= with this coordinate file's objects "
                              f"(guide 4.3-4.4): {objects_refusal}", case.path, _line(case, name))
    if name == "epsilon":
        return RateControl(name, value, ctrl)
    if name == "ferror":
        steps = max(1, round(every * FERROR_RAYLEIGH_TIMES / KIN_ENERGY_RAYLEIGH_TIMES))
        return RateControl(name, value, ctrl, steps, FERROR_EXPONENT, FERROR_VARIABLE)
    if name == "vmax":
        steps = max(1, round(every * VMAX_RAYLEIGH_TIMES / KIN_ENERGY_RAYLEIGH_TIMES))
        return RateControl(name, value, ctrl, steps, VMAX_EXPONENT, VMAX_VARIABLE)
    return RateControl(name, value, ctrl, every, KIN_ENERGY_EXPONENT, KIN_ENERGY_VARIABLE)


def _line(case: Case, name: str) -> int | None:
    """The input_dp3D line of a keyword of the control block."""
    for b in reversed(case.all_blocks(CONTROL)):
        if name in b.values:
            return b.values[name].line
    return None
