"""The normal stiffness of dp3D 3.6's large_bonds_full bonds (guide 2.9, eq. 25), measured
on two bonded spheres: f_N = K / (E/(1 - nu^2) a_b), K the bond's dN/du_n.

    python benchmarks/dp3d_large_bonds.py DP3D_DIR [--work DIR]

DP3D_DIR holds dp3D 3.6's executables (dp3D_seq), from its public release. Every case is
written here: two tagged spheres (radii R1 and R2) bonded at an overlap that gives the
wanted a_b/(2R*) with the 'geom' rule a_b^2 = 2 R* delta (eq. 31), large_bonds_full with
psi_bar=0, in a periodic box large enough for no other contact; the first sphere is held
and the second pulled apart along the bond at 1e-10 m/s (guide 6's imposed displacements,
'deltax=2,V'), 1e-5 mm in 100 s. dp3D's _tag file holds the bond's force and opening each
output; K is the slope of one against the other. Prints a_b/(2R*), a_b/R1, a_b/R2 and f_N
per case (E = 1 GPa).
"""

from __future__ import annotations

import argparse
import re
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent))

from dp3d_lmp.translators.coordfile import (  # noqa: E402
    CoordFile,
    Particle,
    format_coord,
    in_millimetres,
)

SEP = "_" * 70
E = 1.0e9            # Pa
PULL = 1.0e-10       # m/s
DURATION = 100.0     # s
# dp3D reads these classes' values only after one comment line (measured: without it, it
# takes the first value for a file name)
COMMENTED = ("# imposed disp.", "# elastic parameters")
RADII = ((0.1, 0.1), (0.1, 0.05), (0.1, 0.025), (0.2, 0.1))
BOND_SIZES = (0.03, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6)      # a_b / (2 R*)
POISSON = (0.1, 0.2, 0.3, 0.4)


def input_text(nu: float, bond_words: str) -> str:
    every = DURATION / 5
    blocks = [
        ("# coordinate file:", "pair"),
        ("# mode key word:", "elasto_plasticity"),
        ("# general key words:", "none"),
        ("# elasto_plasticiy and jamming key words:", "bonds"),
        ("# bond key words:", bond_words),
        ("# friction model:", "Hertz_Mindlin"),
        ("# adhesion model:", "JKR"),
        ("# simulation termination:", f"time>={DURATION:.6E}"),
        ("# writing coordinate files:", "end"),
        ("# writing output files:", f"time={every:.6E}"),
        ("# writing contact history files:", "none"),
        ("# periodic conditions:", "1x1y1z"),
        ("# loading conditions (Pa for stress):",
         "epsxdot=0.0000E+00\nepsydot=0.0000E+00\nepszdot=0.0000E+00"),
        ("# imposed disp. (i,m/s), rotation (i,0.), force (i,N/s) on part i:",
         "deltax=1,0.\ndeltay=1,0.\ndeltaz=1,0.\n"
         f"deltax=2,{PULL:.6E}\ndeltay=2,0.\ndeltaz=2,0."),
        ("# elastic parameters (Pa for stress):", f"E(1)={E:.4E}\npoisson(1)={nu:.4E}"),
        ("# plastic parameters (Pa for stress):",
         "sigy(1)=0.1000E+31\nMstrain=0.0000E+00\nNvisco=0.0000E+00"),
        ("# friction parameters:", "frict(1,1)=0.5000E+00"),
        ("# work of adhesion parameters (J.m-2):", "adhes(1,1)=0.0000E+00"),
        ("# bond strength in tension (Pa):", "sig_N(1,1)=1.0000E+30"),
        ("# bond strength in shear (Pa):", "sig_T(1,1)=1.0000E+30"),
        ("# density (g.mm-3):", "ro(1)=0.8706E-02"),
        ("# affine motion conditions:", "0x0y0z"),
        ("# control of strain-rates for quasi-static conditions:", "none"),
        ("# numerical parameters:",
         "safe_dt=0.1000E+00\nupscale(1)=0.1000E+01\ndamping=0.5000E-01"),
    ]
    return "".join(f"{head}\n" + ("# values\n" if head.startswith(COMMENTED) else "")
                   + f"{body}\n{SEP}\n" for head, body in blocks)


def read_tag(path: Path) -> dict[str, np.ndarray]:
    """A _tag file's numeric columns by name (C8forceN(N) -> forceN(N)); its text column
    (the contact status) is left out."""
    lines = [ln for ln in path.read_text(errors="replace").splitlines() if ln.strip()]
    names = [re.sub(r"^C\d+_?", "", n) for n in lines[0].split()]
    rows = [ln.split() for ln in lines[1:]]
    out = {}
    for k, n in enumerate(names):
        try:
            out[n] = np.array([float(r[k]) for r in rows])
        except ValueError:
            continue
    return out


def normal_factor(folder: Path, dp3d_dir: Path, radii: tuple[float, float], size: float,
                  nu: float, bond_words: str = "large_bonds_full\npsi_bar=0.0000E+00"
                  ) -> tuple[float, float]:
    """(a_b/(2R*) as dp3D prints it, f_N) of one pair."""
    r1, r2 = radii
    rstar = r1 * r2 / (r1 + r2)
    overlap = (size * 2 * rstar) ** 2 / (2 * rstar)        # eq. (31), mm
    d = r1 + r2 - overlap
    folder.mkdir(parents=True)
    coord = CoordFile(box=(-1.0, -1.0, -1.0, 1.0, 1.0, 1.0),
                      particles=(Particle(1, "cu", -d / 2, 0.0, 0.0, r1, tagged=True),
                                 Particle(1, "cu", d / 2, 0.0, 0.0, r2, tagged=True)),
                      bonds=((1, 2),), bond_type="geom")
    (folder / "pair").write_text(format_coord(in_millimetres(coord, "mm")))
    (folder / "input_dp3D").write_text(input_text(nu, bond_words))
    (folder / "log").write_text("start\n")
    subprocess.run(f"ulimit -s unlimited; {dp3d_dir / 'dp3D_seq'} > out.txt 2>&1", shell=True,
                   cwd=folder, check=True)
    tag = read_tag(next(folder.glob("_tag*")))
    opening = tag["h/2Rstar"] * 2 * rstar * 1e-3           # m
    stiffness = abs(np.polyfit(opening, tag["forceN(N)"], 1)[0])
    a = tag["a/2Rstar"][0] * 2 * rstar * 1e-3
    return tag["a/2Rstar"][0], stiffness / (E / (1 - nu * nu) * a)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("dp3d_dir", type=Path)
    ap.add_argument("--work", type=Path, default=Path("/tmp/dp3d_large_bonds"))
    args = ap.parse_args()
    shutil.rmtree(args.work, ignore_errors=True)
    print("| R1 (mm) | R2 (mm) | nu | a_b/(2R*) | a_b/R1 | a_b/R2 | f_N |")
    print("|---|---|---|---|---|---|---|")
    for radii in RADII:
        for nu in (POISSON if radii == RADII[0] else (0.2,)):
            for size in BOND_SIZES:
                folder = args.work / f"{radii[0]}_{radii[1]}_{nu}_{size}"
                printed, f_n = normal_factor(folder, args.dp3d_dir, radii, size, nu)
                rstar = radii[0] * radii[1] / sum(radii)
                a = printed * 2 * rstar
                print(f"| {radii[0]} | {radii[1]} | {nu} | {printed:.4f} | {a / radii[0]:.4f} | "
                      f"{a / radii[1]:.4f} | {f_n:.5f} |", flush=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
