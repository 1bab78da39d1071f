"""Hertz_Mindlin (guide eq. 4) side by side with dp3D on a lattice that shears its contacts.

    python benchmarks/compare_dp3d_mindlin.py DP3D_DIR [--mu 10] [--strain 0.01] [--work DIR]

DP3D_DIR holds dp3D 3.6's executables (dp3D_seq). The case is written here: eight spheres
(R = 0.1 mm) on a square lattice in the x-z plane, touching along the diagonals, in a
periodic box (symmetric about 0, as dp3D requires), compressed along x only with affine
motion and no rotation. Each contact's normal is at 45 degrees to x, so the compression
slides it tangentially by as much as it presses it: sigma_xx - sigma_zz measures the
tangential force T of the contacts, sigma_xx + sigma_zz their normal force. Prints both
codes' stresses, and dp3D's _histc: its delta_t, N and T against 8 G* a |delta_t|.
"""

from __future__ import annotations

import argparse
import math
import os
import shutil
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "benchmarks"))
from compare_dp3d_chain import input_text  # noqa: E402

R_MM, E, NU = 0.1, 120.0e9, 0.34


def write_case(folder: Path, mu: float, strain: float, friction: str) -> None:
    sys.path.insert(0, str(ROOT))
    from dp3d_lmp.translators.coordfile import CoordFile, Particle, format_coord, in_millimetres

    b = 2 * R_MM / math.sqrt(2) * 0.999          # the lattice step: a small overlap
    sites = [(i, k) for i in range(4) for k in range(4) if (i + k) % 2 == 0]
    parts = tuple(Particle(1, "cu", (i - 1.5) * b, 0.0, (k - 1.5) * b, R_MM) for i, k in sites)
    c = CoordFile(box=(-2 * b, -0.15, -2 * b, 2 * b, 0.15, 2 * b), particles=parts)
    folder.mkdir(parents=True)
    (folder / "lattice").write_text(format_coord(in_millimetres(c, "mm")))
    t = input_text("plastic", strain, 0.0, E)
    t = (t.replace("chain4", "lattice").replace("sigy(1)=1.0000E+08", "sigy(1)=0.1000E+34")
         .replace("frict(1,1)=0.0000E+00", f"frict(1,1)={mu:.4E}")
         .replace("Hertz_Mindlin", friction)
         .replace("# writing contact history files:\nnone",
                  "# writing contact history files:\nend"))
    (folder / "input_dp3D").write_text(t)


def last_stresses(tstress: Path, dp3d: bool) -> tuple[float, float]:
    lines = tstress.read_text().splitlines()
    head, row = lines[0].split(), [float(v) for v in lines[-1].split()]
    if dp3d:                                                             # MPa
        return row[head.index("C11sigxx")], row[head.index("C13sigzz")]
    return row[head.index("sig_xx")] * 1e-6, row[head.index("sig_zz")] * 1e-6


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("dp3d_dir", type=Path)
    ap.add_argument("--mu", type=float, default=10.0)
    ap.add_argument("--strain", type=float, default=0.01)
    ap.add_argument("--friction", default="Hertz_Mindlin")
    ap.add_argument("--work", type=Path, default=Path("/tmp/compare_dp3d_mindlin"))
    a = ap.parse_args()
    if a.work.exists():
        shutil.rmtree(a.work)
    write_case(a.work / "dp3D", a.mu, a.strain, a.friction)
    shutil.copytree(a.work / "dp3D", a.work / "dp3d-lmp")
    d = a.work / "dp3D"
    (d / "log").write_text("start\n")
    env = dict(os.environ, PATH=f"{a.dp3d_dir}:{os.environ.get('PATH', '')}")
    subprocess.run(f"ulimit -s unlimited; {a.dp3d_dir / 'dp3D_seq'} > out.txt 2>&1",
                   shell=True, cwd=d, check=True, env=env)
    subprocess.run([str(Path(sys.executable).parent / "dp3d-lmp"), str(a.work / "dp3d-lmp")],
                   check=True, capture_output=True)
    ref = last_stresses(d / "tstress", True)
    ours = last_stresses(a.work / "dp3d-lmp" / "output" / "tstress", False)
    print(f"{a.friction}, mu = {a.mu:g}, strain {a.strain:g} along x")
    print(f"{'':10s} {'sigma_xx (MPa)':>15s} {'sigma_zz (MPa)':>15s} {'xx - zz':>10s}")
    for name, (sxx, szz) in (("dp3D 3.6", ref), ("dp3d-lmp", ours)):
        print(f"{name:10s} {sxx:15.4f} {szz:15.4f} {sxx - szz:10.4f}")
    histc = next(d.glob("_*_histc")).read_text().splitlines()
    head, row = histc[1].split(), histc[2].split()

    def col(name: str) -> float:
        return float(row[head.index(name)])

    g = E / (2 * (1 + NU))
    gstar = g / (2 * (2 - NU))
    delta = col("C4_indent") * 1e-3
    radius = math.sqrt(R_MM / 2 * 1e-3 * delta)
    ut = math.sqrt(sum(col(f"C{k}_deltax_{c}") ** 2 for k, c in ((7, "x"), (8, "y"), (9, "z"))))
    t = math.sqrt(sum(col(f"C{k}_Tcon{c}") ** 2 for k, c in ((22, "x"), (23, "y"), (24, "z"))))
    print(f"dp3D _histc, contact {row[0]}-{row[1]}: delta_t {ut:.4e} mm, N "
          f"{-col('C21_Ncon') * 1e-6:.4f} N, T {t * 1e-6:.4f} N (its forces are in uN); "
          f"8 G* a |delta_t| = {8 * gstar * radius * ut * 1e-3:.4f} N")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
