"""large_dens (guide 2.7, eqs. 13-23): the inputs of the high-density contact law.

The coefficients alpha1, beta1, gamma1, delta1 and alpha2 of eqs. (17)-(18) are those of
Harthong et al. (2009), eqs. (10)-(11), for the hardening exponent n = Mstrain
(docs/references.md section 3):
published_harthong_coefficients(). A file 'harthong_coefficients' beside input_dp3D, one
'name=value' per line, overrides them (the log says which were used).

The law as dp3D 3.6 computes it (docs/references.md section 8, measured): the loading slope
dN/d(delta) = min(2 S, K) of eq. (14) (k = 2; k = 1, the paper's dF = S dh, is the option
'--large-dens-slope paper'), K = 2 E* f a with the geometric a = sqrt(2 R* delta) and dp3D's
f(a/R, nu) (laws/large_dens.h), d1 = 1 (dp3D accepts only the bare keyword or 1).

Each particle's initial local density comes from '<coordinate file>_voronoi_dens'
(docs/outputs.md; 'dp3d-lmp voronoi FILE' writes it), its current one from the radical
Voronoi tessellation, redone each time the packing's volume has changed by
REFRESH_STRAIN in |ln(V/V_last)| since the last one, as dp3D 3.6 does (fix
dp3d/local_density). The tessellation's container is what
dp3D 3.6's is (measured: the cells of a packing in a cylinder between two pistons agree
with dp3D's to the 5 digits of its positions): the objects where they are now, each a
wall of voro++'s kind (compute dp3d/radical_cell, laws/radical_cell.h), and on the
non-periodic axes the particles' extent, min(x - R) to max(x + R).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

from .coordfile import CoordFile, ObjectKind
from .errors import Dp3dInputError, NotSupportedYet
from .fortran import format_e, read_dp3d_text
from .input_dp3d import Case
from .lammps_syntax import compute, fix, rounded
from .objects import axis_of, cylinder_holds_particles

HARTHONG_FILE = "harthong_coefficients"
HARTHONG_NAMES = ("alpha1", "beta1", "gamma1", "delta1", "alpha2")
# the slope k S of eq. (14): dp3D 3.6 and the guide as printed (2), Harthong et al. (1)
LARGE_DENS_SLOPES = {"dp3d": 2.0, "paper": 1.0}
# dp3D's f(a/R, nu) - 1 at nu = 0.2 over its value at nu = 0.34 (a/R = 0.316: 1.223 and
# 1.200, docs/references.md section 8): f - 1 scales linearly in nu through these two points
F_NU_SLOPE = (0.223 / 0.200 - 1.0) / (0.34 - 0.20)
# volumetric strain |ln(V/V_last)| between two tessellations: dp3D 3.6's (measured: its
# count of calls to voro++ on uniaxial, isostatic and cylinder compactions at several
# rates, docs/contact_laws.md); benchmarks/large_dens_refresh.py measures what it costs
REFRESH_STRAIN = 5.0e-3
# the largest local density a _voronoi_dens may hold (a cell half its sphere's volume)
MAX_LOCAL_DENSITY = 2.0
# ghost cutoff of the tessellation, in largest diameters (docs/references.md section 4)
VORONOI_GHOST_DIAMETERS = 3.0


@dataclass(frozen=True)
class LargeDensLaw:
    d1: float                           # eq. (18)
    coefficients: dict[str, float]      # alpha1 ... alpha2 of eqs. (17)-(18)
    source: str                         # where the coefficients come from (for the log)
    slope: float                        # k of the slope k S, eq. (14)


def published_harthong_coefficients(n: float) -> dict[str, float]:
    """Harthong et al. (2009) eqs. (10)-(11) for the hardening exponent n
    (docs/references.md section 3)."""
    return {"alpha1": 0.97 - 0.58 * n, "beta1": 1.75 * (1.0 + n / 2.0),
            "gamma1": 15.0 / (1.0 + 3.0 * n) - 4.0, "delta1": 8.0,
            "alpha2": 15.0 * (1.0 - n / 2.0)}


def f_nu_factor(nu1: float, nu2: float) -> float:
    """The scale of dp3D's f - 1 at the pair's mean Poisson ratio (1 at nu = 0.34)."""
    return 1.0 + F_NU_SLOPE * (0.34 - 0.5 * (nu1 + nu2))


def large_dens_law(case: Case, slope: str = "dp3d") -> LargeDensLaw | None:
    """large_dens's inputs, or None without the keyword."""
    d1 = large_dens_d1(case)
    if d1 is None:
        return None
    n = case.value("plastic parameters", "Mstrain")
    given = read_harthong(case)
    if given is None:
        source = f"Harthong et al. (2009) for n = Mstrain = {n:g}"
        coefficients = published_harthong_coefficients(n)
    else:
        source = str(Path(case.path).parent / HARTHONG_FILE)
        coefficients = given
    return LargeDensLaw(d1, coefficients, source, LARGE_DENS_SLOPES[slope])


def large_dens_d1(case: Case) -> float | None:
    """d1 of eq. (18) (large_dens=d1; the bare keyword is 1), or None without large_dens.
    dp3D 3.6 refuses any other value than 1 (measured: docs/references.md section 8)."""
    d1 = case.value("general key words", "large_dens")
    if d1 is None:
        return None
    if d1 != 1.0:
        b = case.block("general key words")
        raise Dp3dInputError(f"large_dens={d1:g}: dp3D 3.6 accepts only 'large_dens' (or "
                             "large_dens=1., the relative density d1 of eq. (18) at which the "
                             "material becomes incompressible) and refuses other values",
                             case.path, b.line if b else None)
    return d1


def read_harthong(case: Case) -> dict[str, float] | None:
    """Coefficients of eqs. (17)-(18) from CASE/harthong_coefficients, None without it."""
    path = Path(case.path).parent / HARTHONG_FILE
    needed = ", ".join(HARTHONG_NAMES)
    if not path.is_file():
        return None
    got: dict[str, float] = {}
    for n, raw in enumerate(read_dp3d_text(path).splitlines(), start=1):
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
        raise Dp3dInputError(f"missing {', '.join(missing)}: the file overrides all five "
                             f"coefficients of eqs. (17)-(18) ({needed}); remove it to use "
                             "Harthong et al.'s", str(path))
    return got


def format_voronoi_dens(densities: Sequence[float]) -> str:
    """A FILE_voronoi_dens as dp3D 3.6 writes it (and reads it: it stops on a header line):
    for each particle its number in 8 characters, two spaces, its local density in Fortran
    E with 12 digits."""
    return "".join(f"{k + 1:8d}  {format_e(float(d), 12)}\n" for k, d in enumerate(densities))


def read_initial_densities(coord: CoordFile) -> str:
    """The text of the fix's density0 file: 'n density' rows from <coord>_voronoi_dens."""
    path = Path(f"{coord.path}_voronoi_dens")
    if not path.is_file():
        raise Dp3dInputError(f"large_dens starts from each particle's local density in {path} "
                             f"(guide 2.7): make it with 'dp3d-lmp voronoi {coord.path}'",
                             coord.path)
    rows: dict[int, float] = {}
    for n, raw in enumerate(read_dp3d_text(path).splitlines(), start=1):
        if not raw.strip() or raw.lstrip().startswith("#"):
            continue
        parts = raw.split()
        try:
            k, d = int(parts[0]), float(parts[1])
        except (ValueError, IndexError):
            raise Dp3dInputError(f"expected 'n density', found '{raw.strip()}'", str(path),
                                 n) from None
        # overlaps take a local density above 1: dp3D's own _coord0004_voronoi_dens of the
        # release's large_dens run at 0.90 holds 1.0005
        if not 0.0 < d <= MAX_LOCAL_DENSITY or not 1 <= k <= coord.n_particles:
            raise Dp3dInputError(f"particle {k}, density {d}: expected n in 1..{coord.n_particles}"
                                 f" and a density in (0, {MAX_LOCAL_DENSITY:g}]", str(path), n)
        rows[k] = d
    if len(rows) != coord.n_particles:
        raise Dp3dInputError(f"{len(rows)} densities for {coord.n_particles} particles: "
                             f"remake it with 'dp3d-lmp voronoi {coord.path}'", str(path))
    return "".join(f"{k} {rows[k]:.12e}\n" for k in sorted(rows))


def check_large_dens(case: Case, d1: float | None) -> list[str]:
    """What large_dens does not combine with yet; the warnings: sig_N acts only under
    large_dens or with bonds, and dp3D 3.6 ignores it without (measured: the same tstress
    with and without sig_N(1,1)=1e9 on a plastic chain, docs/contact_laws.md)."""
    sig_n = case.pair_values("bond strength in tension", "sig_N")
    if d1 is None:
        bonds = "bonds" in case.flags("elasto_plasticity and jamming key words")
        if any(v != 0.0 for v in sig_n.values()) and not bonds:
            return [f"WARNING: {case.path}: sig_N (bond strength in tension) changes nothing "
                    "without large_dens or bonds, as in dp3D 3.6 (measured, "
                    "docs/contact_laws.md)"]
        return []
    if case.mode != "elasto_plasticity" and case.mode != "viscoplasticity":
        raise Dp3dInputError("large_dens acts in the elasto_plasticity or viscoplasticity "
                             "mode (guide 2.7, 2.19)", case.path)
    if not any(v > 0.0 for v in sig_n.values()):
        b = case.block("bond strength in tension")
        raise Dp3dInputError("large_dens makes bond-like contacts (eqs. 19-23): give them a "
                             "non-zero strength sig_N(i,j) under '# bond strength in tension "
                             "(Pa):' (dp3D 3.6 stops on such a file too)", case.path,
                             b.line if b else None)
    notes = []
    # dp3D 3.6 stops on such a file: "the emod(:)/sigy(:) ratio is too high: it should be
    # <1000" (a large_dens chain at E = 1.2e11, sigy = 1e8 Pa, measured 2026-12-25)
    young = case.material_values("elastic parameters", "E")
    sigy = case.material_values("plastic parameters", "sigy")
    high = sorted(m for m, e in young.items() if m in sigy and 0.0 < sigy[m] < 1.0e30
                  and e / sigy[m] >= 1000.0)
    if high:
        notes.append(f"WARNING: {case.path}: E/sigy >= 1000 for material(s) "
                     f"{', '.join(map(str, high))}: dp3D 3.6 refuses large_dens then (\"the "
                     "emod/sigy ratio is too high: it should be <1000\"); this input will not "
                     "run in dp3D")
    if case.mode == "viscoplasticity":
        # dp3D 3.6 asks for sig_N as above, and then its bonds change nothing (measured:
        # a chain pulled apart with sig_N 1e5 and 5e9 Pa, the same tstress)
        return notes + [f"WARNING: {case.path}: sig_N changes nothing in the viscoplasticity "
                        "mode, large_dens's bonds neither hold nor break there, as in dp3D 3.6 "
                        "(measured, docs/contact_laws.md)"]
    if case.flags("elasto_plasticity and jamming key words") not in ((), ("none",)):
        raise NotSupportedYet("not supported yet: large_dens with "
                              f"{' '.join(case.flags('elasto_plasticity and jamming key words'))}",
                              case.path)
    return notes


def extent_axes_arg(periodic: tuple[bool, ...], bounded: set[int]) -> str:
    """compute dp3d/radical_cell's 'extent' axes: those that are not periodic, or that
    objects bound, along which dp3D 3.6's voro++ container is the particles' extent, min(x - R) to
    max(x + R) (measured: with it the cells of the release's p4kpartp5 are its
    p4kpartp5_voronoi_dens to 1e-5, all 4000 of them; without it 185 of them were up to
    4e-3 off)."""
    axes = "".join("xyz"[k] for k in range(3) if not periodic[k] or k in bounded)
    return axes or "none"


def object_bounded_axes(coord: CoordFile) -> set[int]:
    """Axes the coordinate file's objects bound: between two opposite planes, across a
    cylinder that holds the particles."""
    bounded: set[int] = set()
    sides: dict[int, set[float]] = {}
    for o in coord.objects:
        ax = axis_of(o)
        if ax is None:
            continue
        axis, sign = ax
        if o.kind == ObjectKind.PLANE:
            sides.setdefault(axis, set()).add(sign)
        elif o.kind == ObjectKind.CYLINDER and cylinder_holds_particles(coord, o):
            bounded.update(a for a in range(3) if a != axis)
    bounded.update(a for a, s in sides.items() if len(s) == 2)
    return bounded


def static_cell_walls(coord: CoordFile, periodic: tuple[bool, ...]) -> str:
    """compute dp3d/radical_cell's container for the coordinate file as written: its
    objects as fixed walls (in the file's length unit) and the particles' extent."""
    words: list[str] = []
    for o in coord.objects:
        a, b, c, r = o.params
        if o.kind == ObjectKind.PLANE:
            words.append(f"plane {a:.17g} {b:.17g} {c:.17g} {r:.17g}")
        elif o.kind == ObjectKind.SPHERE:
            words.append(f"sphere {a:.17g} {b:.17g} {c:.17g} {r:.17g}")
        elif o.kind == ObjectKind.CYLINDER:
            p = o.axis_point or (0.0, 0.0, 0.0)
            side = "inside" if cylinder_holds_particles(coord, o) else "outside"
            words.append(f"cylinder {p[0]:.17g} {p[1]:.17g} {p[2]:.17g} {a:.17g} {b:.17g} "
                         f"{c:.17g} {r:.17g} {side}")
    extent = extent_axes_arg(periodic, object_bounded_axes(coord))
    return " ".join([f"extent {extent}", *words])


def local_density_commands(cutoff: float, container: str, volume: str = "dp3d_volume"
                           ) -> list[str]:
    """container: the walls of compute dp3d/radical_cell ('box AXES object FIX_ID ...');
    volume: the equal-style variable of the packing's volume."""
    return [
        "# large_dens (guide 2.7): each particle's local density, its volume over its radical",
        f"# Voronoi cell, redone each time the volume has changed by {REFRESH_STRAIN:g} (as",
        "# dp3D 3.6); its initial value from",
        "# <coordinate file>_voronoi_dens (eq. 18). The cells are bounded by the objects where",
        "# they are now (voro++'s walls, as dp3D 3.6), the box only where no object bounds;",
        "# fix dp3d/local_density owns the per-particle densities d_dp3d_rho d_dp3d_rho0",
        compute("dp3d_voronoi", "dp3d/radical_cell", ("cutoff", rounded(cutoff), container)),
        fix("dp3d_local_density", "dp3d/local_density",
            ("dp3d_voronoi", "volume", volume, "strain", rounded(REFRESH_STRAIN),
             "density0_file",
             "${dp3d_dir}/initial_density.si")),
    ]
