"""dp3D 3.6's particle masses, measured from its own motion.

    python benchmarks/dp3d_masses.py DP3D_DIR [--work DIR]

DP3D_DIR holds dp3D 3.6's dp3D_seq (its public release). The cases are written here, never
taken from the release: a periodic chain of four equal spheres along x (R = 0.1 mm, E = 120
GPa, nu = 0.34, elastic), every contact overlapping by 0.02 R, the third sphere moved by 0.002
R along x, all at rest, in the elasto_plasticity mode with the box at rest and sigma_y far
above the contacts' stresses (dp3d-lmp runs the same case). Over the first ten steps that
sphere starts from rest under the net force of its two Hertz contacts, F = N(d34) - N(d23)
(N = 4/3 E* sqrt(R*) d^3/2, E* = E/(2(1 - nu^2)): dp3D's Hertz, docs/dp3d_laws_side_by_side.md),
so its displacement is F t^2/(2m): its _coord files give the mass dp3D moves it with. One
parameter is changed at a time (radii, E, density, upscale(1), the time step, the mean radius
through a far, free extra sphere) and the table prints that mass against the real mass
times the log's ups(1), and against the law this measures (docs/numerics.md):

    m = V rho_eff,   rho_eff = K max(p, 0.7 MPa) / L0^2,   L0 = the mean radius,

K fitted on the first case. Each case takes well under a second of dp3D.
"""

from __future__ import annotations

import argparse
import math
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
R_MM, L_MM, NU = 0.1, 0.792, 0.34
SHIFT_MM = 2.0e-4                    # the third sphere's offset
STEPS_BETWEEN_FILES = 10
SEP = "_" * 70

# name -> what changes from the base case
CASES: dict[str, dict] = {
    "base": {},
    "radii x10": {"scale": 10.0},
    "radii x0.1": {"scale": 0.1},
    "E x2": {"young": 240.0e9},
    "density x2": {"density": 1.7412e-2},
    "upscale(1)=2": {"upscale": 2.0},
    "time step x2": {"dt": 0.02},
    "box x3 across (p < 0.7 MPa)": {"across": 0.5},
    "and a free sphere R/5 (mean radius 0.84 R)": {"across": 0.5, "extra": 0.02},
}


def write_case(folder: Path, scale: float = 1.0, young: float = 120.0e9,
               density: float = 8.706e-3, upscale: float = 1.0, dt: float = 0.01,
               across: float = 0.15, extra: float = 0.0) -> None:
    sys.path.insert(0, str(ROOT))
    from dp3d_lmp.translators.coordfile import CoordFile, Particle, format_coord, in_millimetres

    length, radius = L_MM * scale, R_MM * scale
    xs = (-3 * length / 8, -length / 8, length / 8 + SHIFT_MM * scale, 3 * length / 8)
    parts = tuple(Particle(1, "cu", x, 0.0, 0.0, radius) for x in xs)
    if extra:
        parts += (Particle(1, "cu", 0.0, 0.8 * across * scale, 0.8 * across * scale, extra),)
    half = across * scale
    coord = CoordFile(box=(-length / 2, -half, -half, length / 2, half, half), particles=parts)
    folder.mkdir(parents=True)
    (folder / "chain4").write_text(format_coord(in_millimetres(coord, "mm")))
    blocks = [
        ("# coordinate file:", "chain4"),
        ("# mode key word:", "elasto_plasticity"),
        ("# general key words:", "no_rotation"),
        ("# elasto_plasticiy and jamming key words:", "none"),
        ("# friction model:", "Hertz_Mindlin"),
        ("# adhesion model:", "JKR"),
        ("# simulation termination:", f"timestep>={4 * STEPS_BETWEEN_FILES}"),
        ("# writing coordinate files:", f"timestep={STEPS_BETWEEN_FILES}"),
        ("# writing output files:", f"timestep={STEPS_BETWEEN_FILES}"),
        ("# writing contact history files:", "none"),
        ("# periodic conditions:", "1x1y1z"),
        ("# loading conditions (Pa for stress):",
         "epsxdot=0.\nepsydot=0.\nepszdot=0."),
        ("# elastic parameters (Pa for stress):", f"E(1)={young:.4E}\npoisson(1)={NU}"),
        ("# plastic parameters (Pa for stress):", "sigy(1)=100.E+09\nMstrain=0.\nNvisco=0."),
        ("# friction parameters:", "frict(1,1)=0."),
        ("# work of adhesion parameters (J.m-2):", "adhes(1,1)=0."),
        ("# density (g.mm-3):", f"ro(1)={density:.4E}"),
        ("# affine motion conditions:", "1x1y1z"),
        ("# control of strain-rates for quasi-static conditions:", "none"),
        ("# numerical parameters:",
         f"fixed_dt={dt:.4E}\nupscale(1)={upscale:.4E}\ndamping=0."),
    ]
    (folder / "input_dp3D").write_text("".join(f"{h}\n{b}\n{SEP}\n" for h, b in blocks))


def hertz_force(young: float, r_star: float, overlap: float) -> float:
    """dp3D's Hertz force (N), E* = E/(2(1 - nu^2)) for equal spheres, SI units."""
    e_star = young / (2.0 * (1.0 - NU ** 2))
    return 4.0 / 3.0 * e_star * math.sqrt(r_star) * max(overlap, 0.0) ** 1.5


def measure(folder: Path, young: float, density: float, dt: float) -> dict[str, float]:
    """The third sphere's mass from its first STEPS_BETWEEN_FILES steps; the log's ups(1)
    and pressure; the mean radius."""
    sys.path.insert(0, str(ROOT))
    from dp3d_lmp.translators.coordfile import read_coord

    files = sorted(p for p in folder.glob("_coord*") if p.name[6:].isdigit())
    first, second = read_coord(files[0]), read_coord(files[1])
    chain = [p for p in first.particles if abs(p.y) < 1e-12]
    radius = chain[0].radius * 1e-3
    x = [p.x * 1e-3 for p in chain]
    d23, d34 = 2 * radius - (x[2] - x[1]), 2 * radius - (x[3] - x[2])
    force = hertz_force(young, radius / 2, d34) - hertz_force(young, radius / 2, d23)
    moved = abs(second.particles[2].x - first.particles[2].x) * 1e-3
    t = STEPS_BETWEEN_FILES * dt
    mass = force * t ** 2 / (2.0 * moved)
    log = (folder / "log").read_text()
    ups = float(re.search(r"ups\(1\)\s+(\S+)", log).group(1))
    pressure = float(re.search(r"pressure\s+(\S+) MPa", log).group(1)) * 1e6
    mean_radius = sum(p.radius for p in first.particles) / len(first.particles) * 1e-3
    real = density * 1e6 * 4.0 / 3.0 * math.pi * radius ** 3
    return {"mass": mass, "real": real, "ups": ups, "p": pressure, "L0": mean_radius,
            "V": 4.0 / 3.0 * math.pi * radius ** 3}


P_FLOOR = 0.7e6    # Pa: below it dp3D's masses stay at their value there (docs/numerics.md)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("dp3d_dir", type=Path)
    ap.add_argument("--work", type=Path, default=Path("/tmp/dp3d_masses"))
    a = ap.parse_args()
    if a.work.exists():
        shutil.rmtree(a.work)
    env = dict(os.environ, PATH=f"{a.dp3d_dir}:{os.environ.get('PATH', '')}")
    rows = []
    for k, (name, change) in enumerate(CASES.items()):
        folder = a.work / f"case{k}"
        write_case(folder, **change)
        (folder / "log").write_text("start\n")
        subprocess.run(f"ulimit -s unlimited; {a.dp3d_dir / 'dp3D_seq'} > out.txt 2>&1",
                       shell=True, cwd=folder, check=True, env=env)
        m = measure(folder, change.get("young", 120.0e9), change.get("density", 8.706e-3),
                    change.get("dt", 0.01))
        rows.append((name, m))
    base = rows[0][1]
    k_fit = base["mass"] / base["V"] * base["L0"] ** 2 / (
        max(base["p"], P_FLOOR) * CASES["base"].get("upscale", 1.0))
    print(f"K = {k_fit:.4g} s^2 (from the base case)")
    print(f"{'case':44s} {'p (MPa)':>8s} {'ups(1)':>9s} {'m (kg)':>10s} "
          f"{'m/(m_real ups)':>14s} {'m/law':>7s}")
    for name, m in rows:
        law = m["V"] * k_fit * max(m["p"], P_FLOOR) / m["L0"] ** 2 * \
            CASES[name].get("upscale", 1.0)
        print(f"{name:44s} {m['p'] / 1e6:8.3f} {m['ups']:9.3g} {m['mass']:10.4g} "
              f"{m['mass'] / (m['real'] * m['ups']):14.4g} {m['mass'] / law:7.4f}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
