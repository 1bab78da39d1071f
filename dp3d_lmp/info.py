"""dp3d-lmp info FILE: what cdp3D -info tells about a coordinate file (guide 1.7, 2.1)."""

from __future__ import annotations

import json
from pathlib import Path

from dp3d_lmp.translators.coordfile import read_coord
from dp3d_lmp.translators.errors import Dp3dInputError
from dp3d_lmp.translators.input_dp3d import parse_input_dp3d
from dp3d_lmp.translators.units import LENGTH_SCALES, resolve_length_unit

from .packing import coordination, relative_density

RUN_METADATA = Path("lammps") / "dp3d_case.json"    # beside a run's _coord files


def run_metadata(path: Path) -> dict | None:
    """The translation's record (dp3d_case.json) of the run a _coord file belongs to, or
    None for a coordinate file outside a run's output folder."""
    meta = path.parent / RUN_METADATA
    try:
        return json.loads(meta.read_text()) if meta.is_file() else None
    except (OSError, ValueError):
        return None


def periodicity(path: Path) -> tuple[tuple[bool, bool, bool], str]:
    """Coordinate files do not store periodicity: take it from the run's
    lammps/dp3d_case.json beside a _coord file, else from an input_dp3D beside the file that
    names it, else assume periodic axes."""
    flags = (run_metadata(path) or {}).get("periodic")
    if isinstance(flags, list) and len(flags) == 3:
        return (bool(flags[0]), bool(flags[1]), bool(flags[2])), \
            f"from {path.parent / RUN_METADATA}"
    inp = path.parent / "input_dp3D"
    if inp.is_file():
        try:
            case = parse_input_dp3d(inp)
        except Dp3dInputError:
            case = None
        if case is not None and Path(case.coordinate_file).name == path.name:
            return case.periodic, f"from {inp}"
    return (True, True, True), "assumed (coordinate files do not store it)"


def info_lines(path: str | Path, length_unit: str | None = None) -> list[str]:
    p = Path(path)
    c = read_coord(p)
    length_unit, _ = resolve_length_unit(c, length_unit)
    periodic, origin = periodicity(p)
    z = coordination(c, periodic)
    tagged = [k + 1 for k, q in enumerate(c.particles) if q.tagged]
    spied = [k + 1 for k, q in enumerate(c.particles) if q.spied]
    to_um = LENGTH_SCALES[length_unit] * 1e6
    flags = " ".join("T" if f else "F" for f in periodic)
    lines = [
        f"For packing {p.name}",
        f"Number of particles: {c.n_particles}",
        f"Number of objects: {len(c.objects)}",
        f"Number of bonds: {len(c.bonds)}",
        f"Relative density: {relative_density(c):.5f}",
        f"Mean particle radius (in microm): {c.computed_mean_radius() * to_um:.6f}",
        f"Periodic conditions in the 3 directions {flags} ({origin})",
        f"Mean coordination number: {z.mean():.6f}",
    ]
    if tagged:
        lines.append(f"There are {len(tagged)} tagged particles " + " ".join(map(str, tagged)))
    if spied:
        lines.append(f"There are {len(spied)} spied particles " + " ".join(map(str, spied)))
    return lines
