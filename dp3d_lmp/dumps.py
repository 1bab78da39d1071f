"""LAMMPS dump files written by our inputs -> dp3D _coordNNNN files.

Our inputs write ``dump custom`` text with the columns ``id type element material x y z
radius``. We read that format ourselves rather than through MDAnalysis (docs/architecture.md
says why, with the measurement).
"""

from __future__ import annotations

import gzip
import json
from dataclasses import dataclass
from pathlib import Path

from dp3d_lmp.translators.coordfile import (
    CoordFile,
    Particle,
    format_coord,
    in_millimetres,
    read_coord,
)
from dp3d_lmp.translators.errors import Dp3dInputError
from dp3d_lmp.translators.units import LENGTH_SCALES


@dataclass(frozen=True)
class DumpFrame:
    timestep: int
    box: tuple[float, float, float, float, float, float]
    columns: dict[str, list[float]]


def _dump_lines(p: Path) -> list[str]:
    try:
        if p.suffix == ".gz":
            with gzip.open(p, "rt") as fh:
                return fh.read().splitlines()
        return p.read_text().splitlines()
    except (UnicodeDecodeError, OSError, EOFError) as exc:
        raise Dp3dInputError(f"not a LAMMPS text dump (plain or .gz): {exc}", str(p)) from None


# columns of names, not numbers: our dumps' 'element' (material_N, for OVITO's type names)
TEXT_COLUMNS = ("element",)
# positions a dump may hold: plain, unwrapped (image flags applied) or scaled (0..1)
_POSITIONS = (("x", "y", "z"), ("xu", "yu", "zu"), ("xs", "ys", "zs"))


def _positions(cols: dict[str, list[float]], box: tuple[float, ...]) -> None:
    """x, y, z in box units from whichever kind the dump holds, inside the box (unwrapped
    positions are wrapped back, as dp3D's coordinate files hold them)."""
    for kind in _POSITIONS:
        if all(k in cols for k in kind):
            break
    else:
        return
    for a, name in enumerate(kind):
        lo, hi = box[a], box[a + 3]
        vals = cols[name]
        if name.endswith("s"):
            vals = [lo + v * (hi - lo) for v in vals]
        elif name.endswith("u"):
            vals = [lo + (v - lo) % (hi - lo) for v in vals]
        cols["xyz"[a]] = vals


def read_dump(path: str | Path) -> list[DumpFrame]:
    p = Path(path)
    if not p.is_file():
        raise Dp3dInputError("dump file not found", str(p))
    lines = _dump_lines(p)
    frames: list[DumpFrame] = []
    i = 0
    try:
        while i < len(lines):
            # 'dump_modify units yes / time yes' put these items before the step
            while lines[i].startswith(("ITEM: UNITS", "ITEM: TIME")) and \
                    not lines[i].startswith("ITEM: TIMESTEP"):
                i += 2
            if not lines[i].startswith("ITEM: TIMESTEP"):
                raise ValueError(f"line {i + 1}: expected 'ITEM: TIMESTEP'")
            step = int(lines[i + 1])
            n = int(lines[i + 3])
            if not lines[i + 4].startswith("ITEM: BOX BOUNDS"):
                raise ValueError(f"line {i + 5}: expected 'ITEM: BOX BOUNDS'")
            bounds = [tuple(map(float, lines[i + 5 + a].split()[:2])) for a in range(3)]
            head = lines[i + 8].split()
            if head[:2] != ["ITEM:", "ATOMS"]:
                raise ValueError(f"line {i + 9}: expected 'ITEM: ATOMS'")
            names = head[2:]
            cols: dict[str, list[float]] = {k: [] for k in names if k not in TEXT_COLUMNS}
            for row in lines[i + 9:i + 9 + n]:
                for k, v in zip(names, row.split(), strict=True):
                    if k not in TEXT_COLUMNS:
                        cols[k].append(float(v))
            box = (bounds[0][0], bounds[1][0], bounds[2][0], bounds[0][1], bounds[1][1],
                   bounds[2][1])
            _positions(cols, box)
            frames.append(DumpFrame(step, box, cols))
            i += 9 + n
    except (ValueError, IndexError) as exc:
        raise Dp3dInputError(f"not a LAMMPS text dump written by dp3d-lmp: {exc}", str(p)) \
            from None
    return frames


def find_case_meta(dump: Path) -> dict:
    """The run folder's dp3d_case.json, with 'run_folder' (where it lies) added."""
    for d in (dump.parent, dump.parent.parent):
        f = d / "dp3d_case.json"
        if f.is_file():
            return {**json.loads(f.read_text()), "run_folder": str(d)}
    raise Dp3dInputError("no dp3d_case.json beside the dump or one folder up: convert dumps "
                         "from a folder written by 'dp3d-lmp translate'", str(dump))


def frame_to_coord(frame: DumpFrame, original: CoordFile, scale: float) -> CoordFile:
    need = {"id", "x", "y", "z", "radius"}
    if not need <= set(frame.columns):
        raise Dp3dInputError(f"dump lacks columns {sorted(need - set(frame.columns))}")
    ids = [int(v) for v in frame.columns["id"]]
    order = sorted(range(len(ids)), key=lambda k: ids[k])
    if len(ids) != original.n_particles:
        raise Dp3dInputError(f"dump has {len(ids)} atoms, the case has "
                             f"{original.n_particles} particles")
    parts = []
    for k in order:
        p = original.particles[ids[k] - 1]
        parts.append(Particle(p.material, p.label, frame.columns["x"][k] / scale,
                              frame.columns["y"][k] / scale, frame.columns["z"][k] / scale,
                              frame.columns["radius"][k] / scale, p.tagged, p.spied, p.marked))
    c = CoordFile(box=tuple(v / scale for v in frame.box), particles=tuple(parts),
                  objects=original.objects, bonds=original.bonds, bond_type=original.bond_type)
    # in mm, dp3D 3.6's layout (as the run's _coord files); in metres, the older one
    return in_millimetres(c, "mm") if scale == LENGTH_SCALES["mm"] else c


def dumps_to_coords(dumps: list[Path], out_dir: Path, overwrite: bool = False,
                    report=None) -> list[Path]:
    """_coordNNNN files from the dumps' frames in step order; report (if given) is told
    which step and dump each came from."""
    written: list[Path] = []
    out_dir.mkdir(parents=True, exist_ok=True)
    frames: list[tuple[DumpFrame, dict]] = []
    seen: dict[int, Path] = {}
    for d in dumps:
        meta = find_case_meta(d)
        for f in read_dump(d):
            if f.timestep in seen:     # two dumps of one step: which one is meant?
                raise Dp3dInputError(f"step {f.timestep} is also in {seen[f.timestep]}: give "
                                     "each step once", str(d))
            seen[f.timestep] = d
            frames.append((f, meta))
    frames.sort(key=lambda fm: fm[0].timestep)
    originals: dict[str, CoordFile] = {}
    for n, (frame, meta) in enumerate(frames, start=1):
        # the copy in the run folder (it travels with it), else the case's own file
        copy = meta.get("coordinate_copy")
        src = (str(Path(meta["run_folder"]) / copy) if copy
               and (Path(meta["run_folder"]) / copy).is_file() else meta["coordinate_file"])
        if src not in originals:
            originals[src] = read_coord(src)
        c = frame_to_coord(frame, originals[src], meta["length_scale_to_m"])
        target = out_dir / f"_coord{n:04d}"
        if target.exists() and not overwrite:
            raise Dp3dInputError("exists; refusing to overwrite it (use --overwrite)",
                                 str(target))
        target.write_text(format_coord(c))
        written.append(target)
        if report:
            report(f"{target.name}: step {frame.timestep} of {seen[frame.timestep].name}")
    return written
