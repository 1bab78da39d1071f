"""Stiffness bonds restarted across the two codes: a dp3D 3.6 run restarted in dp3d-lmp from
dp3D's last _coordNNNN and _NNNN_histc, and a dp3d-lmp run restarted in dp3D from ours.

    python benchmarks/restart_bonds.py DP3D_DIR [--work DIR]

Two chains of benchmarks/dp3d_bond_laws.py (three bonds and a touching unbonded contact:
along the xy diagonal, whose contacts keep a tangential displacement, and along x with
materials 1 and 2) are compressed to 1e-3 of strain at fixed_dt = 5e-4 s with their contact
history written at the end, then restarted in the other code from those files (guide 2.5)
for 1e-4 more.
Prints, for each way, the last sigma_xx and sigma_yy of the first run, the first of the
restart, their ratios, and the bonds held and broken in each (cstatus C17, C19).
"""

from __future__ import annotations

import argparse
import shutil
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

import dp3d_bond_laws as chains  # noqa: E402
from compare_dp3d import read_table  # noqa: E402


def input_text(case: dict, coordinate_file: str, strain: float) -> str:
    text = chains.input_text(dict(case, strain=strain))
    text = text.replace("# writing contact history files:\nnone",
                        "# writing contact history files:\nend")
    return text.replace("# coordinate file:\nchain4", f"# coordinate file:\n{coordinate_file}")


def run(code: str, folder: Path, dp3d_dir: Path) -> Path:
    return chains.run_code(folder, dp3d_dir if code == "dp3D" else None)


def last_files(out: Path) -> tuple[Path, Path]:
    coord = sorted(out.glob("_coord[0-9][0-9][0-9][0-9]"))[-1]
    return coord, out / f"_{coord.name[6:]}_histc"


def state(out: Path, row: int) -> tuple[float, float, int, int]:
    t, c = read_table(out / "tstress"), read_table(out / "cstatus")
    return t["sigxx"][row], t["sigyy"][row], int(c["bonded"][row]), int(c["broken_bond"][row])


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("dp3d_dir", type=Path)
    ap.add_argument("--work", type=Path, default=Path("/tmp/restart_bonds"))
    a = ap.parse_args()
    if a.work.exists():
        shutil.rmtree(a.work)
    print(f"{'case':28s} {'way':18s} {'sxx end':>11s} {'sxx restart':>11s} {'ratio':>8s} "
          f"{'syy ratio':>9s} {'bonds end, restart':>19s}")
    # (a packing whose bonds have all broken does not restart in dp3D 3.6: "Stiffness model
    # and ... felast_mean=0. are not compatible", as in dp3d-lmp)
    for name in ("diagonal", "x, materials 1 2"):
        case = dict(chains.CASES[name], fixed_dt=5e-4)
        for first_code, second_code in (("dp3D", "dp3d-lmp"), ("dp3d-lmp", "dp3D")):
            folder = a.work / name.replace(" ", "_").replace(",", "") / first_code
            folder.mkdir(parents=True)
            box, spheres = chains.geometry(case)
            coord = chains.CoordFile(box=box, particles=tuple(
                chains.Particle(m, "cu", x, y, 0.0, chains.R) for m, x, y in spheres),
                bonds=((1, 2), (2, 3), (3, 4)), bond_type="geom")
            (folder / "chain4").write_text(chains.format_coord(chains.in_millimetres(coord,
                                                                                   "mm")))
            (folder / "input_dp3D").write_text(input_text(case, "chain4", -1e-3))
            out = run(first_code, folder, a.dp3d_dir)
            coord_file, histc = last_files(out)
            again = folder.parent / f"{first_code}_to_{second_code}"
            again.mkdir()
            shutil.copy(coord_file, again / "restart")
            shutil.copy(histc, again / "restart_histc")
            (again / "input_dp3D").write_text(input_text(case, "restart", -1e-4))
            out2 = run(second_code, again, a.dp3d_dir)
            end, start = state(out, -1), state(out2, 0)
            syy = start[1] / end[1] if end[1] else float("nan")
            print(f"{name:28s} {first_code + ' -> ' + second_code:18s} {end[0]:11.4e} "
                  f"{start[0]:11.4e} {start[0] / end[0]:8.5f} {syy:9.5f} "
                  f"{f'{end[2]}+{end[3]}, {start[2]}+{start[3]}':>19s}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
