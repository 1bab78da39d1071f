"""The output folder of a run: never a place that holds the case's inputs, and --overwrite
removes only the files an earlier run wrote there (recognised by their dp3D names)."""

from __future__ import annotations

import re
import shutil
from pathlib import Path

from dp3d_lmp.translators.errors import Dp3dInputError

# what a run writes into its output folder (docs/outputs.md)
RUN_FILES = ("log", "tstress", "zave", "cstatus", "object", "warnings", "dp3d_request")
RUN_PATTERNS = (re.compile(r"_coord\d{4}"), re.compile(r"_\d{4}_histc"),
                re.compile(r"_tag\d{6,7}_\d{6,7}"), re.compile(r"_spy\d{6,7}"))
RUN_FOLDERS = ("lammps",)
# files beside the coordinate file that a case reads (guide 4-5, docs/outputs.md)
COORD_COMPANIONS = ("_histc", "_voronoi_dens", "_ref")


def case_inputs(case_dir: Path, coordinate_file: str | None) -> list[Path]:
    """The existing files the case reads: input_dp3D, the coordinate file and the files
    named after it, harthong_coefficients."""
    out = [case_dir / "input_dp3D", case_dir / "harthong_coefficients"]
    if coordinate_file:
        coord = case_dir / coordinate_file
        out += [coord] + [Path(f"{coord}{s}") for s in COORD_COMPANIONS]
    return [p.resolve() for p in out if p.exists()]


def is_run_output(p: Path) -> bool:
    if p.is_dir():
        return p.name in RUN_FOLDERS
    return p.name in RUN_FILES or any(r.fullmatch(p.name) for r in RUN_PATTERNS)


def check_output_folder(out: Path, inputs: list[Path]) -> None:
    """Refuse an output folder that holds one of the case's inputs: a run writes _coordNNNN,
    log, ... there, and --overwrite clears them."""
    out = out.resolve()
    inside = [p for p in inputs if p.parent == out or out in p.parents]
    if inside:
        names = ", ".join(p.name for p in inside)
        raise Dp3dInputError(f"the output folder {out} holds the case's inputs ({names}): a "
                             "run writes its files there; give --out a folder of its own",
                             str(out))


def clear_earlier_run(out: Path) -> list[str]:
    """Remove what an earlier run wrote into OUT (by name) and nothing else; the names."""
    removed = []
    for p in sorted(out.iterdir()):
        if not is_run_output(p):
            continue
        if p.is_dir():
            shutil.rmtree(p)
            removed.append(p.name + "/")
        else:
            p.unlink()
            removed.append(p.name)
    return removed
