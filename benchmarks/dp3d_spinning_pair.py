"""A pair of spheres spinning up from a loaded tangential spring, in dp3D 3.6 and dp3d-lmp.

    python benchmarks/dp3d_spinning_pair.py DP3D_DIR [--work DIR]

Two spheres of R = 0.1 mm along x, overlapping by 2e-4 R, at rest, restarted from a
_histc whose one contact holds a tangential displacement of 1e-5 mm along z (dp3D reads
C7-C9_deltax back: docs/outputs.md), Hertz_Mindlin with a friction coefficient of 10 (the
contact sticks), elastic, no strain rate, rotations on, fixed_dt 0.01 s, 100 steps with a
tstress row and a _coord file at each. The spring pushes the spheres apart along z and
turns them: the tangential force on each, with its lever R, spins it up while it moves.
Prints, side by side, tstress's C26kin_mJ, C18sigzx and C15sigxz of both codes, and
dp3D's C26 recomputed from its _coord velocities without and with the rotations (I = 2/5
m R^2, w from the angular momentum the same force gives: |w| R = 5/2 |u_z|), with dp3D's
masses (docs/numerics.md). dp3d-lmp runs with dp3D's masses and damping (--mass-scaling
dp3d --damping dp3d, damping=0 in the input).
"""

from __future__ import annotations

import argparse
import math
import shutil
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "benchmarks"))
from compare_dp3d_chain import input_text  # noqa: E402
from dp3d_damping import YOUNG, _numerics, rows, run_dp3d, run_lmp  # noqa: E402,F401

R_MM, OVERLAP, SLIP_MM, MU = 0.1, 2e-4, 1e-5, 10.0
COORD = "pair2"


def write_spinning_pair(folder: Path, steps: int = 100) -> None:
    """The case above: its coordinate file, the _histc beside it, its input_dp3D."""
    sys.path.insert(0, str(ROOT))
    from dp3d_lmp.translators.coordfile import CoordFile, Particle, format_coord, in_millimetres
    from dp3d_lmp.translators.histc import ContactHistory, WrittenContact, dp3d_histc_text

    x = R_MM * (1 - OVERLAP / 2)
    parts = (Particle(1, "cu", -x, 0.0, 0.0, R_MM), Particle(1, "cu", x, 0.0, 0.0, R_MM))
    c = CoordFile(box=(-0.6, -0.15, -0.15, 0.6, 0.15, 0.15), particles=parts)
    folder.mkdir(parents=True)
    (folder / COORD).write_text(format_coord(in_millimetres(c, "mm")))
    delta, rstar = OVERLAP * R_MM, R_MM / 2
    contact = ContactHistory(1, 2, (0.0, 0.0, SLIP_MM), 0.0, 0, delta, math.sqrt(rstar * delta))
    row = WrittenContact(contact, 0.0, (0.0, 0.0, 0.0), (1.0, 0.0, 0.0), (1, 1), rstar,
                         "hertzian")
    (folder / f"{COORD}_histc").write_text(dp3d_histc_text([row], "mm", False),
                                           encoding="latin-1")
    t = input_text("plastic", 0.01, 0.0, YOUNG)
    t = (t.replace("chain4", COORD).replace("sigy(1)=1.0000E+08", "sigy(1)=0.1000E+34")
         .replace("\nno_rotation\n", "\nnone\n")
         .replace("frict(1,1)=0.0000E+00", f"frict(1,1)={MU:.4E}")
         .replace("epsilon>=1.0000E-02", f"timestep>={steps}")
         .replace("# writing output files:\nepsilon=2.0000E-04",
                  "# writing output files:\ntimestep=1")
         .replace("# writing coordinate files:\nepsilon=2.0000E-04",
                  "# writing coordinate files:\ntimestep=1")
         .replace("epsxdot=-0.1000E-02", "epsxdot=0.0000E+00"))
    (folder / "input_dp3D").write_text(_numerics(t, 0.0))


def energies_from_coord(folder: Path, k: int) -> tuple[float, float]:
    """dp3D's C26 from _coord k's velocities, without and with the rotations (above)."""
    from dp3d_lmp.translators.numerics import DP3D_MASS_CONSTANT, DP3D_MASS_PRESSURE_FLOOR

    lines = (folder / f"_coord{k:04d}").read_text(encoding="latin-1").splitlines()
    head = lines[2].split()
    cols = [head.index(f"u{a}_mmps") for a in "xyz"]
    rad = head.index("radius_mm")
    trans = rot = 0.0
    body = [line.split() for line in lines[3:5]]
    for r in body:
        radius = float(r[rad])                                      # mm
        density = DP3D_MASS_CONSTANT * DP3D_MASS_PRESSURE_FLOOR / (radius * 1e-3) ** 2
        mass = density * 4 / 3 * math.pi * (radius * 1e-3) ** 3     # kg
        u = [float(r[c]) for c in cols]                             # mm/s
        trans += 0.5 * mass * sum(v * v for v in u)
        rot += 0.5 * 0.4 * mass * (2.5 * u[2]) ** 2                 # I w^2 / 2, w R = 5/2 u_z
    return trans / len(body), (trans + rot) / len(body)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("dp3d_dir", type=Path)
    ap.add_argument("--work", type=Path, default=Path("/tmp/dp3d_spinning_pair"))
    a = ap.parse_args()
    if a.work.exists():
        shutil.rmtree(a.work)
    out = {}
    for code in ("dp3D", "dp3d-lmp"):    # dp3d-lmp with dp3D's masses and damping
        case = a.work / code
        write_spinning_pair(case)
        out[code] = run_dp3d(case, a.dp3d_dir) if code == "dp3D" else run_lmp(case)
    theirs, ours = rows(out["dp3D"] / "tstress"), rows(out["dp3d-lmp"] / "tstress")
    print("time (s) | dp3D C26, from its _coord: translations, + rotations | dp3d-lmp C26 | "
          "C18sigzx dp3D, ours (MPa) | C15sigxz dp3D, ours")
    for k in (5, 20, 40, 60, 80):
        d = theirs[k]
        o = min(ours, key=lambda r: abs(r["C6time(s)"] - d["C6time(s)"]))
        tr, both = energies_from_coord(out["dp3D"], k)
        print(f"{d['C6time(s)']:.2f} | {d['C26kin_mJ']:.4e}: {tr:.4e}, {both:.4e} | "
              f"{o['C26kin_mJ']:.4e} | {d['C18sigzx']:.4e}, {o['C18sigzx']:.4e} | "
              f"{d['C15sigxz']:.3e}, {o['C15sigxz']:.3e}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
