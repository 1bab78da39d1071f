"""Motions and forces imposed on single particles (guide 2.12-2.13, '# imposed disp.
(i,m/s), rotation (i,0.), force (i,N/s) on part i:'): deltax= deltay= deltaz= (a velocity,
m/s, as dp3D 3.6 reads it: measured), deltar= (no rotation: the guide allows 0 only),
deltaFx= deltaFy= deltaFz= (a force growing at the rate, N/s). fix dp3d/imposed applies
them after the other fixes of a step."""

from __future__ import annotations

from .coordfile import CoordFile
from .errors import Dp3dInputError, NotSupportedYet
from .input_dp3d import Case
from .lammps_syntax import fix, rounded

IMPOSED_CLASS = "imposed disp. rotation force on part i"


def imposed_words(case: Case, coord: CoordFile, box_rates: tuple[float, float, float]
                  ) -> list[str]:
    """fix dp3d/imposed's words for every imposed motion and force of the input, in its
    order ([] without any)."""
    b = case.block(IMPOSED_CLASS)
    if b is None or not b.particles:
        return []
    if any(box_rates):
        raise NotSupportedYet("not supported yet: motions imposed on particles in a deforming "
                              "periodic box (the box's affine remap would move them too; "
                              "guide 2.12)", case.path, b.line)
    words: list[str] = []
    for name, pid, value, line in b.particles:
        if not 1 <= pid <= coord.n_particles:
            raise Dp3dInputError(f"{name}={pid},{value:g}: particle {pid} is not in the "
                                 f"coordinate file (1 to {coord.n_particles})", case.path, line)
        if name == "deltar":
            if value != 0.0:
                raise Dp3dInputError(f"deltar={pid},{value:g}: a rotation can be imposed only "
                                     "at 0 (guide 2.12: deltar=nnn,0.)", case.path, line)
            words += ["rotation", str(pid)]
        elif name.startswith("deltaF"):
            words += ["force_rate", str(pid), name[-1], rounded(value)]
        else:
            words += ["velocity", str(pid), name[-1], rounded(value)]
    return words


def imposed_commands(words: list[str]) -> list[str]:
    if not words:
        return []
    return ["# motions and forces imposed on particles (guide 2.12-2.13), after every other "
            "fix of a step", fix("dp3d_imposed", "dp3d/imposed", tuple(words))]
