"""The release's Brazilian_test (a bonded disc between two planes, part_hydrostatic)
side by side in dp3D 3.6 and dp3d-lmp, on the start of its loading.

    python benchmarks/compare_dp3d_brazilian.py EXAMPLES_DIR DP3D_DIR [--strain S] [--work DIR]
        [DP3D_LMP_OPTIONS...]

EXAMPLES_DIR is the release's dp3D_examples folder. Its Brazilian_test (19785 particles,
66803 stiffness bonds of which 17 % start with their spheres apart, six planes, the two
normal to z closing at epszdot = -1e-5 under kin_energy=1e-7, ctrl_fact=100, bonds
breaking by part_hydrostatic) leaves its termination class empty, which both codes
refuse; here it ends at epsilon>=S (1e-3 by default). Both codes run on one core; the
script prints, at the strains dp3D wrote its rows at, each code's sigma_zz (interpolated in
eps_z), the rate and the bonds that hold (cstatus C17bonded), then the steps and wall times.
DP3D_LMP_OPTIONS go to dp3d-lmp (e.g. --wall-affine yes, dp3D's affine motion between
planes).
"""

from __future__ import annotations

import argparse
import shutil
import sys
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

from compare_dp3d import read_table, set_in_class  # noqa: E402
from compare_dp3d_buckling import print_totals, run_both  # noqa: E402


def prepare(src: Path, folder: Path, strain: float) -> Path:
    shutil.copytree(src, folder)
    p = folder / "input_dp3D"
    text = p.read_text(errors="replace")
    p.write_text(set_in_class(text, "simulation termination", [f"epsilon>={strain:.4E}"]))
    return folder


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("examples", type=Path)
    ap.add_argument("dp3d_dir", type=Path)
    ap.add_argument("--strain", type=float, default=1.0e-3)
    ap.add_argument("--work", type=Path, default=Path("/tmp/compare_dp3d_brazilian"))
    args, options = ap.parse_known_args()    # the rest: dp3d-lmp's options
    shutil.rmtree(args.work, ignore_errors=True)
    outs, walls = run_both(lambda code: prepare(args.examples / "Brazilian_test",
                                                args.work / code, args.strain),
                           args.dp3d_dir, options)
    status = {c: read_table(out / "cstatus") for c, out in outs.items()}
    ref, ours = (read_table(outs[c] / "tstress") for c in ("dp3D", "dp3d-lmp"))
    order = np.argsort(-ours["epsz"])        # eps_z decreases: interpolate on -eps_z
    held = {c: (status[c]["epsz"], status[c]["bonded"]) for c in status}
    print("| eps_z | sigma_zz dp3D (MPa) | dp3d-lmp | ratio | epszdot dp3D | dp3d-lmp "
          "| bonds dp3D | dp3d-lmp |")
    print("|---|---|---|---|---|---|---|---|")
    for k in range(1, len(ref["epsz"])):
        e = ref["epsz"][k]
        if -e > -ours["epsz"].min():
            break
        at = {n: float(np.interp(-e, -ours["epsz"][order], ours[n][order]))
              for n in ("sigzz", "epszdot")}
        bonds = {c: int(b[np.argmin(np.abs(s - e))]) for c, (s, b) in held.items()}
        print(f"| {e:.4e} | {ref['sigzz'][k]:.4e} | {at['sigzz']:.4e} | "
              f"{at['sigzz'] / ref['sigzz'][k]:.4f} | {ref['epszdot'][k]:.3e} | "
              f"{at['epszdot']:.3e} | {bonds['dp3D']} | {bonds['dp3d-lmp']} |")
    print_totals(ref, ours, walls)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
