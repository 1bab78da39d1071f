"""The viscoplastic mode's laws (guide 2.19, eqs. 58-60) in dp3D 3.6 and dp3d-lmp, on
periodic chains of four spheres.

    python benchmarks/dp3d_viscoplastic_laws.py DP3D_DIR [--work DIR]

DP3D_DIR holds dp3D 3.6's executables (dp3D_seq), from its public release. Every case is
written here (never taken from the release): four spheres of R = 0.1 mm, affine motion, no
rotations, compressed along x at a constant rate, so that the chain stays in equilibrium
and every contact carries the same force.
- along x (box 0.8 x 0.3 x 0.3 mm): N = -sigma_xx Ly Lz, closing at |epsdot| r;
- pulled apart from 0.19 mm spacing: N in tension;
- along the box's xy diagonal: N and T from sigma_xx and sigma_yy (F_x l_x, F_y l_y), the
  contact sliding at the affine field's tangential part.
Each row prints each code's force over eqs. (58)-(59) with M = 0 (c^2 = 1.43 exp(-0.97 N),
sigma0 of Storakers's mixing with exponent 1/N) and T over eq. (60) times 2/sqrt(3) with
sigy(1), at the outputs of a run (first, middle, last), and the slope d ln N / d ln delta;
with large_dens, eqs. (58)-(59) with M = Mstrain and sigma0 2^-M times eq. (59)'s, c at M + N.
"""

from __future__ import annotations

import argparse
import math
import os
import shutil
import subprocess
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent))
sys.path.insert(0, str(HERE))

from compare_dp3d import read_table  # noqa: E402

from dp3d_lmp.translators.coordfile import (  # noqa: E402
    CoordFile,
    Particle,
    format_coord,
    in_millimetres,
)

R = 1.0e-4                 # m
SEP = "_" * 70


def c2(n: float) -> float:
    return 1.43 * math.exp(-0.97 * n)            # c^2 at n = M + N (docs/references.md 1)


def sigma0(s1: float, s2: float, n: float, m: float = 0.0) -> float:
    """Eq. (59)'s mixing, sigma0^(-1/(M+N)) = s1^(-1/(M+N)) + s2^(-1/(M+N)) (the smaller of
    the two at M + N = 0)."""
    q = m + n
    if q == 0.0:
        return min(s1, s2)
    return (s1 ** (-1.0 / q) + s2 ** (-1.0 / q)) ** (-q)


def normal_force(delta: float, closing_rate: float, rstar: float, s0: float, n: float,
                 m: float = 0.0) -> float:
    """Eqs. (58)-(59) as printed: N_v = eta delta^(1+M/2-N/2) |ddelta/dt|^N, opposing the
    motion, c at M + N (dp3D 3.6 without large_dens: M = 0)."""
    eta = (2 ** (1 - m / 2 - 1.5 * n) * 3 ** (1 - m - n) * (1 + 2 * n) * math.pi
           * c2(m + n) ** (1 + (m + n) / 2) * s0 * rstar ** (1 - m / 2 - n / 2))
    return math.copysign(eta * delta ** (1 + m / 2 - n / 2) * abs(closing_rate) ** n,
                         closing_rate)


def shear_force(delta: float, slip_speed: float, r: float, rstar: float, sigma1: float,
                n: float, mu: float, m: float = 0.0) -> float:
    """|T| of eq. (60) times 2/sqrt(3), as dp3D 3.6: mu (4 pi/3) c^2 R* delta sigma1
    (|v_t| / r)^N, c at M + N."""
    return mu * 4 * math.pi / 3 * c2(m + n) * rstar * delta * sigma1 * (slip_speed / r) ** n


def input_text(case: dict) -> str:
    mats = sorted(case["sigy"])
    pairs = [(i, j) for i in mats for j in mats if i <= j]
    every = f"{case['strain'] / 20:.4E}"
    blocks = [
        ("# coordinate file:", "chain4"),
        ("# mode key word:", "viscoplasticity"),
        ("# general key words:", "no_rotation\nlarge_dens" if case.get("large_dens")
         else "no_rotation"),
        ("# viscoplastic model:", "standard"),
        ("# friction model:", case.get("friction", "shear")),
        ("# adhesion model:", "JKR"),
        ("# simulation termination:", f"epsilon>={case['strain']:.4E}"),
        ("# writing coordinate files:", f"epsilon={every}"),
        ("# writing output files:", f"epsilon={every}"),
        ("# writing contact history files:", "none"),
        ("# periodic conditions:", "1x1y1z"),
        ("# loading conditions (Pa for stress):",
         f"epsxdot={case['rate']:.4E}\nepsydot=0.0000E+00\nepszdot=0.0000E+00"),
        ("# elastic parameters (Pa for stress):",
         # dp3D refuses large_dens at E/sigy >= 1000
         "\n".join(f"E({m})=5.0000E+10\npoisson({m})=3.4000E-01" for m in mats)),
        ("# plastic parameters (Pa for stress):",
         "\n".join(f"sigy({m})={s:.4E}" for m, s in case["sigy"].items())
         + f"\nMstrain={case.get('mstrain', 0.5):.4E}\nNvisco={case['n']:.4E}"),
        ("# friction parameters:",
         "\n".join(f"frict({i},{j})={case.get('mu', 0.0):.4E}" for i, j in pairs)),
        ("# work of adhesion parameters (J.m-2):",
         "\n".join(f"adhes({i},{j})=0.0000E+00" for i, j in pairs)),
        *((("# bond strength in tension (Pa):",
            "\n".join(f"sig_N({i},{j})=0.5000E+10" for i, j in pairs)),)
          if case.get("large_dens") else ()),
        ("# density (g.mm-3):", "\n".join(f"ro({m})=0.8706E-02" for m in mats)),
        ("# affine motion conditions:", "1x1y1z"),
        ("# control of strain-rates for quasi-static conditions:", "none"),
        ("# numerical parameters:", "safe_dt=0.1000E-01\n"
         + "\n".join(f"upscale({m})=0.1000E+01" for m in mats) + "\ndamping=0.0000E+00"),
    ]
    return "".join(f"{head}\n{body}\n{SEP}\n" for head, body in blocks)


def geometry(case: dict) -> tuple[tuple[float, ...], list[tuple[int, float, float]], float]:
    """The box (mm), the spheres (material, x, y) and the spacing d0 (mm) along the chain's
    axis projected on x."""
    mats = case.get("materials", (1, 1))
    if case["shape"] == "diagonal":
        d = math.sqrt(2) * R * 1e3 * 0.999
        side = 4 * d
        return ((-side / 2, -side / 2, -0.15, side / 2, side / 2, 0.15),
                [(mats[k % 2], -side / 2 + d * (k + 0.5), -side / 2 + d * (k + 0.5))
                 for k in range(4)], d)
    s = 0.19 if case["shape"] == "tension" else 0.2
    return ((-2 * s, -0.15, -0.15, 2 * s, 0.15, 0.15),
            [(mats[k % 2], -1.5 * s + s * k, 0.0) for k in range(4)], s)


def run_case(folder: Path, case: dict, dp3d_dir: Path | None) -> list[tuple[float, float, float]]:
    """(strain, N/law, T/law) at each output of one code (dp3D if dp3d_dir, else dp3d-lmp)."""
    box, spheres, d0 = geometry(case)
    folder.mkdir(parents=True)
    coord = CoordFile(box=box, particles=tuple(Particle(m, "cu", x, y, 0.0, R * 1e3)
                                               for m, x, y in spheres))
    (folder / "chain4").write_text(format_coord(in_millimetres(coord, "mm")))
    (folder / "input_dp3D").write_text(input_text(case))
    # large_dens reads each sphere's density: its radical Voronoi cell is a quarter of the box
    volume = (box[3] - box[0]) * (box[4] - box[1]) * (box[5] - box[2])
    rho = (4.0 / 3.0) * math.pi * (R * 1e3) ** 3 / (volume / 4)
    (folder / "chain4_voronoi_dens").write_text("".join(f"{k + 1} {rho:.6f}\n" for k in range(4)))
    if dp3d_dir is not None:
        (folder / "log").write_text("start\n")
        # large_dens calls the voro++ of dp3D's folder
        env = dict(os.environ, PATH=f"{dp3d_dir}:{os.environ.get('PATH', '')}")
        subprocess.run(f"ulimit -s unlimited; {dp3d_dir / 'dp3D_seq'} > out.txt 2>&1",
                       shell=True, cwd=folder, check=True, env=env)
        table, strain, sxx, syy, unit = read_table(folder / "tstress"), "epsx", \
            "sigxx", "sigyy", 1e6
    else:
        subprocess.run([str(Path(sys.executable).parent / "dp3d-lmp"), str(folder)],
                       check=True, capture_output=True)
        table, strain, sxx, syy, unit = read_table(folder / "output" / "tstress"), \
            "eps_xx", "sig_xx", "sig_yy", 1.0
    mats = sorted({m for m, _, _ in spheres})
    # with large_dens dp3D takes M = Mstrain, and sigma0 2^-M times eq. (59)'s
    m = case.get("mstrain", 0.5) if case.get("large_dens") else 0.0
    s0 = sigma0(case["sigy"][mats[0]], case["sigy"][mats[-1]], case["n"], m) * 2.0 ** -m
    out = []
    for k in range(1, len(table[strain])):
        eps = table[strain][k]
        lx = d0 * 1e-3 * math.exp(eps)
        if case["shape"] == "diagonal":
            ly, lz = d0 * 1e-3, 0.3e-3
            volume = 16 * lx * ly * lz
            fx = -table[sxx][k] * unit * volume / (4 * lx)
            fy = -table[syy][k] * unit * volume / (4 * ly)
            r = math.hypot(lx, ly)
            nx, ny = lx / r, ly / r
            normal, tangential = fx * nx + fy * ny, abs(-fx * ny + fy * nx)
            closing, slip = abs(case["rate"]) * lx * nx, abs(case["rate"]) * lx * ny
        else:
            r = lx
            normal = abs(table[sxx][k]) * unit * 0.3e-3 * 0.3e-3
            tangential, closing, slip = 0.0, abs(case["rate"]) * r, 0.0
        delta = 2 * R - r
        if delta <= 0.0:
            break
        law_t = shear_force(delta, slip, r, R / 2, case["sigy"][1], case["n"],
                            case.get("mu", 0.0), m)
        out.append((eps, normal / normal_force(delta, closing, R / 2, s0, case["n"], m),
                    tangential / law_t if law_t else float("nan"), delta, normal))
    return out


CASES = {
    "N=0.3, M=0.5": dict(shape="x", n=0.3, mstrain=0.5, rate=-1e-3, strain=0.1, sigy={1: 1e8}),
    "N=0.3, M=0": dict(shape="x", n=0.3, mstrain=0.0, rate=-1e-3, strain=0.1, sigy={1: 1e8}),
    "N=0.3, M=1": dict(shape="x", n=0.3, mstrain=1.0, rate=-1e-3, strain=0.1, sigy={1: 1e8}),
    "N=0": dict(shape="x", n=0.0, rate=-1e-3, strain=0.1, sigy={1: 1e8}),
    "N=0.5": dict(shape="x", n=0.5, rate=-1e-3, strain=0.1, sigy={1: 1e8}),
    "N=0.3, rate 1e-4": dict(shape="x", n=0.3, rate=-1e-4, strain=0.1, sigy={1: 1e8}),
    "materials 1, 2": dict(shape="x", n=0.3, rate=-1e-3, strain=0.1, sigy={1: 1e8, 2: 3e8},
                           materials=(1, 2)),
    "tension": dict(shape="tension", n=0.3, rate=1e-3, strain=0.045, sigy={1: 1e8}),
    "diagonal, mu 1": dict(shape="diagonal", n=0.3, rate=-1e-3, strain=0.05, sigy={1: 1e8},
                           mu=1.0),
    "diagonal, mu 0.5, N=0.5": dict(shape="diagonal", n=0.5, rate=-1e-3, strain=0.05,
                                    sigy={1: 1e8}, mu=0.5),
    "diagonal, materials 2, 3": dict(shape="diagonal", n=0.3, rate=-1e-3, strain=0.05,
                                     sigy={1: 1e9, 2: 3e8, 3: 1e8}, materials=(2, 3), mu=1.0),
    # large_dens: M = Mstrain, sigma0 2^-M times eq. (59)'s, c at M + N, no rotation
    "large_dens, M=0.5": dict(shape="x", n=0.3, mstrain=0.5, rate=-1e-3, strain=0.1,
                              sigy={1: 1e8}, large_dens=True),
    "large_dens, M=1, materials 1, 2": dict(shape="x", n=0.3, mstrain=1.0, rate=-1e-3,
                                            strain=0.1, sigy={1: 1e8, 2: 3e8},
                                            materials=(1, 2), large_dens=True),
    "large_dens, diagonal, mu 1": dict(shape="diagonal", n=0.3, rate=-1e-3, strain=0.05,
                                       sigy={1: 1e8}, mu=1.0, large_dens=True),
}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("dp3d_dir", type=Path)
    ap.add_argument("--work", type=Path, default=Path("/tmp/dp3d_viscoplastic_laws"))
    a = ap.parse_args()
    if a.work.exists():
        shutil.rmtree(a.work)
    print(f"{'case':26s} {'code':9s} {'N/law first':>11s} {'middle':>8s} {'last':>8s} "
          f"{'T/law last':>10s} {'slope':>6s}")
    for k, (name, case) in enumerate(CASES.items()):
        for code in ("dp3D", "dp3d-lmp"):
            rows = run_case(a.work / f"{k}_{code}", case, a.dp3d_dir if code == "dp3D" else None)
            first, mid, last = rows[0], rows[len(rows) // 2], rows[-1]
            slope = (math.log(last[4] / first[4]) / math.log(last[3] / first[3])
                     if case["shape"] == "x" else float("nan"))
            print(f"{name:26s} {code:9s} {first[1]:11.4f} {mid[1]:8.4f} {last[1]:8.4f} "
                  f"{last[2]:10.4f} {slope:6.3f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
