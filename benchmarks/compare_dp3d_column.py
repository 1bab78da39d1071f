"""Contacts with objects side by side with dp3D: a column of two spheres pressed between
two planes, or a ring of three spheres in a shrinking cylinder.

    python benchmarks/compare_dp3d_column.py DP3D_DIR [--scene column|ring] [--strain 0.3]
        [--work DIR]

DP3D_DIR holds dp3D 3.6's executables (dp3D_seq, voro++), from its public release. The case
is written here: two spheres of R = 0.1 mm on the z axis, touching each other and the two
planes (normal +z and -z, at z = +-2R, the top one '. stress_ref'), in a box periodic in x
and y (side 0.3 mm, so that a sphere does not touch its images), compressed along z at a
constant strain rate (the planes follow it), frictionless. The force through the column
is N = -sigma_zz Lx Ly; it crosses two sphere-plane contacts and one sphere-sphere contact.
--scene ring: three touching spheres around the z axis inside a cylinder along z that
touches them (radius R (1 + 2/sqrt 3)), compressed along x and y (the cylinder's radius
follows), z periodic; sigma_xx is the cylinder's radial stress.
Each case (large_dens, and the Storakers law of eq. 6) runs in dp3D_seq and in dp3d-lmp;
prints the stress of both at a few strains and their ratio.
"""

from __future__ import annotations

import argparse
import math
import os
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np

from dp3d_lmp.translators.coordfile import ObjectKind

ROOT = Path(__file__).resolve().parents[1]
R_MM, SIDE = 0.1, 0.3       # mm
SEP = "_" * 70


def input_text(large_dens: bool, strain: float, ring: bool = False) -> str:
    blocks = [
        ("# coordinate file:", "column"),
        ("# mode key word:", "elasto_plasticity"),
        ("# general key words:",
         ("large_dens\n" if large_dens else "") + "no_rotation\nstress_ref"),
        ("# elasto_plasticiy and jamming key words:", "none"),
        ("# friction model:", "Hertz_Mindlin"),
        ("# adhesion model:", "JKR"),
        ("# simulation termination:", f"epsilon>={strain:.4E}"),
        ("# writing coordinate files:", f"epsilon={strain / 20:.4E}"),
        ("# writing output files:", f"epsilon={strain / 50:.4E}"),
        ("# writing contact history files:", "none"),
        ("# periodic conditions:", "0x0y1z" if ring else "1x1y0z"),
        ("# loading conditions (Pa for stress):",
         "epsxdot=-0.1000E-02\nepsydot=-0.1000E-02\nepszdot=0.0000E+00" if ring else
         "epsxdot=0.0000E+00\nepsydot=0.0000E+00\nepszdot=-0.1000E-02"),
        ("# elastic parameters (Pa for stress):",
         "E(1)=1.2000E+11\npoisson(1)=0.3400E+00\nE(0)=2.0000E+11\npoisson(0)=0.3400E+00"),
        ("# plastic parameters (Pa for stress):",
         "sigy(1)=1.0000E+08\nsigy(0)=20.5E+33\nMstrain=0.0000E+00\nNvisco=0.0000E+00"),
        ("# friction parameters:", "frict(1,1)=0.0000E+00\nfrict(0,1)=0.0000E+00"),
        ("# work of adhesion parameters (J.m-2):", "adhes(1,1)=0.0000E+00"),
        ("# bond strength in tension (Pa):", "sig_N(1,1)=0.5000E+10\nsig_N(0,1)=0."),
        ("# density (g.mm-3):", "ro(1)=0.8706E-02\nro(0)=0.8706E-02"),
        ("# affine motion conditions:", "1x1y1z"),
        ("# control of strain-rates for quasi-static conditions:", "none"),
        ("# numerical parameters:", "safe_dt=0.1000E-01\nupscale(1)=0.1000E+01\n"
                                    "damping=0.5000E-01"),
    ]
    if not large_dens:
        blocks = [b for b in blocks if b[0] != "# bond strength in tension (Pa):"]
    return "".join(f"{head}\n{body}\n{SEP}\n" for head, body in blocks)


def write_case(folder: Path, large_dens: bool, strain: float, ring: bool) -> None:
    sys.path.insert(0, str(ROOT))
    from dp3d_lmp.translators.coordfile import (
        CoordFile,
        CoordObject,
        Particle,
        format_coord,
        in_millimetres,
    )

    if ring:
        d = 2 * R_MM / math.sqrt(3)            # the spheres' centres from the axis
        rc = d + R_MM
        c = CoordFile(box=(-rc, -rc, -SIDE / 2, rc, rc, SIDE / 2),
                      particles=tuple(Particle(1, "cu", d * math.cos(2 * math.pi * k / 3),
                                               d * math.sin(2 * math.pi * k / 3), 0.0, R_MM)
                                      for k in range(3)),
                      objects=(CoordObject(0, ObjectKind.CYLINDER, (0.0, 0.0, 1.0, rc),
                                           axis_point=(0.0, 0.0, 0.0), stress_ref=True),))
        # each cell: a third of the cylinder section (tangent-plane cut) times SIDE, about
        rho = (4.0 / 3.0) * math.pi * R_MM ** 3 / (math.pi * rc * rc * SIDE / 3)
    else:
        c = CoordFile(box=(-SIDE / 2, -SIDE / 2, -2 * R_MM, SIDE / 2, SIDE / 2, 2 * R_MM),
                      particles=(Particle(1, "cu", 0.0, 0.0, -R_MM, R_MM),
                                 Particle(1, "cu", 0.0, 0.0, R_MM, R_MM)),
                      objects=(CoordObject(0, "plane", (0.0, 0.0, 1.0, 2 * R_MM),
                                           stress_ref=True),
                               CoordObject(0, "plane", (0.0, 0.0, -1.0, 2 * R_MM))))
        # each sphere's cell: the square times the distance from its plane to the mid-plane
        rho = (4.0 / 3.0) * math.pi * R_MM ** 3 / (SIDE * SIDE * 2 * R_MM)
    folder.mkdir(parents=True)
    (folder / "column").write_text(format_coord(in_millimetres(c, "mm")))
    (folder / "input_dp3D").write_text(input_text(large_dens, strain, ring))
    (folder / "column_voronoi_dens").write_text(
        "".join(f"{k:8d}  {rho:.12E}\n" for k in range(1, len(c.particles) + 1)))


def stress_curve(tstress: Path, dp3d: bool, ring: bool) -> np.ndarray:
    lines = tstress.read_text().splitlines()
    head = lines[0].split()
    rows = [dict(zip(head, map(float, x.split()), strict=True)) for x in lines[1:] if x.strip()]
    if ring:
        eps, sig = ("C2epsx", "C11sigxx") if dp3d else ("eps_xx", "sig_xx")
    else:
        eps, sig = ("C4epsz", "C13sigzz") if dp3d else ("eps_zz", "sig_zz")
    scale = 1.0 if dp3d else 1e-6                       # MPa
    return np.array([(-r[eps], r[sig] * scale) for r in rows])


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("dp3d_dir", type=Path)
    ap.add_argument("--scene", choices=("column", "ring"), default="column")
    ap.add_argument("--strain", type=float, default=0.3)
    ap.add_argument("--work", type=Path, default=Path("/tmp/compare_dp3d_column"))
    a = ap.parse_args()
    if a.work.exists():
        shutil.rmtree(a.work)
    ring = a.scene == "ring"
    q = "xx" if ring else "zz"
    print(f"{'law':10s} {'-eps_' + q:>8s} {'sig_' + q + ' dp3D':>12s} {'dp3d-lmp':>10s} "
          f"{'ratio':>7s}")
    for law in ("large_dens", "plastic"):
        curves = {}
        for code in ("dp3D", "dp3d-lmp"):
            d = a.work / law / code
            write_case(d, law == "large_dens", a.strain, ring)
            if code == "dp3D":
                (d / "log").write_text("start\n")
                env = dict(os.environ, PATH=f"{a.dp3d_dir}:{os.environ.get('PATH', '')}")
                subprocess.run(f"ulimit -s unlimited; {a.dp3d_dir / 'dp3D_seq'} > out.txt 2>&1",
                               shell=True, cwd=d, check=True, env=env)
                curves[code] = stress_curve(d / "tstress", True, ring)
            else:
                subprocess.run([str(Path(sys.executable).parent / "dp3d-lmp"), str(d)],
                               check=True, capture_output=True)
                curves[code] = stress_curve(d / "output" / "tstress", False, ring)
        ref, ours = curves["dp3D"], curves["dp3d-lmp"]
        for e in np.linspace(0.1, 0.95, 5) * a.strain:
            x, y = np.interp(e, ref[:, 0], ref[:, 1]), np.interp(e, ours[:, 0], ours[:, 1])
            print(f"{law:10s} {e:8.4f} {x:12.3f} {y:10.3f} {y / x:7.4f}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
