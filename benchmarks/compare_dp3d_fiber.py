"""The release's fiber example (guide 2.13) in dp3D 3.6 and dp3d-lmp, side by side: the
free end's deflection against the load, as the guide's Fig. 17b draws it.

    python benchmarks/compare_dp3d_fiber.py EXAMPLES_DIR DP3D_DIR [--work DIR]
        [--load 7] [--png docs/dp3d_comparison_fiber.png]

EXAMPLES_DIR is the release's dp3D_examples folder; its fiber folder is copied into the
work folder (never into the project) and given what dp3D 3.6 needs to run it: its empty
termination class gets time>= the time at which the normalised load F (L-r)^2/(EI)
reaches --load (F = deltaFz t), and both codes write every 1e4 steps (dp3D's _spy rows
come every 1e4 steps whatever the output schedule). Prints both codes' normalised
deflection z/(L-r) at a few loads, with the small-deformation beam theory, their RMS
difference, and each code's wall time; draws the PNG.
"""

from __future__ import annotations

import argparse
import math
import shutil
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

from compare_dp3d import set_in_class  # noqa: E402

# the guide's plot_fiber: K_N, R, L - r = 2 (20 - 1) R, E = 2 K_N / pi (eq. 38), I = pi R^4 / 4
KN, R, PARTICLES = 3.1416e9, 10.0e-6, 20
LENGTH = 2 * (PARTICLES - 1) * R
EI = 2.0 * KN / math.pi * math.pi / 4.0 * R ** 4
FORCE_RATE, DT = 1.25e-9, 0.1       # deltaFz (N/s) and fixed_dt (s) of its input_dp3D


def prepare(examples: Path, folder: Path, load: float) -> None:
    shutil.copytree(examples / "fiber", folder)
    text = (folder / "input_dp3D").read_text(encoding="latin-1")
    end = load * EI / LENGTH ** 2 / FORCE_RATE
    text = set_in_class(text, "simulation termination", [f"time>={end:.4E}"])
    for key in ("writing coordinate files", "writing output files"):
        text = text.replace(f"# {key}:\n# density= epsilon= pressure= aoR= time= timestep= "
                            "sigxx= sigyy=\n# sigzz= Temp= none end (>= or <=)\ntimestep=1.2E+05",
                            f"# {key}:\n# density= epsilon= pressure= aoR= time= timestep= "
                            "sigxx= sigyy=\n# sigzz= Temp= none end (>= or <=)\ntimestep=1.0E+04")
    (folder / "input_dp3D").write_text(text, encoding="latin-1")


def curve(spy: Path) -> tuple[np.ndarray, np.ndarray]:
    """The normalised load F (L-r)^2/(EI) and deflection z/(L-r) of a _spy file (z in
    microns, F = deltaFz time)."""
    # dp3D's header writes 'theta (rad)' with a space, one name more than its values: the
    # columns are taken by their place, before it
    lines = [ln.split() for ln in spy.read_text(errors="replace").splitlines() if ln.strip()]
    step, z = lines[0].index("istep"), lines[0].index("z(micron)")
    rows = np.array([[float(w[step]), float(w[z])] for w in lines[1:]])
    load = FORCE_RATE * rows[:, 0] * DT * LENGTH ** 2 / EI
    return load, rows[:, 1] * 1e-6 / LENGTH


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("examples", type=Path)
    ap.add_argument("dp3d_dir", type=Path)
    ap.add_argument("--work", type=Path, default=Path("/tmp/compare_dp3d_fiber"))
    ap.add_argument("--load", type=float, default=7.0)
    ap.add_argument("--png", type=Path)
    a = ap.parse_args()
    if a.work.exists():
        shutil.rmtree(a.work)
    a.work.mkdir(parents=True)
    runs = {}
    for code in ("dp3D", "dp3d-lmp"):
        folder = a.work / code
        prepare(a.examples, folder, a.load)
        started = time.monotonic()
        if code == "dp3D":
            (folder / "log").write_text("start\n")
            subprocess.run(f"ulimit -s unlimited; {a.dp3d_dir / 'dp3D_seq'} > out.txt 2>&1",
                           shell=True, cwd=folder, check=True)
            spy = folder / "_spy0000020"
        else:
            subprocess.run([str(Path(sys.executable).parent / "dp3d-lmp"), str(folder)],
                           check=True, capture_output=True)
            spy = folder / "output" / "_spy0000020"
        runs[code] = (*curve(spy), time.monotonic() - started)
    (l_d, z_d, t_d), (l_l, z_l, t_l) = runs["dp3D"], runs["dp3d-lmp"]
    grid = np.linspace(0.5, a.load * 0.98, 40)
    zd, zl = np.interp(grid, l_d, z_d), np.interp(grid, l_l, z_l)
    print(f"{'F(L-r)^2/EI':>12s} {'dp3D z/(L-r)':>13s} {'dp3d-lmp':>10s} {'small def.':>11s}")
    for x in (0.5, 1.0, 2.0, 3.0, 5.0, a.load * 0.98):
        print(f"{x:12.2f} {np.interp(x, l_d, z_d):13.4f} {np.interp(x, l_l, z_l):10.4f} "
              f"{x / 3:11.4f}")
    rms = math.sqrt(float(np.mean((zl - zd) ** 2))) / math.sqrt(float(np.mean(zd ** 2)))
    print(f"RMS difference over loads 0.5-{a.load * 0.98:.2f}: {100 * rms:.2f} % of dp3D's; "
          f"wall time dp3D_seq {t_d:.1f} s, dp3d-lmp {t_l:.1f} s ({t_d / t_l:.1f} times)")
    if a.png:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(6, 4.5))
        ax.plot(l_d, z_d, "k-", lw=2, label="dp3D 3.6 (dp3D_seq)")
        ax.plot(l_l, z_l, "r--", lw=2, label="dp3d-lmp")
        x = np.linspace(0, a.load, 50)
        ax.plot(x, x / 3, "b:", label="small-deformation beam theory, F L^3/(3EI)")
        ax.set_xlabel("F (L-r)^2 / (EI)")
        ax.set_ylabel("z / (L-r)")
        ax.set_title("guide 2.13, fiber of 20 bonded spheres: free end")
        ax.grid(True)
        ax.legend()
        fig.tight_layout()
        fig.savefig(a.png, dpi=110)
        print(f"wrote {a.png}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
