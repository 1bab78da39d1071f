"""A contact law side by side with dp3D on a periodic chain of four equal spheres.

    python benchmarks/compare_dp3d_chain.py DP3D_DIR [--law large_dens|plastic]
        [--strain 0.1] [--mstrain 0.] [--young 120e9] [--work DIR] [--png FILE]

DP3D_DIR holds dp3D 3.6's executables (dp3D_seq), from its public release. The case is
written here (never taken from the release): four spheres of R = 0.1 mm along x, touching,
in a periodic box 0.8 x 0.3 x 0.3 mm, compressed along x at a constant strain rate with
affine motion, so that the chain stays in equilibrium and every contact carries the same
normal force N = -sigma_xx Ly Lz (Love's stress of the four contacts: the method of
docs/dp3d_laws_side_by_side.md). Each code's overlap comes from its own box: delta = 2R - Lx/4,
Lx from the box line of its _coordNNNN files, written with tstress on the same schedule.
Prints N(delta/R) of both codes on dp3D's outputs, their ratio, and its RMS and largest
deviation from 1. A low --young makes large_dens's cap K = 2 E* f a act.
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
R_MM, LX, LYZ = 0.1, 0.8, 0.3          # mm
NU, SIGY = 0.34, 100.0e6                # Pa

SEP = "_" * 70


def input_text(law: str, strain: float, mstrain: float, young: float) -> str:
    general = "large_dens\nno_rotation" if law == "large_dens" else "no_rotation"
    out_every = f"{strain / 50:.4E}"
    blocks = [
        ("# coordinate file:", "chain4"),
        ("# mode key word:", "elasto_plasticity"),
        ("# general key words:", general),
        ("# elasto_plasticiy and jamming key words:", "none"),
        ("# friction model:", "Hertz_Mindlin"),
        ("# adhesion model:", "JKR"),
        ("# simulation termination:", f"epsilon>={strain:.4E}"),
        ("# writing coordinate files:", f"epsilon={out_every}"),
        ("# writing output files:", f"epsilon={out_every}"),
        ("# writing contact history files:", "none"),
        ("# periodic conditions:", "1x1y1z"),
        ("# loading conditions (Pa for stress):",
         "epsxdot=-0.1000E-02\nepsydot=0.0000E+00\nepszdot=0.0000E+00"),
        ("# elastic parameters (Pa for stress):", f"E(1)={young:.4E}\npoisson(1)={NU:.4E}"),
        ("# plastic parameters (Pa for stress):",
         f"sigy(1)={SIGY:.4E}\nMstrain={mstrain:.4E}\nNvisco=0.0000E+00"),
        ("# friction parameters:", "frict(1,1)=0.0000E+00"),
        ("# work of adhesion parameters (J.m-2):", "adhes(1,1)=0.0000E+00"),
        ("# bond strength in tension (Pa):", "sig_N(1,1)=0.5000E+10"),
        ("# density (g.mm-3):", "ro(1)=0.8706E-02"),
        ("# affine motion conditions:", "1x1y1z"),
        ("# control of strain-rates for quasi-static conditions:", "none"),
        ("# numerical parameters:", "safe_dt=0.1000E-01\nupscale(1)=0.1000E+01\n"
                                    "damping=0.5000E-01"),
    ]
    if law != "large_dens":
        blocks = [b for b in blocks if b[0] != "# bond strength in tension (Pa):"]
    return "".join(f"{head}\n{body}\n{SEP}\n" for head, body in blocks)


def write_case(folder: Path, law: str, strain: float, mstrain: float, young: float) -> None:
    sys.path.insert(0, str(ROOT))
    from dp3d_lmp.translators.coordfile import CoordFile, Particle, format_coord, in_millimetres

    parts = tuple(Particle(1, "cu", -0.3 + 0.2 * k, 0.0, 0.0, R_MM) for k in range(4))
    c = CoordFile(box=(-LX / 2, -LYZ / 2, -LYZ / 2, LX / 2, LYZ / 2, LYZ / 2),
                  particles=parts)
    folder.mkdir(parents=True)
    (folder / "chain4").write_text(format_coord(in_millimetres(c, "mm")))
    (folder / "input_dp3D").write_text(input_text(law, strain, mstrain, young))
    # each sphere's radical Voronoi cell is a quarter of the box
    rho = (4.0 / 3.0) * math.pi * R_MM ** 3 / (LX / 4 * LYZ * LYZ)
    (folder / "chain4_voronoi_dens").write_text(
        "".join(f"{k:8d}  {rho:.12E}\n" for k in range(1, 5)))


def overlap_and_force(folder: Path, dp3d: bool) -> list[tuple[float, float]]:
    """(delta/R, N) at each _coord file, N from the tstress row of the same output (the
    row whose strain is the file's ln(Lx/Lx0): C2epsx and eps_xx are logarithmic)."""
    sys.path.insert(0, str(ROOT))
    from dp3d_lmp.translators.coordfile import read_coord

    coords = sorted(p for p in folder.glob("_coord*") if p.name[6:].isdigit())
    lines = (folder / "tstress").read_text().splitlines()
    head = lines[0].split()
    rows = [dict(zip(head, map(float, x.split()), strict=True)) for x in lines[1:]]
    strain, stress = ("C2epsx", "C11sigxx") if dp3d else ("eps_xx", "sig_xx")
    out = []
    for path in coords[1:]:
        c = read_coord(path)
        lx, ly, lz = (c.box[3 + k] - c.box[k] for k in range(3))
        eps = math.log(lx / LX)           # both codes' strains are logarithmic
        row = min(rows, key=lambda r: abs(r[strain] - eps))
        if abs(row[strain] - eps) > 1e-3 * abs(eps) + 1e-4:
            continue
        sxx = row[stress] * (1e6 if dp3d else 1.0)                                 # Pa
        out.append(((2 * R_MM - lx / 4) / R_MM, -sxx * ly * lz * 1e-6))             # N
    return out


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("dp3d_dir", type=Path)
    ap.add_argument("--law", choices=("large_dens", "plastic"), default="large_dens")
    ap.add_argument("--strain", type=float, default=0.1)
    ap.add_argument("--mstrain", type=float, default=0.0)
    ap.add_argument("--young", type=float, default=120.0e9, help="E (Pa)")
    ap.add_argument("--work", type=Path, default=Path("/tmp/compare_dp3d_chain"))
    ap.add_argument("--png", type=Path)
    a = ap.parse_args()
    if a.work.exists():
        shutil.rmtree(a.work)
    runs = {}
    for code in ("dp3D", "dp3d-lmp"):
        d = a.work / code
        write_case(d, a.law, a.strain, a.mstrain, a.young)
        if code == "dp3D":
            (d / "log").write_text("start\n")
            # dp3D calls the voro++ of its folder for large_dens's local densities
            env = dict(os.environ, PATH=f"{a.dp3d_dir}:{os.environ.get('PATH', '')}")
            subprocess.run(f"ulimit -s unlimited; {a.dp3d_dir / 'dp3D_seq'} > out.txt 2>&1",
                           shell=True, cwd=d, check=True, env=env)
        else:
            subprocess.run([str(Path(sys.executable).parent / "dp3d-lmp"), str(d)],
                           check=True, capture_output=True)
        runs[code] = overlap_and_force(d if code == "dp3D" else d / "output", code == "dp3D")
    ours = runs["dp3d-lmp"]
    print(f"{'delta/R':>10s} {'N dp3D (N)':>12s} {'N dp3d-lmp':>12s} {'ratio':>8s}")
    ratios = []
    for x, n in runs["dp3D"]:
        if n <= 0:
            continue
        if not ours[0][0] <= x <= ours[-1][0]:
            continue
        # ours interpolated at dp3D's overlap
        k = next((i for i in range(1, len(ours)) if ours[i][0] >= x), len(ours) - 1)
        (x0, n0), (x1, n1) = ours[k - 1], ours[k]
        ni = n0 + (x - x0) / (x1 - x0) * (n1 - n0) if x1 != x0 else n1
        print(f"{x:10.4f} {n:12.5e} {ni:12.5e} {ni / n:8.4f}")
        ratios.append(ni / n)
    rms = math.sqrt(sum((r - 1) ** 2 for r in ratios) / len(ratios))
    print(f"{len(ratios)} points: N dp3d-lmp / N dp3D - 1: RMS {rms:.2e}, largest "
          f"{max(abs(r - 1) for r in ratios):.2e}")
    if a.png:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        fig, ax = plt.subplots(figsize=(6, 4))
        for code, pts in runs.items():
            ax.plot([p[0] for p in pts], [p[1] for p in pts], "o-" if code == "dp3D" else "-",
                    ms=3, label=code)
        ax.set_xlabel("overlap delta/R")
        ax.set_ylabel("normal force N (N)")
        ax.set_title(f"chain of 4 spheres, {a.law}, Mstrain={a.mstrain:g}, E={a.young:.3g} Pa")
        ax.grid(alpha=0.3)
        ax.legend()
        fig.tight_layout()
        fig.savefig(a.png, dpi=120)
        print(f"wrote {a.png}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
