"""The stiffness bond model (guide 2.12-2.14, eqs. 35, 30 and 42) in dp3D 3.6 and
dp3d-lmp, on periodic chains of four spheres.

    python benchmarks/dp3d_bond_laws.py [DP3D_DIR] [--work DIR]

DP3D_DIR holds dp3D 3.6's executables (dp3D_seq), from its public release; without it only
dp3d-lmp runs. Every case is written here (never taken from the release): four spheres of
R = 0.1 mm in the elasto_plasticity mode with 'bonds' and 'stiffness', the three inner
contacts bonded at an overlap of 0.01 mm, the fourth (across the periodic boundary) just
touching and never bonded, compressed at a constant rate with affine motion and no
rotations. Every contact then takes the same relative displacement, the affine one, and
carries the same force: eq. (35) from the overlap when bonded, the same spring from zero
overlap on the unbonded contact. (A bond across the periodic boundary is left out: dp3D 3.6
gives such a bond a second, unbonded contact of the same pair, whose spring starts from
the whole overlap, measured on the same chain bonded all round.)
- along x (box 0.77 x 0.3 x 0.3 mm): sigma_xx = -N / (L_y L_z), N = 2 K R* u;
- along the box's xy diagonal: N and T, sigma_xx and sigma_yy from both; with sig_T, or
  Rankine's eq. (42) on sig_N, the three bonds break at the same strain.
Prints, for each code, the stresses over those of the equations at the outputs of a run
(first, middle, last), and the strain at which the bonds broke (cstatus's C17bonded).
Then two bonded spheres between two planes normal to x, the planes of material 0 (K_N 1e9
or 3e9, the spheres' 1e9): each contact's N over eq. (35)'s in the last _histc, the
bond's 2 K R* u_n and the walls' 2 K R delta, K = 2 K0 K1 / (K0 + K1) (unbonded springs
from zero overlap, R* = R against a plane); and zave's a/(2R*) (1 on every contact).
Last, part_hydrostatic with only_bonds on a ring of four bonded spheres pulled along x
(write_ring): the step at which the bonds break against ring_break_strain's law.
"""

from __future__ import annotations

import argparse
import math
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent))
sys.path.insert(0, str(HERE))

from compare_dp3d import read_table  # noqa: E402

from dp3d_lmp.translators.coordfile import (  # noqa: E402
    CoordFile,
    CoordObject,
    ObjectKind,
    Particle,
    format_coord,
    in_millimetres,
)

R = 0.1                    # mm
BONDED, TOUCHING = 0.19, 0.2    # mm: the centre spacing of the bonded contacts, the fourth's
THICKNESS = 0.3            # mm: the box across the chain
SEP = "_" * 70


def geometry(case: dict) -> tuple[tuple[float, ...], list[tuple[int, float, float]]]:
    """The box (mm) and the spheres (material, x, y): three bonded spacings and one touching
    across the boundary, along x or along the xy diagonal."""
    mats = case.get("materials", (1, 1))
    diagonal = case["shape"] == "diagonal"
    s, t = (BONDED / math.sqrt(2), TOUCHING / math.sqrt(2)) if diagonal else (BONDED, TOUCHING)
    side = 3 * s + t
    spheres = [(mats[k % 2], -side / 2 + t / 2 + k * s,
                (-side / 2 + t / 2 + k * s) if diagonal else 0.0) for k in range(4)]
    across = side if diagonal else THICKNESS
    return (-side / 2, -across / 2, -THICKNESS / 2, side / 2, across / 2, THICKNESS / 2), spheres


def input_text(case: dict) -> str:
    mats = sorted(set(case.get("materials", (1, 1))))
    pairs = [(i, j) for i in mats for j in mats if i <= j]
    every = f"{abs(case['strain']) / case.get('outputs', 20):.4E}"
    kn, kt = case["kn"], case["kt"]
    blocks = [
        ("# coordinate file:", "chain4"),
        ("# mode key word:", "elasto_plasticity"),
        ("# general key words:", "no_rotation" if case.get("no_rotation", True) else "none"),
        # dp3D 3.6's own spelling of the class
        ("# elasto_plasticiy and jamming key words:", "bonds"),
        ("# bond key words:", "stiffness" + ("\nRankine" if case.get("rankine") else "")),
        ("# friction model:", "Hertz_Mindlin"),
        ("# adhesion model:", "DMT"),
        ("# simulation termination:", f"epsilon>={abs(case['strain']):.4E}"),
        ("# writing coordinate files:", f"epsilon={every}"),
        ("# writing output files:", f"epsilon={every}"),
        ("# writing contact history files:", "none"),
        ("# periodic conditions:", "1x1y1z"),
        ("# loading conditions (Pa for stress):",
         f"epsxdot={case['rate']:.4E}\nepsydot=0.0000E+00\nepszdot=0.0000E+00"),
        ("# bond stiffnesses (tension and shear) (Pa):",
         "\n".join(f"K_N({m})={kn[m]:.4E}\nK_T({m})={kt[m]:.4E}" for m in mats)),
        ("# plastic parameters (Pa for stress):",
         "\n".join(f"sigy({m})=0.1000E+31" for m in mats) + "\nMstrain=0.0000E+00"),
        ("# friction parameters:", "\n".join(f"frict({i},{j})=1.0000E+00" for i, j in pairs)),
        ("# work of adhesion parameters (J.m-2):",
         "\n".join(f"adhes({i},{j})=0.0000E+00" for i, j in pairs)),
        ("# bond strength in tension (Pa):",
         "\n".join(f"sig_N({i},{j})={case.get('sig_n', 1e30):.4E}" for i, j in pairs)),
        ("# bond strength in shear (Pa):",
         "\n".join(f"sig_T({i},{j})={case.get('sig_t', 1e30):.4E}" for i, j in pairs)),
        ("# density (g.mm-3):", "\n".join(f"ro({m})=0.8706E-02" for m in mats)),
        ("# affine motion conditions:", "1x1y1z"),
        ("# control of strain-rates for quasi-static conditions:", "none"),
        ("# numerical parameters:", "safe_dt=0.1000E+00\n"
         + (f"fixed_dt={case['fixed_dt']:.4E}\n" if "fixed_dt" in case else "")
         + "\n".join(f"upscale({m})=0.1000E+01" for m in mats) + "\ndamping=0.0000E+00"),
    ]
    return "".join(f"{head}\n{body}\n{SEP}\n" for head, body in blocks)


def law_stresses(case: dict, strain: float, broken: bool = False) -> tuple[float, float]:
    """sigma_xx, sigma_yy (Pa, tension positive) of eq. (35) at the log strain `strain`:
    every contact displaced by the affine field, N = 2 K_N R* u_n and T = 2 K_T R* u_t, u
    from the start (from the break for T, on broken bonds: all but the unbonded contact)."""
    box, spheres = geometry(case)
    mats = case.get("materials", (1, 1))
    kn = 2 * case["kn"][mats[0]] * case["kn"][mats[1]] / (case["kn"][mats[0]] + case["kn"][mats[1]])
    kt = 2 * case["kt"][mats[0]] * case["kt"][mats[1]] / (case["kt"][mats[0]] + case["kt"][mats[1]])
    rstar = R * 1e-3 / 2
    lengths = [(box[3 + k] - box[k]) * 1e-3 for k in range(3)]
    volume = lengths[0] * lengths[1] * lengths[2] * math.exp(strain)
    diagonal = case["shape"] == "diagonal"
    spacings = ([BONDED / math.sqrt(2)] * 3 + [TOUCHING / math.sqrt(2)] if diagonal
                else [BONDED] * 3 + [TOUCHING])
    sigma = np.zeros((3, 3))
    for k, s in enumerate(spacings):
        l0 = np.array([s, s if diagonal else 0.0, 0.0]) * 1e-3     # branch, from i to j
        branch = l0 * np.array([math.exp(strain), 1.0, 1.0])
        n = branch / np.linalg.norm(branch)
        d = branch - l0                                             # j relative to i
        u_n = -float(d @ n)                                         # closing: > 0
        u_t = d - (d @ n) * n
        t = 2 * kt * rstar * -u_t if not (broken and k < 3) else np.zeros(3)   # on j
        f_j = 2 * kn * rstar * u_n * n + t                          # on j, pushed along n
        sigma -= np.outer(f_j, branch) / volume
    return sigma[0, 0], sigma[1, 1]


def run_code(folder: Path, dp3d_dir: Path | None, *options: str) -> Path:
    """Run the case of folder in dp3D_seq (dp3d_dir given) or dp3d-lmp (with options);
    returns the folder of its outputs."""
    if dp3d_dir is not None:
        (folder / "log").write_text("start\n")
        subprocess.run(f"ulimit -s unlimited; {dp3d_dir / 'dp3D_seq'} > out.txt 2>&1",
                       shell=True, cwd=folder, check=True)
        return folder
    subprocess.run([str(Path(sys.executable).parent / "dp3d-lmp"), str(folder), *options],
                   check=True, capture_output=True)
    return folder / "output"


def run_case(folder: Path, case: dict, dp3d_dir: Path | None) -> dict:
    box, spheres = geometry(case)
    folder.mkdir(parents=True)
    coord = CoordFile(box=box, particles=tuple(Particle(m, "cu", x, y, 0.0, R)
                                               for m, x, y in spheres),
                      bonds=((1, 2), (2, 3), (3, 4)), bond_type="geom")
    (folder / "chain4").write_text(format_coord(in_millimetres(coord, "mm")))
    (folder / "input_dp3D").write_text(input_text(case))
    out = run_code(folder, dp3d_dir)
    return {"tstress": read_table(out / "tstress"), "cstatus": read_table(out / "cstatus")}


CASES = {
    "x, K_N 1e9 K_T 5e8": dict(shape="x", kn={1: 1e9}, kt={1: 5e8}, rate=-1e-3, strain=-2e-3),
    "x, materials 1 2": dict(shape="x", kn={1: 1e9, 2: 2e9}, kt={1: 5e8, 2: 1e9},
                             materials=(1, 2), rate=-1e-3, strain=-2e-3),
    "diagonal": dict(shape="diagonal", kn={1: 1e9}, kt={1: 5e8}, rate=-1e-3, strain=-2e-3),
    # dp3D breaks its bonds a step or two late at its own step (7e-6 of strain here): both
    # codes at fixed_dt = 5e-4 s, and an output every 5e-6 of strain
    "diagonal, sig_T 0.05 MPa": dict(shape="diagonal", kn={1: 1e9}, kt={1: 5e8}, rate=-1e-3,
                                     strain=-1e-3, sig_t=0.05e6, fixed_dt=5e-4, outputs=200),
    "diagonal, Rankine 0.02 MPa": dict(shape="diagonal", kn={1: 1e9}, kt={1: 5e8}, rate=-1e-3,
                                       strain=-1e-3, sig_n=0.02e6, rankine=True, fixed_dt=5e-4,
                                       outputs=200),
}


def equilibrium_factor() -> float:
    """The ring's equal-force equilibrium over the affine field, on the bonded contacts:
    the ring of three spacings s and one t shortens by the same amount at each contact,
    (3 s + t) / (4 s) times the affine s |eps| (dp3d-lmp's chains relax to it; dp3D's stay
    on the affine field at its masses: its stresses 1.0000 of the affine law's, ours 0.9995,
    the ratio (3 s + t)^2 / (4 (3 s^2 + t^2)))."""
    return (3 * BONDED + TOUCHING) / (4 * BONDED)


def law_break_strain(case: dict) -> float | None:
    """The strain at which eq. (30)'s sigma_T = |T| / (pi (2 R*)^2) reaches sig_T, or
    Rankine's eq. (42) reaches sig_N (sigma_N tension positive), on the diagonal's bonds
    moved with the affine field (dp3D's chain); at the equal-force equilibrium (ours) it is
    this over equilibrium_factor()."""
    if "sig_t" not in case and "sig_n" not in case:
        return None
    section = math.pi * (R * 1e-3) ** 2            # pi (2 R*)^2, R* = R/2
    s = BONDED / math.sqrt(2) * 1e-3
    kn, kt = case["kn"][1], case["kt"][1]
    rstar = R * 1e-3 / 2
    # per unit of |strain|: u_n = u_t = s |eps| / sqrt(2) (small strains)
    n, t = 2 * kn * rstar * s / math.sqrt(2), 2 * kt * rstar * s / math.sqrt(2)
    if case.get("rankine"):
        sn, st = -n / section, t / section
        return -case["sig_n"] / (0.5 * (sn + math.sqrt(sn * sn + 4 * st * st)))
    return -case["sig_t"] / (t / section)


def break_strain(run: dict) -> float | None:
    """The first output strain at which cstatus counts fewer bonds than at the start."""
    c = run["cstatus"]
    bonds = c["bonded"]
    for k in range(1, len(bonds)):
        if bonds[k] < bonds[0]:
            return c["epsx"][k]
    return None


def write_walls(folder: Path, k_wall: float, glued: bool = False) -> None:
    """Two spheres bonded at an overlap of 0.01 mm along x, each 0.001 mm into a plane of
    material 0 (K_N k_wall, K_T half of it), the planes closing at 1e-3 /s; dp3D's _histc
    every 5e-4 of strain. glued: each sphere bonded to its plane too (bonds i-j with j the
    plane's number), and the planes pulled apart."""
    folder.mkdir(parents=True)
    coord = CoordFile(box=(-0.3, -0.2, -0.2, 0.3, 0.2, 0.2),
                      particles=(Particle(1, "cu", -0.095, 0.0, 0.0, R),
                                 Particle(1, "cu", 0.095, 0.0, 0.0, R)),
                      objects=(CoordObject(0, ObjectKind.PLANE, (1.0, 0.0, 0.0, 0.194)),
                               CoordObject(0, ObjectKind.PLANE, (-1.0, 0.0, 0.0, 0.194))),
                      # sorted by i, as cdp3D writes them: dp3D 3.6 doubles the contact of a
                      # bond listed out of that order with an unbonded one (measured)
                      bonds=((1, 2), (1, 4), (2, 3)) if glued else ((1, 2),), bond_type="geom")
    (folder / "chain4").write_text(format_coord(in_millimetres(coord, "mm")))
    text = input_text(dict(shape="x", kn={1: 1e9}, kt={1: 5e8}, rate=1e-3 if glued else -1e-3,
                           strain=2e-3 if glued else -2e-3))
    for old, new in (("K_N(1)=", f"K_N(0)={k_wall:.4E}\nK_T(0)={k_wall / 2:.4E}\nK_N(1)="),
                     ("# periodic conditions:\n1x1y1z", "# periodic conditions:\n0x1y1z"),
                     ("ro(1)=", "ro(0)=0.8706E-02\nro(1)="),
                     ("frict(1,1)=1.0000E+00", "frict(1,1)=1.0000E+00\nfrict(0,1)=1.0000E+00"),
                     ("sigy(1)=0.1000E+31", "sigy(1)=0.1000E+31\nsigy(0)=0.1000E+31"),
                     ("# writing contact history files:\nnone",
                      "# writing contact history files:\nepsilon=5.0000E-04"),
                     # the bonds with the planes need their strengths, in dp3D too
                     ("sig_N(1,1)=1.0000E+30", "sig_N(1,1)=1.0000E+30\nsig_N(0,1)=1.0000E+30"),
                     ("sig_T(1,1)=1.0000E+30", "sig_T(1,1)=1.0000E+30\nsig_T(0,1)=1.0000E+30")):
        assert old in text, old
        text = text.replace(old, new, 1)
    (folder / "input_dp3D").write_text(text)


def glued_force(k_wall: float, strain: float) -> float:
    """The tension (N) of the glued chain in equilibrium: plane, bond with the plane,
    sphere, bond, sphere, bond with the plane, plane, in series; each plane moved out by
    0.194 mm x strain (the planes follow the box's rate about its centre), the springs
    2 K R (walls, K mixed with the plane's) and 2 K R/2 (the bond)."""
    k = 2 * k_wall * 1e9 / (k_wall + 1e9)
    k_w, k_b = 2 * k * R * 1e-3, 2 * 1e9 * R * 1e-3 / 2
    opening = 2 * 0.194e-3 * (math.exp(strain) - 1.0)
    return opening / (2 / k_w + 1 / k_b)


def walls_ratios(folder: Path, k_wall: float) -> tuple[list[float], float]:
    """Each contact's N over eq. (35)'s in the last _histc (bond first), and zave's last
    C16ao2rpeq."""
    histc = sorted(folder.glob("_*_histc"))[-1]
    rows = [ln.split() for ln in histc.read_text().splitlines()[2:]]
    ratios = []
    for w in sorted(rows, key=lambda w: w[40] != "bonded"):
        k = 1e9 if w[40] == "bonded" else 2 * k_wall * 1e9 / (k_wall + 1e9)
        n = -float(w[20]) * 1e-6                       # C21_Ncon, uN, compression negative
        ratios.append(n / (2 * k * float(w[39]) * 1e-3 * float(w[3]) * 1e-3))
    return ratios, read_table(folder / "zave")["ao2rpeq"][-1]


RING_RATE, RING_DT = 1e-3, 5e-4      # 1/s, s: the ring's tension rate and fixed_dt


def write_ring(folder: Path, r2: float = R, strain: float = 6e-3, outputs: int = 30) -> None:
    """part_hydrostatic on a ring: four spheres along x, radii R, r2, R, r2, every contact
    bonded at an overlap of 0.01 mm (the fourth across the periodic boundary: dp3D 3.6 adds
    an unbonded contact to such a bond, which only_bonds silences), pulled at RING_RATE.
    Every bond then carries the same tension, and each particle's hydrostatic stress is
    known: ring_break_strain."""
    folder.mkdir(parents=True)
    s = R + r2 - 0.01
    side = 4 * s
    radii = (R, r2, R, r2)
    coord = CoordFile(box=(-side / 2, -THICKNESS / 2, -THICKNESS / 2, side / 2,
                           THICKNESS / 2, THICKNESS / 2),
                      particles=tuple(Particle(1, "cu", -side / 2 + s / 2 + k * s, 0.0, 0.0, r)
                                      for k, r in enumerate(radii)),
                      bonds=((1, 2), (1, 4), (2, 3), (3, 4)), bond_type="geom")
    (folder / "chain4").write_text(format_coord(in_millimetres(coord, "mm")))
    text = input_text(dict(shape="x", kn={1: 1e9}, kt={1: 5e8}, rate=RING_RATE, strain=strain,
                           sig_n=0.3e6, outputs=outputs, fixed_dt=RING_DT))
    for old, new in (("# bond key words:\nstiffness",
                      "# bond key words:\nstiffness\npart_hydrostatic\nonly_bonds"),
                     ("sig_T(1,1)=1.0000E+30", "sig_T(1,1)=0.0000E+00")):
        assert old in text, old
        text = text.replace(old, new, 1)
    (folder / "input_dp3D").write_text(text)


HEATED_RISE = 100.0       # K: the heated pair's stage, from T_INIT over one second
HEATED_T_INIT = 100.0     # degC


def write_heated_pair(folder: Path, betas: tuple[float, ...] = (5e-6,), r2: float = R,
                      overlap: float = 0.05, duration: float = 1.0) -> None:
    """Thermal expansion of a bond: two spheres of radii R and r2 (materials 1 and 2 when
    two T_expansion are given) bonded at `overlap` mm, free (no periodic axis), heated from
    HEATED_T_INIT by HEATED_RISE over `duration` s; outputs and _histc every 10 degC."""
    folder.mkdir(parents=True)
    mats = (1, 2) if len(betas) == 2 else (1, 1)
    d0 = R + r2 - overlap
    coord = CoordFile(box=(-0.5, -0.5, -0.5, 0.5, 0.5, 0.5),
                      particles=(Particle(mats[0], "cu", -d0 / 2, 0.0, 0.0, R),
                                 Particle(mats[1], "cu", d0 / 2, 0.0, 0.0, r2)),
                      bonds=((1, 2),), bond_type="geom")
    (folder / "chain4").write_text(format_coord(in_millimetres(coord, "mm")))
    kn = {m: 1e9 for m in set(mats)}
    text = input_text(dict(shape="x", kn=kn, kt={m: 5e8 for m in kn}, rate=0.0, strain=1.0,
                           materials=mats))
    t1 = HEATED_T_INIT + HEATED_RISE
    expansion = "\n".join(f"T_expansion({m})={b:.4E}" for m, b in zip(sorted(set(mats)), betas,
                                                                     strict=True))
    for old, new in (
            ("# simulation termination:\nepsilon>=1.0000E+00", f"# simulation termination:\n"
             f"Temp>={t1:.1f}"),
            ("# writing coordinate files:\nepsilon=5.0000E-02", "# writing coordinate files:\n"
             "Temp=10."),
            ("# writing output files:\nepsilon=5.0000E-02", "# writing output files:\nTemp=1."),
            ("# writing contact history files:\nnone", "# writing contact history files:\n"
             "Temp=10."),
            ("# periodic conditions:\n1x1y1z", "# periodic conditions:\n0x0y0z"),
            ("# affine motion conditions:\n1x1y1z", "# affine motion conditions:\n0x0y0z"),
            # dp3D 3.6 skips the line after this header (T_init was lost without a comment)
            ("epszdot=0.0000E+00\n", f"epszdot=0.0000E+00\n{SEP}\n# temperatures (deg C) and "
             f"duration (s) for stage 1:\n# none T_init= T_final= time=\nT_init="
             f"{HEATED_T_INIT:.1f}\nT_final={t1:.1f}\ntime={duration:.4E}\n"),
            (f"\n{SEP}\n# affine motion", f"\n{SEP}\n# Thermal expansion:\n# T_expansion(1)=\n"
             f"{expansion}\n{SEP}\n# affine motion"),
            ("damping=0.0000E+00", "damping=0.5000E-01")):
        assert old in text, old
        text = text.replace(old, new, 1)
    (folder / "input_dp3D").write_text(text)


def heated_references(out: Path) -> list[tuple[float, float, float]]:
    """(temperature of the _coord, C19_hinit, C4_indent), mm, of each _histc's bond."""
    rows = []
    for histc in sorted(out.glob("_*_histc")):
        k = histc.name[1:5]
        coord = (out / f"_coord{k}").read_text().splitlines()
        temp = float(coord[3].split()[6])
        w = next(ln.split() for ln in histc.read_text().splitlines()[2:] if "bonded" in ln)
        rows.append((temp, float(w[18]), float(w[3])))
    return rows


def ring_break_strain(r2: float = R, sig_n: float = 0.3e6) -> float:
    """The strain at which the ring's smaller particles reach sig_N: p = 2 N_t (r - delta/2)
    / (3 V), V = 4/3 pi r^3 / rho (laws/bond_stiffness.h), N_t = 2 K R* s (e^eps - 1)."""
    s0 = (R + r2 - 0.01) * 1e-3
    r, r_big = min(R, r2) * 1e-3, max(R, r2) * 1e-3
    rstar = r * r_big / (r + r_big)
    volume0 = 4 * s0 * (THICKNESS * 1e-3) ** 2
    solid = 2 * 4 / 3 * math.pi * (r ** 3 + r_big ** 3)

    def excess(eps: float) -> float:
        s = s0 * math.exp(eps)
        tension = 2 * 1e9 * rstar * (s - s0)
        delta = r + r_big - s
        rho = solid / (volume0 * math.exp(eps))
        share = 4 / 3 * math.pi * r ** 3 / rho
        return 2 * tension * (r - delta / 2) / (3 * share) - sig_n

    lo, hi = 0.0, 0.05
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if excess(mid) < 0.0 else (lo, mid)
    return lo


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("dp3d_dir", type=Path, nargs="?")
    ap.add_argument("--work", type=Path, default=Path("/tmp/dp3d_bond_laws"))
    a = ap.parse_args()
    if a.work.exists():
        shutil.rmtree(a.work)
    codes = ("dp3D", "dp3d-lmp") if a.dp3d_dir else ("dp3d-lmp",)
    print(f"{'case':28s} {'code':9s} {'sxx/law first':>13s} {'middle':>8s} {'last':>8s} "
          f"{'syy/law last':>12s} {'broken at':>10s} {'eq. 30/42':>10s}")
    for k, (name, case) in enumerate(CASES.items()):
        for code in codes:
            run = run_case(a.work / f"{k}_{code}", case, a.dp3d_dir if code == "dp3D" else None)
            t = run["tstress"]
            strains, sxx, syy = t["epsx"], t["sigxx"], t["sigyy"]
            broke = break_strain(run)
            rows = [r for r in range(1, len(strains))
                    if broke is None or abs(strains[r]) < abs(broke)]
            ratios = [sxx[r] * 1e6 / law_stresses(case, strains[r])[0] for r in rows]
            last = rows[-1]
            syy_law = law_stresses(case, strains[last])[1]
            syy_ratio = syy[last] * 1e6 / syy_law if syy_law else float("nan")
            print(f"{name:28s} {code:9s} {ratios[0]:13.4f} {ratios[len(ratios) // 2]:8.4f} "
                  f"{ratios[-1]:8.4f} {syy_ratio:12.4f} "
                  f"{broke if broke is not None else float('nan'):10.3e} "
                  f"{law_break_strain(case) or float('nan'):10.3e}")
    print(f"\n{'two spheres between planes':28s} {'code':9s} {'bond N/law':>10s} "
          f"{'walls N/law':>12s} {'a/(2R*)':>8s}")
    for k_wall in (1e9, 3e9):
        for code in codes:
            folder = a.work / f"walls_{k_wall:g}_{code}"
            write_walls(folder, k_wall)
            out = run_code(folder, a.dp3d_dir if code == "dp3D" else None, "--damping", "dp3d")
            ratios, a_ratio = walls_ratios(out, k_wall)
            print(f"{'K_N(0) ' + format(k_wall, 'g'):28s} {code:9s} {ratios[0]:10.4f} "
                  f"{' '.join(f'{r:.4f}' for r in ratios[1:]):>12s} {a_ratio:8.4f}")
    # dp3D's spheres stay on the affine field at its masses (the force 1.24 of the series
    # equilibrium's, each of its wall bonds at eq. 35's N for its own u_n); ours relax to it
    print(f"\n{'bonded to both planes, pulled':30s} {'code':9s} {'plane force / series':>20s} "
          "wall bonds N / eq. (35)")
    for code in codes:
        folder = a.work / f"glued_{code}"
        write_walls(folder, 3e9, glued=True)
        out = run_code(folder, a.dp3d_dir if code == "dp3D" else None, "--damping", "dp3d")
        t = read_table(out / "object")
        ratios = [-t["1forcex(N)"][k] / glued_force(3e9, t["epsx"][k])
                  for k in (len(t["epsx"]) // 2, len(t["epsx"]) - 1)]
        law = ""
        if code == "dp3D":      # its bonds with the planes against eq. (35), from its _histc
            rows = [ln.split() for ln in sorted(out.glob("_*_histc"))[-1].read_text()
                    .splitlines()[2:]]
            k = 2 * 3e9 * 1e9 / (3e9 + 1e9)
            # C21_Ncon (uN, compression negative) over 2 K R* u_n (C40 R*, C4 u_n, mm)
            law = " ".join(
                f"{-float(w[20]) / (2 * k * float(w[39]) * float(w[3])):.4f}"
                for w in rows if w[40] == "bonded" and int(w[1]) > 2)
        print(f"{'K_N(0) 3e9':30s} {code:9s} {' '.join(f'{r:.4f}' for r in ratios):>20s} "
              f"{law}")
    print(f"\n{'part_hydrostatic ring':30s} {'code':9s} {'break step':>10s} {'strain':>10s} "
          f"{'law':>10s} {'bonds broken':>12s}")
    for r2 in (R, 0.06):
        for code in codes:
            folder = a.work / f"ring_{r2:g}_{code}"
            write_ring(folder, r2)
            out = run_code(folder, a.dp3d_dir if code == "dp3D" else None)
            steps = ring_break_steps(out)
            print(f"{'radii 0.1 ' + format(r2, 'g') + ' mm':30s} {code:9s} {steps[0]:10d} "
                  f"{RING_RATE * RING_DT * steps[0]:10.4e} {ring_break_strain(r2):10.4e} "
                  f"{len(steps):12d}")
    return 0


def ring_break_steps(out: Path) -> list[int]:
    """The steps of fract_bonds's rows (C5istep)."""
    return [int(ln.split()[4]) for ln in (out / "fract_bonds").read_text().splitlines()[1:]
            if ln.strip()]


if __name__ == "__main__":
    sys.exit(main())
