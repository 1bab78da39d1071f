"""Load a dp3D case folder (input_dp3D + coordinate file) and translate it."""

from __future__ import annotations

from pathlib import Path

from dp3d_lmp.translators.coordfile import CoordFile, read_coord
from dp3d_lmp.translators.errors import Dp3dInputError
from dp3d_lmp.translators.input_dp3d import Case, parse_input_dp3d
from dp3d_lmp.translators.lammps_input import Translation, translate


def load_case(case_dir: str | Path) -> tuple[Case, CoordFile]:
    d = Path(case_dir)
    if not d.is_dir():
        raise Dp3dInputError("case folder not found (expected a folder holding input_dp3D)",
                             str(d))
    case = parse_input_dp3d(d / "input_dp3D")
    coord_path = Path(case.coordinate_file)
    if not coord_path.is_absolute():
        coord_path = d / coord_path
    if not coord_path.is_file():
        b = case.block("coordinate file")
        raise Dp3dInputError(f"coordinate file '{case.coordinate_file}' named under "
                             f"'# coordinate file:' not found (looked for {coord_path})",
                             case.path, b.line if b else None)
    return case, read_coord(coord_path)


def translate_case(case_dir: str | Path, length_unit: str | None = None,
                   plastic_options: dict[str, str] | None = None) -> Translation:
    case, coord = load_case(case_dir)
    return translate(case, coord, case_dir, length_unit, plastic_options)
