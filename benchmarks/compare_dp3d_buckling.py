"""The release's buckling bar (guide 2.12) side by side in dp3D 3.6 and dp3d-lmp, on the
start of its loading.

    python benchmarks/compare_dp3d_buckling.py EXAMPLES_DIR DP3D_DIR [--strain S] [--work DIR]

EXAMPLES_DIR is the release's dp3D_examples folder. Its buckling case (16550 particles,
58587 stiffness bonds, its ends bonded to two planes that close at epszdot = -5e-8 under
kin_energy=1e-8, ctrl_fact=100, the density measured in the sphere marked on particles cu1
and cu2) runs as released but for its end: epsilon>=S (7e-5 by default) in place of 0.03,
which dp3D 3.6 would take tens of millions of steps to reach at the rates its control
holds (70 000 steps for 7e-5). Both codes run on one core; the script prints, at the strains
dp3D wrote its rows at, each code's sigma_zz (interpolated in eps_z), its lateral strains,
the rate and the normalised kinetic energy, then the steps and wall times.
"""

from __future__ import annotations

import argparse
import shutil
import sys
import time
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

from compare_dp3d import read_table  # noqa: E402
from dp3d_bond_laws import run_code  # noqa: E402

RELEASED_END = "epsilon>=.03"


def prepare(src: Path, folder: Path, strain: float) -> Path:
    shutil.copytree(src, folder)
    p = folder / "input_dp3D"
    text = p.read_text(errors="replace")
    if RELEASED_END not in text:
        raise SystemExit(f"{p}: no '{RELEASED_END}' termination to shorten")
    p.write_text(text.replace(RELEASED_END, f"epsilon>={strain:.4E}", 1))
    return folder


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("examples", type=Path)
    ap.add_argument("dp3d_dir", type=Path)
    ap.add_argument("--strain", type=float, default=7.0e-5)
    ap.add_argument("--work", type=Path, default=Path("/tmp/compare_dp3d_buckling"))
    args = ap.parse_args()
    shutil.rmtree(args.work, ignore_errors=True)
    outs, walls = run_both(lambda code: prepare(args.examples / "buckling", args.work / code,
                                                args.strain), args.dp3d_dir)
    ref, ours = (read_table(outs[c] / "tstress") for c in ("dp3D", "dp3d-lmp"))
    order = np.argsort(-ours["epsz"])        # eps_z decreases: interpolate on -eps_z
    print("| eps_z | sigma_zz dp3D (MPa) | dp3d-lmp | ratio | eps_x dp3D | dp3d-lmp "
          "| epszdot dp3D | dp3d-lmp | kin_n dp3D | dp3d-lmp |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for k in range(1, len(ref["epsz"])):
        e = ref["epsz"][k]
        if -e > -ours["epsz"].min():
            break
        at = {n: float(np.interp(-e, -ours["epsz"][order], ours[n][order]))
              for n in ("sigzz", "epsx", "epszdot", "kin_n")}
        print(f"| {e:.4e} | {ref['sigzz'][k]:.4e} | {at['sigzz']:.4e} | "
              f"{at['sigzz'] / ref['sigzz'][k]:.4f} | {ref['epsx'][k]:.3e} | {at['epsx']:.3e} | "
              f"{ref['epszdot'][k]:.3e} | {at['epszdot']:.3e} | {ref['kin_n'][k]:.2e} | "
              f"{at['kin_n']:.2e} |")
    print_totals(ref, ours, walls)
    return 0


def run_both(prepare_for, dp3d_dir: Path, options: list[str] = ()) -> tuple[dict, dict]:
    """Each code's output folder and wall time (s) on the case prepare_for(code) writes:
    dp3D_seq of dp3d_dir, then dp3d-lmp on one core with options."""
    outs, walls = {}, {}
    for code, where in (("dp3D", dp3d_dir), ("dp3d-lmp", None)):
        folder = prepare_for(code)
        start = time.perf_counter()
        outs[code] = run_code(folder, where, *([] if where else options))
        walls[code] = time.perf_counter() - start
    return outs, walls


def print_totals(ref: dict, ours: dict, walls: dict) -> None:
    """The starting densities, the step counts and the wall times of both tstress tables."""
    print(f"\ndensity at the start: dp3D {ref['rou'][0]:.6f}, dp3d-lmp {ours['rou'][0]:.6f}")
    print(f"steps: dp3D {ref['istep'][-1]:.0f}, dp3d-lmp {ours['istep'][-1]:.0f}; wall time: "
          f"dp3D {walls['dp3D']:.1f} s, dp3d-lmp {walls['dp3d-lmp']:.1f} s "
          f"({walls['dp3D'] / walls['dp3d-lmp']:.2f} times)")


if __name__ == "__main__":
    raise SystemExit(main())
