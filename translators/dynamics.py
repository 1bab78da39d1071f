"""The dynamics of a run where the command line leaves them open: dp3D 3.6's under
large_dens, dp3d-lmp's own elsewhere (docs/numerics.md, docs/dp3d_comparison.md).

The five choices (the command line's options of the same names):
- damping: 'cundall' (LAMMPS's fix damping/cundall) or 'dp3d' (dp3D's velocity reset and
  viscous contact damping);
- mass_scaling: 'pressure', 'fixed' or 'dp3d' (dp3D's masses and time step);
- tangential_slip: 'elastic' or 'whole' (what delta_t keeps while a contact slides);
- wall_affine: 'no' or 'yes' (the particles' affine motion between two planes, as dp3D);
- object_slip: 'particle', 'affine' or 'affine-planes' (the slip against an object).
"""

from __future__ import annotations

# dp3d-lmp's own dynamics: nearer quasi-static than dp3D's, where they cost little
OWN_DYNAMICS = {"damping": "cundall", "mass_scaling": "pressure", "tangential_slip": "elastic",
                "wall_affine": "no", "object_slip": "particle"}

# dp3D 3.6's dynamics and wall motions, the defaults under large_dens. On the release's
# large_dens case (4000 particles, 0.50 to 0.90) they take dp3D's step count (14 100 steps
# against its 12 722) and give the pistons' sigma_zz within 1.6 % RMS of dp3D's; dp3d-lmp's
# own took 990 710 steps, 44 times the time, for 5.9 % (docs/dp3d_comparison.md). Against
# dp3D at a quarter of its step, the nearest to a converged dp3D, the two are alike (5.85 /
# 1.22 % and 4.35 / 3.18 % RMS, sigma_zz / sigma_xx). Without the wall motions dp3D's masses
# and damping put the pistons at 4 times dp3D's stress, so they come together.
LARGE_DENS_DYNAMICS = {"damping": "dp3d", "mass_scaling": "dp3d", "tangential_slip": "whole",
                       "wall_affine": "yes", "object_slip": "affine"}


def option_word(choice: str) -> str:
    """The command line's option of a choice: mass_scaling -> --mass-scaling."""
    return "--" + choice.replace("_", "-")


# kin_energy= holds eq. (24)'s Ec/(n max(NR)), which goes with the masses: its targets
# (guide 2.9: 1e-8 to 1e-7) are for dp3D's. On the release's buckling bar dp3d-lmp's own
# masses (3.9e24 times, against dp3D's 1.7e16) pin the multiplier at 1/ctrl_fact with Ec
# at 1e3 times the target; dp3D's hold it, and sigma_zz(eps_zz) is dp3D's within 0.2 %
# (docs/dp3d_comparison.md).
KIN_ENERGY_MASSES = "dp3d"


def resolve_dynamics(options: dict[str, str | None], large_dens: bool,
                     kin_energy: bool = False) -> list[str]:
    """Fill the dynamics that OPTIONS leaves open (absent or None) with the scene's defaults,
    in place; returns the log's note on those it chose under large_dens or for kin_energy=
    (none elsewhere)."""
    defaults = LARGE_DENS_DYNAMICS if large_dens else OWN_DYNAMICS
    chosen = [k for k in defaults if options.get(k) is None]
    for k in chosen:
        options[k] = defaults[k]
    if kin_energy and not large_dens and "mass_scaling" in chosen:
        options["mass_scaling"] = KIN_ENERGY_MASSES
        return [f"kin_energy=: dp3D 3.6's masses by default ({option_word('mass_scaling')} "
                f"{KIN_ENERGY_MASSES}), for which its target is set (guide 2.9, eq. 24)"]
    if not (large_dens and chosen):
        return []
    words = " ".join(f"{option_word(k)} {defaults[k]}" for k in chosen)
    own = " ".join(f"{option_word(k)} {OWN_DYNAMICS[k]}" for k in chosen)
    notes = [f"large_dens: dp3D 3.6's dynamics and wall motions by default ({words}): on the "
             "release's large_dens case they follow dp3D within its own noise in dp3D's "
             "number of steps (docs/dp3d_comparison.md); dp3d-lmp's own dynamics, nearer "
             f"quasi-static and some 40 times slower there: {own}"]
    pulled = [k for k in ("damping", "mass_scaling") if k in chosen]
    if len(pulled) == 1 and (options["damping"] == "dp3d") != (options["mass_scaling"] == "dp3d"):
        given = "mass_scaling" if pulled == ["damping"] else "damping"
        notes.append(f"WARNING: large_dens: {option_word(given)} {options[given]} was given "
                     "and the other of the damping and the masses is dp3D's by default: "
                     "that mix is not measured (docs/dp3d_comparison.md); give both")
    return notes
