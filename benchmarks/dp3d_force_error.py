"""tstress's C28ferror recomputed from a run's _histc files, dp3D 3.6's or dp3d-lmp's.

    python benchmarks/dp3d_force_error.py RUN_FOLDER [--particles N]

For each _NNNN_histc of RUN_FOLDER (dp3D 3.6's layout, which both codes write), the mean
over the N particles of |the sum of a particle's contact forces| over |the largest of
them| (0 without contacts), a contact's force being C21_Ncon times the normal C10-C12 plus
C22-C24_Tcon, on i, and its opposite on j (j > N: an object, counted on i only); beside
it, C28ferror of the tstress row whose density is the nearest to that of the _coordNNNN
written with it, by the density the log gives there (dp3D writes a tstress row with each
_coord; dp3d-lmp's rows fall on its own schedule, so the nearest may be a step or two
of output away). On the release's large_dens
run dp3D's own C28 is this figure to the printed digit (docs/outputs.md). On dp3d-lmp's
files the two differ by the viscous tangential damping, which our _histc leaves out.
N: the particle count of the _coord files' first line unless given.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

NORMAL = ("C10_cxold_x", "C11_cxold_y", "C12_cxold_z")
TANGENTIAL = ("C22_Tconx", "C23_Tcony", "C24_Tconz")


def histc_forces(path: Path) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """i, j and each contact's force on i (Ncon n + Tcon, uN) of one _histc."""
    lines = path.read_text(encoding="latin-1").splitlines()
    names = lines[1].split()
    rows = [line.split() for line in lines[2:] if line.strip()]
    col = {name: k for k, name in enumerate(names)}
    i = np.array([int(r[col["C1_idpt"]]) for r in rows], dtype=int)
    j = np.array([int(r[col["C2_jdpt"]]) for r in rows], dtype=int)

    def vectors(cols: tuple[str, ...]) -> np.ndarray:
        return np.array([[float(r[col[c]]) for c in cols] for r in rows]).reshape(-1, len(cols))

    force = vectors(("C21_Ncon",)) * vectors(NORMAL) + vectors(TANGENTIAL)
    return i, j, force


def force_error(i: np.ndarray, j: np.ndarray, force: np.ndarray, n: int) -> float:
    net, largest = np.zeros((n, 3)), np.zeros(n)
    size = np.linalg.norm(force, axis=1)
    pairs = j <= n
    np.add.at(net, i - 1, force)
    np.add.at(net, j[pairs] - 1, -force[pairs])
    np.maximum.at(largest, i - 1, size)
    np.maximum.at(largest, j[pairs] - 1, size[pairs])
    ratio = np.linalg.norm(net, axis=1) / np.where(largest > 0, largest, 1.0)
    return float(np.where(largest > 0, ratio, 0.0).mean())


def coord_densities(log: Path) -> dict[str, float]:
    """_coordNNNN -> the density the log gives where it was written (both codes' logs:
    'relative density=  D' then 'writing coord file  : _coordNNNN')."""
    out, density = {}, float("nan")
    for line in log.read_text(encoding="latin-1").splitlines():
        if line.startswith("relative density="):
            density = float(line.split("=")[1])
        elif "writing coord file" in line:
            out[line.split(":")[1].strip()] = density
    return out


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("run", type=Path)
    ap.add_argument("--particles", type=int)
    a = ap.parse_args()
    histcs = sorted(a.run.glob("_[0-9][0-9][0-9][0-9]_histc"))
    if not histcs:
        print(f"{a.run}: no _NNNN_histc file", file=sys.stderr)
        return 1
    n = a.particles or int(histcs[0].with_name("_coord0000").read_text(
        encoding="latin-1").split()[1])
    table = [line.split() for line in (a.run / "tstress").read_text(
        encoding="latin-1").splitlines()]
    c28 = table[0].index("C28ferror")
    rows = [(float(r[0]), int(float(r[4])), float(r[c28])) for r in table[1:] if r]
    written = coord_densities(a.run / "log")
    print("_histc | recomputed C28 | tstress's row nearest its _coord: density, step, C28")
    for h in histcs:
        value = force_error(*histc_forces(h), n)
        number = h.name[1:5]
        near = ""
        rho = written.get(f"_coord{number}")
        if rho is not None and rows:
            d, step, printed = min(rows, key=lambda r: abs(r[0] - rho))
            near = f"{d:.6f} {step} {printed:.4e}"
        print(f"{h.name} | {value:.5f} | {near}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
