"""Temperature stages outside the sintering mode: the thermal expansion of stiffness bonds
(T_expansion, guide 6), as dp3D 3.6 does it (measured on a bonded pair heated from T_init,
docs/contact_laws.md "Bonds: thermal expansion"): each bond's reference overlap falls as
delta_0 - d_0 beta (T - T_init), d_0 its centre distance when made, beta the mean of its two
materials' T_expansion; the radii do not change. The temperature is the stages' (no
conduction: the thermal key word is another mode).
"""

from __future__ import annotations

from .coordfile import CoordFile
from .errors import NotSupportedYet
from .input_dp3d import Case

EXPANSION_KEY = "thermal expansion"


def has_stages(case: Case) -> bool:
    """Whether the case gives a temperature stage (T_init, T_final, time)."""
    return any(b.values for b in case.stages())


def expansions(case: Case) -> dict[int, float]:
    """Each material's T_expansion (1/K), those given."""
    return case.material_values(EXPANSION_KEY, "T_thermal")


def expansion_given(case: Case) -> bool:
    """Whether some material expands, with a stage to heat it."""
    return has_stages(case) and any(v != 0.0 for v in expansions(case).values())


def pair_expansion(case: Case, i: int, j: int) -> float:
    """A bond's beta: the mean of its materials' T_expansion (dp3D 3.6: measured on a pair of
    materials 1e-3 and 3e-3, equal and unequal radii)."""
    beta = expansions(case)
    return 0.5 * (beta.get(i, 0.0) + beta.get(j, 0.0))


def check_heated(case: Case, coord: CoordFile, bonded: bool) -> None:
    """What runs of the stages outside the sintering mode: the elasto_plasticity mode with
    stiffness bonds, every axis free or walled; refused with its reason otherwise."""
    stages = [b for b in case.stages() if b.values]
    beta = {m: v for m, v in expansions(case).items() if v != 0.0}
    if not stages and not beta:
        return
    line = stages[0].line if stages else case.block(EXPANSION_KEY).line
    if case.mode != "elasto_plasticity" or not bonded:
        raise NotSupportedYet(f"not supported yet: temperature stages or T_expansion in the "
                              f"{case.mode} mode without bonds (dp3d-lmp runs them on stiffness "
                              "bonds in the elasto_plasticity mode; elsewhere they are the "
                              "thermal mode's, guide 2.14)", case.path, line)
    if beta and not stages:
        raise NotSupportedYet("not supported yet: T_expansion without a temperature stage "
                              "(the temperature then is dp3D's default, not measured)",
                              case.path, line)
    if beta and any(case.periodic):
        raise NotSupportedYet("not supported yet: thermal expansion with periodic axes: dp3D "
                              "3.6 moves its periodic box as the packing expands (measured: "
                              "a ring of bonds heated at 100 K/s follows beta dT/dt exactly, "
                              "an open chain of them up to 10 % faster), by a rule not "
                              "identified yet; free and walled axes run", case.path, line)
    if beta and any(max(i, j) > coord.n_particles for i, j in coord.bonds):
        raise NotSupportedYet("not supported yet: thermal expansion of bonds with objects (not "
                              "measured)", case.path, line)
