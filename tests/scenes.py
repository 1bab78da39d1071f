"""The one builder of the small LAMMPS scenes that the law tests use: spheres placed by hand
in a box, pair dp3d with the given coefficients, and whatever fixes and computes a test adds.

    lmp = sphere_scene([(1, 0, 0, 0, 2 * R), (1, d, 0, 0, 2 * R)],
                       [f"pair_coeff 1 1 hertz {ESTAR!r}"], after=["timestep 1e-9"])

Each sphere is (type, x, y, z, diameter), in SI; the scene ends with 'run 0' (forces set, no
step taken) unless run0 is False.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence

from mpi4py import MPI  # noqa: F401  (before lammps)

import lammps

Sphere = tuple[int, float, float, float, float]


def sphere_scene(spheres: Sequence[Sphere], coeffs: Iterable[str], *, pair_style: str = "dp3d",
                 types: int = 1, half_edge: float = 0.01,
                 region: tuple[float, float, float, float, float, float] | None = None,
                 boundary: str = "f f f", newton: str = "on", before_pair: Iterable[str] = (),
                 after: Iterable[str] = (), run0: bool = True, comm=None,
                 dynamic_radius: bool = False) -> lammps.lammps:
    """A LAMMPS instance holding the spheres; region (xlo xhi ylo yhi zlo zhi) or a cube of
    half_edge about the origin; before_pair: commands between the atoms and pair_style
    (fix property/atom, computes the pair needs); dynamic_radius: atom_style sphere 1, whose
    radii a fix may change during a run."""
    kwargs = {"comm": comm} if comm is not None else {}
    lmp = lammps.lammps(cmdargs=["-screen", "none", "-log", "none"], **kwargs)
    lo_hi = region if region is not None else (-half_edge, half_edge) * 3
    commands = ["units si", f"atom_style sphere{' 1' if dynamic_radius else ''}",
                "atom_modify map array", f"newton {newton}",
                f"boundary {boundary}", "comm_modify vel yes",
                "region b block " + " ".join(f"{v!r}" for v in lo_hi),
                f"create_box {types} b"]
    commands += [f"create_atoms {t} single {float(x)!r} {float(y)!r} {float(z)!r}"
                 for t, x, y, z, _ in spheres]
    commands += [f"set atom {k} diameter {float(d)!r}"
                 for k, (*_, d) in enumerate(spheres, start=1)]
    commands += [*before_pair, f"pair_style {pair_style}", *coeffs, *after]
    if run0:
        commands.append("run 0")
    try:
        for c in commands:
            lmp.command(c)
    except Exception:
        lmp.close()
        raise
    return lmp
