"""Fingerprints of the examples' trajectories, to show that a refactor of the plugin keeps
every trajectory bit for bit (issue 15).

Each example that dp3d-lmp translates, with a few option variants and input edits that
reach the laws no example uses, runs STEPS steps of its generated case.lmp with `lmp`, its
radii grown by 5 % so that every example starts with contacts (the coordination Z at the
end is printed). The positions, velocities, angular velocities, forces and torques are then
written with 17 significant digits and hashed with the box (a contact history that
differed would show in the forces). Run it before and after a change, with each build, and
compare the two tables:

    python benchmarks/trajectory_fingerprint.py --steps 2000 > before.txt
    ... change, rebuild ...
    python benchmarks/trajectory_fingerprint.py --steps 2000 > after.txt
    diff before.txt after.txt
"""

from __future__ import annotations

import argparse
import hashlib
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
BIN = Path(sys.executable).parent
# option variants that reach other kernels or code paths of the plugin
VARIANTS = {
    "": [],
    "whole": ["--tangential-slip", "whole"],
    "affine": ["--object-slip", "affine", "--wall-affine", "yes"],
}
# laws no example uses, reached by editing a copy of an example's input_dp3D: (line as
# written, replacement) pairs
EDITS = {
    "elastic_compaction": {
        "mindlin": [("frict(1,1)=0.", "frict(1,1)=0.3")],
        "dmt": [("frict(1,1)=0.", "frict(1,1)=0.3"), ("adhes(1,1)=0.", "adhes(1,1)=0.05")],
        "jkr": [("\nDMT\n", "\nJKR\n"), ("adhes(1,1)=0.", "adhes(1,1)=0.05")],
        "coulomb": [("\nHertz_Mindlin\n", "\nCoulomb\n"), ("frict(1,1)=0.", "frict(1,1)=0.3")],
        "shear": [("\nHertz_Mindlin\n", "\nshear\n"), ("frict(1,1)=0.", "frict(1,1)=0.3")],
        "linear": [("linear_elasticity\nnone\n", "linear_elasticity\nlinear_elasticity\n")],
        "coated": [("poisson(1)=0.3000E+00", "poisson(1)=0.3000E+00\ndelta_c(1)=0.02\n"
                    "fact_mult(1)=3.")],
    },
    "closedie_compact": {
        "jkr": [("adhes(1,1)=0.0000E+00", "adhes(1,1)=0.5")],
        "dmt": [("\nJKR\n", "\nDMT\n"), ("adhes(1,1)=0.0000E+00", "adhes(1,1)=0.5")],
        "mindlin": [("\nshear\n", "\nHertz_Mindlin\n")],
        "coulomb": [("\nshear\n", "\nCoulomb\n")],
        "no_elast": [("no_elasticity\nnone\n", "no_elasticity\nno_elasticity\n")],
        "rot_el": [("rot_elast_only\nnone\n", "rot_elast_only\nrot_elast_only\n")],
        "frictionless": [("frict(1,1)=0.1000E+00", "frict(1,1)=0.")],
    },
    "large_dens": {
        "frictionless": [(f"{pair}=.3", f"{pair}=0.") for pair in
                         ("frict(1,1)", "frict(2,2)", "frict(1,2)", "frict(0,1)")],
    },
    "unl_rel": {"frictionless": [("frict(1,1)=0.1000E+00", "frict(1,1)=0.")]},
}

STATE = ("id x y z vx vy vz omegax omegay omegaz fx fy fz tqx tqy tqz")


def driver_input(steps: int) -> str:
    return f"""variable dp3d_dir index .
include ${{dp3d_dir}}/case.lmp
# radii grown by 5 %, so that the gas examples start with contacts too
variable dp3d_fingerprint_d atom 2.10*radius
set group all diameter v_dp3d_fingerprint_d
thermo {steps}
run {steps}
write_dump all custom ${{dp3d_dir}}/state.dump {STATE} &
  modify sort id format float %.17g
print "dp3d_fingerprint_z $(v_dp3d_z)"
"""


def fingerprint(case: Path, options: list[str], steps: int, work: Path) -> str:
    out = work / "lammps"
    r = subprocess.run([str(BIN / "dp3d-lmp"), "translate", str(case), "-o", str(out),
                        "--overwrite", *options], capture_output=True, text=True)
    if r.returncode != 0:
        return "not translated: " + (r.stderr.strip().splitlines() or ["?"])[-1][:60]
    (out / "fingerprint.in").write_text(driver_input(steps))
    r = subprocess.run([str(BIN / "lmp"), "-in", "fingerprint.in", "-log", "none"],
                       cwd=out, capture_output=True, text=True)
    state = out / "state.dump"
    if r.returncode != 0 or not state.exists():
        return "lmp failed"
    lines = state.read_text().splitlines()
    body = "\n".join(lines[9:])        # the particles (the header holds the box, hashed too)
    digest = hashlib.sha256((lines[5] + lines[6] + lines[7] + body).encode()).hexdigest()
    z = [w.split()[1] for w in r.stdout.splitlines() if w.startswith("dp3d_fingerprint_z")]
    return f"{digest[:16]}  Z {float(z[0]) if z else float('nan'):.4f}"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--steps", type=int, default=2000)
    ap.add_argument("examples", nargs="*", help="example folders (default: all)")
    args = ap.parse_args()
    cases = [ROOT / "examples" / e for e in args.examples] or sorted(
        p for p in (ROOT / "examples").iterdir() if (p / "input_dp3D").exists())
    print(f"# {args.steps} steps; sha256 of the final state (x v omega f torque, %.17g)")
    for case in cases:
        for name, options in VARIANTS.items():
            with tempfile.TemporaryDirectory() as tmp:
                fp = fingerprint(case, options, args.steps, Path(tmp))
            print(f"{case.name:28s} {name or 'default':8s} {fp}", flush=True)
            if fp.startswith("not translated"):
                break
        for name, edits in EDITS.get(case.name, {}).items():
            with tempfile.TemporaryDirectory() as tmp:
                copy = Path(tmp) / case.name
                shutil.copytree(case, copy, ignore=shutil.ignore_patterns("output*"))
                text = (copy / "input_dp3D").read_text(encoding="latin-1")
                for was, now in edits:
                    if was not in text:
                        raise SystemExit(f"{case.name} {name}: '{was}' not in its input_dp3D")
                    text = text.replace(was, now, 1)
                (copy / "input_dp3D").write_text(text, encoding="latin-1")
                fp = fingerprint(copy, [], args.steps, Path(tmp))
            print(f"{case.name:28s} {name:8s} {fp}", flush=True)


if __name__ == "__main__":
    main()
