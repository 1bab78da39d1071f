"""What the time step costs and buys on an example of dp3D's public release.

    python benchmarks/time_step.py EXAMPLES_DIR [--example cylinder] [--end-density 0.55]
        [--fractions 0.1 0.25 0.5] [--work DIR]

Runs dp3d-lmp on a copy of the example (termination density>=END) with its fixed step,
safe_dt x the Rayleigh time (`--time-step rayleigh`, the reference), with fixed_dt at each
fraction of the Rayleigh time, and with dp3D's adaptive step (`--time-step dp3d`,
docs/numerics.md); prints the RMS difference of p, sigma_xx and sigma_zz to the reference
over a density grid, the step count and the wall time of each run (one core each, one
after the other: the ratios are what to read, the machine is noisy).
"""

from __future__ import annotations

import argparse
import re
import subprocess
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

from compare_dp3d import common_grid, differences, lmp_curves, prepare, read_table, set_in_class  # noqa: E402


def with_fixed_dt(case: Path, fixed_dt: float) -> None:
    inp = case / "input_dp3D"
    text = inp.read_bytes().decode("latin-1")
    lines = [ln for ln in re.search(r"# numerical parameters:.*?\n(.*?)_{5,}", text,
                                    re.S).group(1).splitlines()
             if ln.strip() and not ln.startswith(("#", "fixed_dt="))]
    text = set_in_class(text, "numerical parameters", lines + [f"fixed_dt={fixed_dt:.6E}"])
    inp.write_bytes(text.encode("latin-1"))


def run(case: Path, out: Path, time_step: str) -> tuple[float, int]:
    exe = Path(sys.executable).parent / "dp3d-lmp"
    t0 = time.perf_counter()
    # the fixed masses: the time step alone is compared (the default masses follow the
    # pressure, docs/numerics.md)
    subprocess.run([str(exe), str(case), "--out", str(out), "--overwrite", "--time-step",
                    time_step, "--mass-scaling", "fixed"], check=True,
                   stdout=subprocess.DEVNULL)
    seconds = time.perf_counter() - t0
    return seconds, int(read_table(out / "tstress")["timestep"][-1])


def rayleigh_time(out: Path) -> float:
    """The Rayleigh time the translation wrote in the run's log."""
    m = re.search(r"Rayleigh time ([0-9.eE+-]+) s", (out / "log").read_text())
    return float(m.group(1))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("examples_dir", type=Path)
    ap.add_argument("--example", default="cylinder")
    ap.add_argument("--end-density", type=float, default=0.55)
    ap.add_argument("--fractions", type=float, nargs="*", default=[0.1, 0.25, 0.5])
    ap.add_argument("--work", type=Path, default=Path("time_step_work"))
    args = ap.parse_args()
    example = args.examples_dir / args.example
    base = args.work.resolve() / args.example
    ref_case = prepare(example, base / "rayleigh", args.end_density)
    runs = {"safe_dt x Rayleigh time (reference)": run(ref_case, base / "rayleigh_out",
                                                       "rayleigh")}
    t_r = rayleigh_time(base / "rayleigh_out")
    outs = {"safe_dt x Rayleigh time (reference)": base / "rayleigh_out"}
    for f in args.fractions:
        case = prepare(example, base / f"fixed_{f:g}", args.end_density)
        with_fixed_dt(case, f * t_r)
        name = f"fixed_dt = {f:g} Rayleigh time"
        runs[name] = run(case, base / f"fixed_{f:g}_out", "rayleigh")
        outs[name] = base / f"fixed_{f:g}_out"
    case = prepare(example, base / "adaptive", args.end_density)
    runs["dp3D's adaptive step"] = run(case, base / "adaptive_out", "dp3d")
    outs["dp3D's adaptive step"] = base / "adaptive_out"
    curves = {k: lmp_curves(v) for k, v in outs.items()}
    ref = curves["safe_dt x Rayleigh time (reference)"]
    grid = common_grid(*curves.values())
    ref_seconds = runs["safe_dt x Rayleigh time (reference)"][0]
    print(f"{args.example} to density {args.end_density}, Rayleigh time {t_r:.4g} s")
    print("| run | p RMS | sig_xx RMS | sig_zz RMS | steps | wall (s) | reference / run |")
    print("|---|---|---|---|---|---|---|")
    for name, (seconds, steps) in runs.items():
        d = differences(ref, curves[name], grid)
        print(f"| {name} | {d['pressure'][0]:.2%} | {d['sig_xx'][0]:.2%} | "
              f"{d['sig_zz'][0]:.2%} | {steps} | {seconds:.1f} | {ref_seconds / seconds:.2f} |")


if __name__ == "__main__":
    main()
