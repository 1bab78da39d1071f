"""The sintering mode's laws (guide 2.16-2.17, eqs. 43-47) in dp3D 3.6 and dp3d-lmp, on
periodic chains of four spheres.

    python benchmarks/dp3d_sintering_laws.py [DP3D_DIR] [--work DIR]

DP3D_DIR holds dp3D 3.6's executables (dp3D_seq), from its public release; without it only
dp3d-lmp runs. Every case is written here (never taken from the release): four spheres
(R = 0.01 mm, or 0.01 and 0.006 mm alternating) along x in a periodic box 0.03 mm across,
each contact overlapped by 2e-4 mm, under dp3D's free-sintering targets sigxx= sigyy=
sigzz= 0 (its small pressure 4e-3 gamma_s / R), at 1100 degC (or a ramp), no rotations.
Every contact then carries the same force N = -sigma_xx L_y L_z and closes at the same rate,
so that the chain shrinks as one neck of the law does:

    d(delta)/dt = 8 Delta_b (F_s + N) / (pi a^4),  a^2 = 2 c^2 R* delta_0 + 4 R* (delta - delta_0),

F_s of eq. (43) or (44) with R = 2 R*, Delta_b of eqs. (46)-(47) with R = 8.314 J/(mol K)
and T = T(degC) + 273. Prints, for each code, the chain's strain eps_x over that of the law
(integrated with the code's own N) at the first, middle and last outputs; for dp3D, whose
first row is at rest, also its first stress over F_s / (L_y L_z).
"""

from __future__ import annotations

import argparse
import math
import shutil
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent))
sys.path.insert(0, str(HERE))

from compare_dp3d import read_table  # noqa: E402
from dp3d_bond_laws import run_code  # noqa: E402

from dp3d_lmp.translators.coordfile import (  # noqa: E402
    CoordFile,
    Particle,
    format_coord,
    in_millimetres,
)

SEP = "_" * 70
GAS_CONSTANT, KELVIN_OFFSET, BOLTZMANN = 8.314, 273.0, 1.380649e-23    # dp3D 3.6's
THICKNESS = 0.03          # mm, the box across the chain
OVERLAP = 2.0e-4          # mm
# the release's sinter_velocity material (guide 2.16)
MATERIAL = dict(gamma=1.72, d0b=0.512e-14, qb=105.0, chi=146.0, omega=1.18e-29, alpha=4.5)


# ---------------------------------------------------------------- the law, as dp3D runs it
def delta_b(temperature_c: float, d0b: float, qb_kj: float, omega: float) -> float:
    """Delta_b of eqs. (46)-(47), m^5 / (J s), with dp3D 3.6's constants."""
    t = temperature_c + KELVIN_OFFSET
    return omega * d0b * math.exp(-qb_kj * 1e3 / (GAS_CONSTANT * t)) / (BOLTZMANN * t)


def driving_force(model: str, rstar: float, a: float, gamma: float, chi: float,
                  alpha: float) -> float:
    """F_s (N) of eq. (43) (Parhami_Mc_Meeking) or (44) (Bouvard_Pan), R = 2 R*, 0 from
    a_eq = 2 R* sin(chi / 2) (eq. 49)."""
    r, half = 2.0 * rstar, math.radians(chi) / 2.0
    if a >= r * math.sin(half):
        return 0.0
    if model == "Bouvard_Pan":
        return 0.25 * alpha * math.pi * r * gamma
    return math.pi * gamma * (4.0 * r * (1.0 - math.cos(half)) + a * math.sin(half))


def neck_radius(rstar: float, delta: float, delta_first: float, mstrain: float = 0.0) -> float:
    """a (m): 2 c^2 R* delta when first seen (eq. 8's c^2 = 1.43 exp(-0.97 M)), then
    d(a^2) = 4 R* d(delta)."""
    c2 = 1.43 * math.exp(-0.97 * mstrain)
    return math.sqrt(max(0.0, 2.0 * c2 * rstar * delta_first + 4.0 * rstar * (delta - delta_first)))


def neck_shrinkage(case: dict, times: list[float], force: float = 0.0,
                   temperature=None, steps: int = 20000) -> list[float]:
    """The overlap (m) of one neck of the case at each of times (s), from OVERLAP at t = 0,
    under the compressive force `force` (N) and the temperature temperature(t) (degC; the
    case's, constant, without), by Runge-Kutta 4 on d(delta)/dt = 8 Delta_b (F_s + N) /
    (pi a^4)."""
    m = {**MATERIAL, **case.get("material", {})}
    radii = [r * 1e-3 for r in case.get("radii", (0.01, 0.01))]
    rstar = radii[0] * radii[1] / (radii[0] + radii[1])
    d0 = OVERLAP * 1e-3
    temp = temperature or (lambda t: case.get("temperature", 1100.0))

    def rate(t: float, delta: float) -> float:
        a = neck_radius(rstar, delta, d0, case.get("mstrain", 0.0))
        fs = driving_force(case.get("model", "Parhami_Mc_Meeking"), rstar, a, m["gamma"],
                           m["chi"], m["alpha"])
        db = delta_b(temp(t), m["d0b"], m["qb"], m["omega"])
        return 8.0 * db * (fs + force) / (math.pi * a ** 4)

    out, t, delta = [], 0.0, d0
    for target in times:
        n = max(1, int(steps * (target - t) / max(times[-1], 1e-30)))
        h = (target - t) / n
        for _ in range(n):
            k1 = rate(t, delta)
            k2 = rate(t + h / 2, delta + h * k1 / 2)
            k3 = rate(t + h / 2, delta + h * k2 / 2)
            k4 = rate(t + h, delta + h * k3)
            delta += h * (k1 + 2 * k2 + 2 * k3 + k4) / 6
            t += h
        out.append(delta)
    return out


# ---------------------------------------------------------------- the chains
def geometry(case: dict) -> tuple[tuple[float, ...], list[tuple[int, float, float]], float]:
    """The box (mm), the spheres (material, x, radius) and the centre spacing l0 (mm)."""
    radii = case.get("radii", (0.01, 0.01))
    mats = case.get("materials", (1, 1))
    spacing = radii[0] + radii[1] - OVERLAP
    side = 4 * spacing
    spheres = [(mats[k % 2], -side / 2 + spacing * (k + 0.5), radii[k % 2]) for k in range(4)]
    h = THICKNESS / 2
    return (-side / 2, -h, -h, side / 2, h, h), spheres, spacing


def input_text(case: dict) -> str:
    mats = sorted(set(case.get("materials", (1, 1))))
    pairs = [(i, j) for i in mats for j in mats if i <= j]
    m = {**MATERIAL, **case.get("material", {})}
    every = f"time={case['time'] / case.get('outputs', 10):.4E}"
    stages = case.get("stages", [(case.get("temperature", 1100.0),) * 2 + (0.0,)])
    temps = f"\n{SEP}\n".join(
        f"# temperatures (deg C) and duration (s) for stage {k + 1}:\n"
        f"# none T_init= T_final= time=\nT_init={t0!r}\nT_final={t1!r}\ntime={d!r}"
        for k, (t0, t1, d) in enumerate(stages))
    blocks = [
        ("# coordinate file:", "chain4"),
        ("# mode key word:", "sintering"),
        ("# general key words:", "no_rotation"),
        ("# sintering model:", case.get("model", "Parhami_Mc_Meeking")),
        ("# friction model:", "Coulomb"),
        ("# adhesion model:", "JKR"),
        ("# simulation termination:", f"time>={case['time']:.4E}"),
        ("# writing coordinate files:", every),
        ("# writing output files:", every),
        ("# writing contact history files:", "none"),
        ("# periodic conditions:", "1x1y1z"),
        ("# loading conditions (Pa for stress):", "sigxx=0.0\nsigyy=0.0\nsigzz=0.0"),
        # dp3D 3.6 reads a stage's values after its comment line: the header holds both
        (temps.split("\n", 1)[0], temps.split("\n", 1)[1]),
        ("# elastic parameters (Pa for stress):",
         "\n".join(f"E({k})=0.1000E+12\npoisson({k})=0.2200E+00" for k in mats)),
        ("# plastic parameters (Pa for stress):",
         "\n".join(f"sigy({k})=0.1000E+10" for k in mats)
         + f"\nMstrain={case.get('mstrain', 0.0):.4E}\nNvisco=0.0000E+00"),
        ("# friction parameters:", "\n".join(f"frict({i},{j})=0.0000E+00" for i, j in pairs)),
        ("# work of adhesion parameters (J.m-2):",
         "\n".join(f"adhes({i},{j})=0." for i, j in pairs)),
        ("# sintering material(s):", "\n".join(str(k) for k in mats)),
        ("# surface energy parameters for sintering (J.m-2):",
         "\n".join(f"gamma_s({i},{j})={m['gamma']!r}" for i, j in pairs)),
        ("# diffusion parameter (m3.s-1), activation energy (KJ/mol):",
         "\n".join(f"DeltabD0b({i},{j})={m['d0b']!r}\nQb({i},{j})={m['qb']!r}"
                   for i, j in pairs)),
        ("# dihedral angle (deg):", "\n".join(f"chi({i},{j})={m['chi']!r}" for i, j in pairs)),
        ("# atom vol(m3):", "\n".join(f"omega({k})={m['omega']!r}" for k in mats)),
        ("# alpha parameter for sintering:",
         "\n".join(f"alpha({i},{j})={m['alpha']!r}" for i, j in pairs)),
        ("# density (g.mm-3):", "\n".join(f"ro({k})=0.8706E-02" for k in mats)),
        ("# affine motion conditions:", "1x1y1z"),
        ("# numerical parameters:", "safe_dt=0.1000E-01\n"
         + "\n".join(f"upscale({k})=0.1000E+01" for k in mats) + "\ndamping=0.0000E+00"),
    ]
    return "".join(f"{head}\n{body}\n{SEP}\n" for head, body in blocks)


def write_chain(folder: Path, case: dict) -> Path:
    box, spheres, _ = geometry(case)
    folder.mkdir(parents=True)
    coord = CoordFile(box=box, particles=tuple(Particle(m, "cu", x, 0.0, 0.0, r)
                                               for m, x, r in spheres))
    (folder / "chain4").write_text(format_coord(in_millimetres(coord, "mm")))
    (folder / "input_dp3D").write_text(input_text(case))
    return folder


def run_case(folder: Path, case: dict, dp3d_dir: Path | None) -> dict:
    """The chain's table of one code: times (s), strains eps_x, sigma_xx (Pa, tension
    positive), the temperatures (degC)."""
    write_chain(folder, case)
    table = read_table(run_code(folder, dp3d_dir) / "tstress")
    return {"time": table["time(s)"], "eps": table["epsx"],
            "sigma": [s * 1e6 for s in table["sigxx"]], "temp": table["Temp(C)"]}


def law_ratios(case: dict, rows: dict, skip_first: bool) -> list[float]:
    """Each output's eps_x over the law's, integrated with the code's mean force N."""
    box, _, spacing = geometry(case)
    area = (THICKNESS * 1e-3) ** 2
    k0 = 1 if skip_first else 0
    times = rows["time"][max(k0, 1):]
    force = -sum(rows["sigma"][max(k0, 1):]) / len(times) * area     # compressive > 0
    stages = case.get("stages")

    def temperature(t: float) -> float:
        start = 0.0
        for t0, t1, d in stages:
            if d == 0.0 or t < start + d:
                return t0 if d == 0.0 else t0 + (t1 - t0) * (t - start) / d
            start += d
        return stages[-1][1]

    deltas = neck_shrinkage(case, times, force, temperature if stages else None)
    l0 = spacing * 1e-3
    law = [math.log((l0 + OVERLAP * 1e-3 - d) / l0) for d in deltas]
    return [e / w for e, w in zip(rows["eps"][max(k0, 1):], law, strict=True)]


CASES = {
    "Parhami_Mc_Meeking": dict(time=10.0),
    "Bouvard_Pan": dict(time=10.0, model="Bouvard_Pan"),
    "radii 0.01, 0.006": dict(time=10.0, radii=(0.01, 0.006), materials=(1, 2)),
    "Bouvard_Pan, radii 0.01, 0.006": dict(time=10.0, model="Bouvard_Pan",
                                           radii=(0.01, 0.006), materials=(1, 2)),
    "Mstrain 0.5": dict(time=2.0, mstrain=0.5),
    # the gas constant and the Kelvin offset: Q_b x 10, D_0b raised to keep Delta_b at 1100 C
    "Q_b x 10": dict(time=10.0, model="Bouvard_Pan",
                     material=dict(qb=1050.0, d0b=0.512e-14 * math.exp(
                         945e3 / (GAS_CONSTANT * (1100.0 + KELVIN_OFFSET))))),
    "ramp 1000-1100 C, then 1100-900 C": dict(time=15.0, model="Bouvard_Pan", outputs=15,
                                             stages=[(1000.0, 1100.0, 5.0),
                                                     (1100.0, 900.0, 5.0)]),
}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("dp3d_dir", type=Path, nargs="?")
    ap.add_argument("--work", type=Path, default=Path("/tmp/dp3d_sintering_laws"))
    a = ap.parse_args()
    if a.work.exists():
        shutil.rmtree(a.work)
    print(f"{'case':36s} {'code':9s} {'F_s, rest':>9s} {'eps/law first':>13s} {'middle':>8s} "
          f"{'last':>8s}")
    codes = ("dp3D", "dp3d-lmp") if a.dp3d_dir else ("dp3d-lmp",)
    for k, (name, case) in enumerate(CASES.items()):
        for code in codes:
            rows = run_case(a.work / f"{k}_{code}", case, a.dp3d_dir if code == "dp3D" else None)
            rest = "-"
            if code == "dp3D":     # its first row: at rest, N = -F_s
                radii = [r * 1e-3 for r in case.get("radii", (0.01, 0.01))]
                rstar = radii[0] * radii[1] / sum(radii)
                a0 = neck_radius(rstar, OVERLAP * 1e-3, OVERLAP * 1e-3, case.get("mstrain", 0))
                m = {**MATERIAL, **case.get("material", {})}
                fs = driving_force(case.get("model", "Parhami_Mc_Meeking"), rstar, a0,
                                   m["gamma"], m["chi"], m["alpha"])
                rest = f"{rows['sigma'][0] * (THICKNESS * 1e-3) ** 2 / fs:.4f}"
            r = law_ratios(case, rows, code == "dp3D")
            print(f"{name:36s} {code:9s} {rest:>9s} {r[0]:13.4f} {r[len(r) // 2]:8.4f} "
                  f"{r[-1]:8.4f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
