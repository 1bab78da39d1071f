"""The typed scene the translator builds, part by part (issue 15, item 6): its materials
and the box's loading here; the contact model of each material pair in contact_model.py;
the objects in objects.py (ObjectFix) with their kinds in coordfile.py (ObjectKind); the
numerics in numerics.py (Numerics); what the run writes in lammps_input.py (Outputs).
lammps_syntax.py writes them as LAMMPS commands."""

from __future__ import annotations

from dataclasses import dataclass
from typing import NamedTuple


class Material(NamedTuple):
    """One material of the scene (guide 6: elastic parameters, density), in SI."""

    young: float      # E (Pa)
    poisson: float    # nu
    density: float    # kg/m3


@dataclass(frozen=True)
class AxisLoad:
    """One periodic axis of the box under '# loading conditions:' (guide 6): its strain rate
    (1/s), or a stress target (Pa, tension positive) that its controller reaches at most at
    that rate."""

    axis: int
    rate: float
    stress: float | None = None


@dataclass(frozen=True)
class Controller:
    """The stress controller's proportional gain, and under PID_controller its integral and
    derivative gains and time constant (s)."""

    gain: float
    pid: tuple[float, float, float] | None = None


@dataclass(frozen=True)
class RateControl:
    """'# control of strain-rates for quasi-static conditions:' (guide 2.9): past a strain
    ('epsilon'), every rate divided by ctrl_fact; or ('kin_energy') every rate multiplied so
    that eq. (24) stays near its target, by at most ctrl_fact, every `every` steps."""

    criterion: str
    value: float
    ctrl_fact: float
    every: int = 0
    exponent: float = 0.0
    variable: str = ""        # the equal-style variable of eq. (24) that it reads


@dataclass(frozen=True)
class BoxLoading:
    """What fix dp3d/box does: the loaded axes, a pressure target (Pa) with the largest rate
    its controller may use, the affine axes, how the box velocity follows its length
    ('current' or 'constant'), the controller of the stress targets, the axis whose stress
    fracture= follows, where the stress is read (the reference volume's variables, else
    Love's stress of the box) and the strain-rate control."""

    axes: tuple[AxisLoad, ...]
    pressure: tuple[float, float] | None
    affine: tuple[bool, bool, bool]
    velocity: str
    controller: Controller | None
    fracture_axis: int | None
    reference_stress: bool
    rate_control: RateControl | None
    # the viscoplasticity mode's stress control: (N, gain, limit) of fix dp3d/box viscous
    viscous: tuple[float, float, float] | None = None
    # the sintering mode's stress control: the fix dp3d/viscous_solve that solves the rates
    sinter: str | None = None


@dataclass(frozen=True)
class Outputs:
    """What the run writes (guide 5; '# writing ... files:' of guide 6): the coordinate-file
    and output-file schedules as (quantity, increment) or ('none'|'end', None), the steps
    between two dumps of the ``lmp -in`` path, whether the _coord files carry each particle's
    stress (eq. 61), whether the reference volume's stress is read (its particle virial is
    then in case.lmp), and the tstress columns after dp3D's (eq. 64 per material, the
    strain-rate control's factor)."""

    coordinate_schedule: tuple[str, float | None]
    output_schedule: tuple[str, float | None]
    dump_every: int
    particle_stress: bool
    reference_stress: bool
    tstress_extra_columns: tuple[str, ...]
    love_stress: bool = False   # stress_ref objects: dp3D's tstress shows Love's stress
