"""large_dens (guide 2.7, eqs. 13-23): the inputs of the high-density contact law.

The Harthong et al. (2009) coefficients alpha1(m), beta1(m), gamma1(m), delta1 and
alpha2(m) of eqs. (17)-(18) are in neither the guide nor the project's notes (notes 3):
they are read from the file 'harthong_coefficients' beside input_dp3D, one 'name=value'
per line, for the scene's hardening exponent m = 1/Mstrain. There are no defaults: a
missing file or value is a clear error that names what is missing.

Each particle's initial local density comes from '<coordinate file>_voronoi_dens'
(docs/outputs.md; 'dp3d-lmp voronoi FILE' writes it), its current one from the radical
Voronoi tessellation, refreshed every time the largest strain rate has strained the
packing by REFRESH_STRAIN (fix dp3d/local_density).
"""

from __future__ import annotations

from pathlib import Path

from .coordfile import CoordFile
from .errors import Dp3dInputError, NotSupportedYet
from .input_dp3d import Case

HARTHONG_FILE = "harthong_coefficients"
HARTHONG_NAMES = ("alpha1", "beta1", "gamma1", "delta1", "alpha2")
# strain between two tessellations: the local densities change by about this fraction
# (benchmarks/large_dens_refresh.py measures what it costs in accuracy and time)
REFRESH_STRAIN = 1.0e-3
MAX_REFRESH_STEPS = 10000
# ghost cutoff of the tessellation, in largest diameters (notes: lammps_22Jul2025 section 6)
VORONOI_GHOST_DIAMETERS = 3.0


def large_dens_d1(case: Case) -> float | None:
    """d1 of eq. (18) (large_dens=d1), or None without large_dens."""
    d1 = case.value("general key words", "large_dens")
    if d1 is None:
        return None
    if not 0.0 < d1 <= 1.0:
        raise Dp3dInputError(f"large_dens={d1}: expected the relative density at which the "
                             "material becomes incompressible, in (0, 1] (guide 2.7, eq. 18)",
                             case.path)
    return d1


def read_harthong(case: Case) -> dict[str, float]:
    """The coefficients of eqs. (17)-(18) from CASE/harthong_coefficients."""
    path = Path(case.path).parent / HARTHONG_FILE
    needed = ", ".join(HARTHONG_NAMES)
    why = ("large_dens (guide 2.7) needs the coefficients alpha1(m), beta1(m), gamma1(m), "
           "delta1 and alpha2(m) of Harthong et al. (2009), eqs. (17)-(18), which neither the "
           "guide nor dp3d-lmp gives")
    if not path.is_file():
        raise Dp3dInputError(f"{why}: write them in {path}, one per line ({needed}, e.g. "
                             "'alpha1=...'; docs/contact_laws.md)", case.path)
    got: dict[str, float] = {}
    for n, raw in enumerate(path.read_text().splitlines(), start=1):
        line = raw.split("#", 1)[0].strip()
        if not line:
            continue
        name, eq, value = line.partition("=")
        name = name.strip()
        if not eq or name not in HARTHONG_NAMES:
            raise Dp3dInputError(f"expected 'name=value' with name one of {needed}, found "
                                 f"'{raw.strip()}'", str(path), n)
        try:
            got[name] = float(value.replace("D", "E").replace("d", "e"))
        except ValueError:
            raise Dp3dInputError(f"{name}: expected a number, found '{value.strip()}'",
                                 str(path), n) from None
    missing = [k for k in HARTHONG_NAMES if k not in got]
    if missing:
        raise Dp3dInputError(f"{why}: missing {', '.join(missing)}", str(path))
    return got


def read_initial_densities(coord: CoordFile) -> str:
    """The text of the fix's density0 file: 'n density' rows from <coord>_voronoi_dens."""
    path = Path(f"{coord.path}_voronoi_dens")
    if not path.is_file():
        raise Dp3dInputError(f"large_dens starts from each particle's local density in {path} "
                             f"(guide 2.7): make it with 'dp3d-lmp voronoi {coord.path}'",
                             coord.path)
    rows: dict[int, float] = {}
    for n, raw in enumerate(path.read_text().splitlines(), start=1):
        if not raw.strip() or raw.lstrip().startswith("#"):
            continue
        parts = raw.split()
        try:
            k, d = int(parts[0]), float(parts[1])
        except (ValueError, IndexError):
            raise Dp3dInputError(f"expected 'n density', found '{raw.strip()}'", str(path),
                                 n) from None
        if not 0.0 < d <= 1.0 or not 1 <= k <= coord.n_particles:
            raise Dp3dInputError(f"particle {k}, density {d}: expected n in 1..{coord.n_particles}"
                                 " and a density in (0, 1]", str(path), n)
        rows[k] = d
    if len(rows) != coord.n_particles:
        raise Dp3dInputError(f"{len(rows)} densities for {coord.n_particles} particles: "
                             f"remake it with 'dp3d-lmp voronoi {coord.path}'", str(path))
    return "".join(f"{k} {rows[k]:.12e}\n" for k in sorted(rows))


def check_large_dens(case: Case, d1: float | None) -> None:
    """sig_N acts only under large_dens (bonds are not supported yet); what large_dens
    does not combine with yet."""
    sig_n = case.pair_values("bond strength in tension", "sig_N")
    if d1 is None:
        if any(v != 0.0 for v in sig_n.values()):
            raise NotSupportedYet("not supported yet: sig_N (bond strength in tension) acts "
                                  "with bonds (guide 2.9, not supported yet) or large_dens",
                                  case.path)
        return
    if case.mode != "elasto_plasticity":
        raise Dp3dInputError("large_dens acts in the elasto_plasticity mode (guide 2.7)",
                             case.path)
    if case.value("plastic parameters", "Nvisco", 0.0):
        raise NotSupportedYet("not supported yet: large_dens with Nvisco (eq. 13 is rate "
                              "independent)", case.path)
    if any(v > 0.0 for v in case.pair_values("work of adhesion parameters", "adhes").values()):
        raise NotSupportedYet("not supported yet: adhesion (adhes > 0) with large_dens: its "
                              "bonds hold tension up to sig_N instead (eqs. 19-23)", case.path)
    if case.flags("elasto_plasticity and jamming key words") not in ((), ("none",)):
        raise NotSupportedYet("not supported yet: large_dens with "
                              f"{' '.join(case.flags('elasto_plasticity and jamming key words'))}",
                              case.path)


def refresh_steps(strain_rate: float, dt: float) -> int:
    """Steps between two tessellations: REFRESH_STRAIN at the largest strain rate."""
    if strain_rate <= 0.0:
        return MAX_REFRESH_STEPS
    return max(1, min(MAX_REFRESH_STEPS, round(REFRESH_STRAIN / (strain_rate * dt))))


def local_density_commands(every: int) -> list[str]:
    return [
        "# large_dens (guide 2.7): each particle's local density, its volume over its radical",
        "# Voronoi cell, refreshed every REFRESH_STRAIN of strain; its initial value from",
        "# <coordinate file>_voronoi_dens (eq. 18)",
        "fix dp3d_rho all property/atom d_dp3d_rho d_dp3d_rho0 ghost yes",
        "variable dp3d_radius atom radius",
        "compute dp3d_voronoi all voronoi/atom radius v_dp3d_radius",
        f"fix dp3d_local_density all dp3d/local_density dp3d_voronoi every {every} "
        "density0_file ${dp3d_dir}/initial_density.si",
    ]
