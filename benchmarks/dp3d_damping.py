"""dp3D 3.6's damping, measured from its own motion, side by side with dp3d-lmp --damping dp3d.

    python benchmarks/dp3d_damping.py DP3D_DIR [--work DIR]

DP3D_DIR holds dp3D 3.6's dp3D_seq (its public release). The cases are written here, never
taken from the release, all elastic (sigma_y far above the contacts' stresses), at rest, with
fixed_dt=0.01 s in both codes and dp3D's masses (--mass-scaling dp3d):

- chains of three spheres along x in a large box, frictionless: A-B overlapping by 2e-3 R,
  B-C by 5e-4 R (R = 0.1 mm; in 'smaller C' C has R/2), at damping 0, 0.05 and 0.2. The
  spheres push each other apart; dp3D stops each sphere on its own when the force on it turns
  against its velocity, and damps the contacts' normal motion (docs/numerics.md, Damping).
  Printed: each sphere's displacement (nm) at 1.0 and 1.5 s in both codes.
- the diagonal lattice of benchmarks/compare_dp3d_mindlin.py sheared by epsxdot = -1e-3,
  epszdot = +1.5e-3 /s (its contacts slide tangentially), at mu = 10 (sticking) and 0.1
  (sliding), damping 0.05: sigma_xx + sigma_zz gives the contacts' N, sigma_xx - sigma_zz their
  T, which holds dp3D's viscous tangential force. Printed: N and T (in those stress units,
  MPa) at 0.2 and 0.5 s in both codes.

Each case takes about a second in either code.
"""

from __future__ import annotations

import argparse
import math
import shutil
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "benchmarks"))
from compare_dp3d_chain import input_text  # noqa: E402

R_MM, YOUNG = 0.1, 120.0e9
FIXED_DT = 0.01            # s, in both codes
CHAINS: dict[str, dict] = {
    "damping 0": {"damping": 0.0},
    "damping 0.05": {"damping": 0.05},
    "damping 0.2": {"damping": 0.2},
    "smaller C, damping 0.05": {"damping": 0.05, "radius_c": 0.05},
}
LATTICES: dict[str, float] = {"mu 10 (sticks)": 10.0, "mu 0.1 (slides)": 0.1}


def _numerics(text: str, damping: float) -> str:
    return text.replace("safe_dt=0.1000E-01",
                        f"safe_dt=0.1000E-01\nfixed_dt={FIXED_DT:.4E}").replace(
        "damping=0.5000E-01", f"damping={damping:.4E}")


def write_chain(folder: Path, damping: float, radius_c: float = R_MM, steps: int = 200) -> None:
    """Spheres A, B, C along x, A-B overlapping by 2e-3 R and B-C by 5e-4 R, a _coord and a
    tstress row every step."""
    sys.path.insert(0, str(ROOT))
    from dp3d_lmp.translators.coordfile import CoordFile, Particle, format_coord, in_millimetres

    xa, xc = -(2.0 - 2e-3) * R_MM, R_MM + radius_c - 5e-4 * R_MM
    parts = (Particle(1, "cu", xa, 0.0, 0.0, R_MM), Particle(1, "cu", 0.0, 0.0, 0.0, R_MM),
             Particle(1, "cu", xc, 0.0, 0.0, radius_c))
    c = CoordFile(box=(-0.6, -0.15, -0.15, 0.6, 0.15, 0.15), particles=parts)
    folder.mkdir(parents=True)
    (folder / "chain3").write_text(format_coord(in_millimetres(c, "mm")))
    t = input_text("plastic", 0.01, 0.0, YOUNG)
    t = (t.replace("chain4", "chain3").replace("sigy(1)=1.0000E+08", "sigy(1)=0.1000E+34")
         .replace("epsilon>=1.0000E-02", f"timestep>={steps}")
         .replace("# writing output files:\nepsilon=2.0000E-04",
                  "# writing output files:\ntimestep=1")
         .replace("# writing coordinate files:\nepsilon=2.0000E-04",
                  "# writing coordinate files:\ntimestep=1")
         .replace("epsxdot=-0.1000E-02", "epsxdot=0.0000E+00"))
    (folder / "input_dp3D").write_text(_numerics(t, damping))


def write_lattice(folder: Path, mu: float, damping: float = 0.05, steps: int = 100) -> None:
    """benchmarks/compare_dp3d_mindlin.py's lattice, sheared, a tstress row every step."""
    sys.path.insert(0, str(ROOT))
    from dp3d_lmp.translators.coordfile import CoordFile, Particle, format_coord, in_millimetres

    b = 2 * R_MM / math.sqrt(2) * 0.999
    sites = [(i, k) for i in range(4) for k in range(4) if (i + k) % 2 == 0]
    parts = tuple(Particle(1, "cu", (i - 1.5) * b, 0.0, (k - 1.5) * b, R_MM) for i, k in sites)
    c = CoordFile(box=(-2 * b, -0.15, -2 * b, 2 * b, 0.15, 2 * b), particles=parts)
    folder.mkdir(parents=True)
    (folder / "lattice").write_text(format_coord(in_millimetres(c, "mm")))
    t = input_text("plastic", 0.01, 0.0, YOUNG)
    t = (t.replace("chain4", "lattice").replace("sigy(1)=1.0000E+08", "sigy(1)=0.1000E+34")
         .replace("frict(1,1)=0.0000E+00", f"frict(1,1)={mu:.4E}")
         .replace("epsilon>=1.0000E-02", f"timestep>={steps}")
         .replace("# writing output files:\nepsilon=2.0000E-04",
                  "# writing output files:\ntimestep=1")
         .replace("epsxdot=-0.1000E-02", "epsxdot=-1.0000E-03")
         .replace("epszdot=0.0000E+00", "epszdot=1.5000E-03"))
    (folder / "input_dp3D").write_text(_numerics(t, damping))


def rows(tstress: Path) -> list[dict[str, float]]:
    lines = tstress.read_text().splitlines()
    head = lines[0].split()
    return [dict(zip(head, map(float, x.split()), strict=True)) for x in lines[1:] if x.strip()]


def displacements(folder: Path, t: float) -> list[float]:
    """The three spheres' x displacements (nm) at time t, interpolated between the steps
    (a _coord file per tstress row: C6time(s) in dp3D's layout, both codes)."""
    sys.path.insert(0, str(ROOT))
    from dp3d_lmp.translators.coordfile import read_coord

    times = [r["C6time(s)"] for r in rows(folder / "tstress")]
    coords = sorted(p for p in folder.glob("_coord*") if p.name[6:].isdigit())
    xs = [[q.x for q in read_coord(p).particles] for p in coords[:len(times)]]
    k = max(i for i in range(len(xs)) if times[i] <= t)
    w = (t - times[k]) / (times[k + 1] - times[k]) if times[k] < t else 0.0
    return [1e6 * ((1 - w) * xs[k][j] + w * xs[k + 1][j] - xs[0][j]) for j in range(3)]


def lattice_forces(tstress: Path, t: float) -> tuple[float, float]:
    """-(sigma_xx + sigma_zz), -(sigma_xx - sigma_zz) (MPa) at the row of time t."""
    r = min(rows(tstress), key=lambda q: abs(q["C6time(s)"] - t))
    return -(r["C11sigxx"] + r["C13sigzz"]), -(r["C11sigxx"] - r["C13sigzz"])


def run_lmp(case: Path) -> Path:
    exe = Path(sys.executable).parent / "dp3d-lmp"
    subprocess.run([str(exe), str(case), "--mass-scaling", "dp3d", "--damping", "dp3d"],
                   check=True, capture_output=True)
    return case / "output"


def run_dp3d(case: Path, dp3d_dir: Path) -> Path:
    from compare_dp3d import run_dp3d as run_in

    run_in(case, dp3d_dir)
    return case


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("dp3d_dir", type=Path)
    ap.add_argument("--work", type=Path, default=Path("/tmp/dp3d_damping"))
    a = ap.parse_args()
    if a.work.exists():
        shutil.rmtree(a.work)
    print("chains of three spheres: x displacements of A B C (nm), dp3D | dp3d-lmp")
    for k, (name, kw) in enumerate(CHAINS.items()):
        out = {}
        for code in ("dp3D", "dp3d-lmp"):
            case = a.work / f"chain{k}" / code
            write_chain(case, **kw)
            out[code] = run_dp3d(case, a.dp3d_dir) if code == "dp3D" else run_lmp(case)
        for t in (1.0, 1.5):
            d, ours = displacements(out["dp3D"], t), displacements(out["dp3d-lmp"], t)
            print(f"  {name:26s} t={t:.1f} s  " + " ".join(f"{v:9.4f}" for v in d) + "  |  "
                  + " ".join(f"{v:9.4f}" for v in ours))
    print("sheared lattice, damping 0.05: N and T (MPa), dp3D | dp3d-lmp")
    for k, (name, mu) in enumerate(LATTICES.items()):
        out = {}
        for code in ("dp3D", "dp3d-lmp"):
            case = a.work / f"lattice{k}" / code
            write_lattice(case, mu)
            out[code] = run_dp3d(case, a.dp3d_dir) if code == "dp3D" else run_lmp(case)
        for t in (0.2, 0.5):
            d = lattice_forces(out["dp3D"] / "tstress", t)
            ours = lattice_forces(out["dp3d-lmp"] / "tstress", t)
            print(f"  {name:18s} t={t:.1f} s  N {d[0]:.4f} T {d[1]:.4f}  |  "
                  f"N {ours[0]:.4f} T {ours[1]:.4f}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
