"""dp3D and dp3d-lmp side by side on the examples of dp3D's public release.

    python benchmarks/compare_dp3d.py EXAMPLES_DIR DP3D_DIR [--examples closedie_compact ...]
        [--end-density 0.66] [--noise] [--cores 2] [--work DIR] [--write-doc]
        [--time-step dp3d] [--mass-scaling pressure] [--damping cundall] [--reuse-dp3d]
        [--set 'CLASS=LINES' ...]

EXAMPLES_DIR is the release's dp3D_examples folder, DP3D_DIR its dp3D folder (dp3D_seq).
Each example is copied into WORK/NAME/ (the release is never written to); with
--end-density its termination becomes density>=VALUE in the copy. dp3D_seq runs in
WORK/NAME/dp3d, `dp3d-lmp` (one core) on WORK/NAME/case into WORK/NAME/lmp, each timed.
Both tstress files are read by column name; p, sigma_xx and sigma_zz are compared over a
density grid as relative differences to dp3D's (RMS and largest), and Z from the zave files.
--noise also runs dp3D at half its safe_dt: dp3D against itself, the noise floor.
--cores n also times dp3D_openMPn against mpirun -np n dp3d-lmp on the same copies; the
OpenMP executables need Intel's libiomp5.so, which the release does not ship: `pip install
intel-openmp` into a side environment and run with LD_LIBRARY_PATH=<env>/lib.
--write-doc writes docs/dp3d_comparison.md and docs/dp3d_comparison_NAME.png.
--time-step, --mass-scaling, --damping and the slips are dp3d-lmp's (docs/numerics.md);
--set replaces a class's keywords in both copies (the release's closedie_viscoplast runs
with --set 'general key words=none', dp3d-lmp's viscoplasticity mode being without
large_dens). --reuse-dp3d takes the dp3D runs that an earlier call left in the same WORK instead of
running dp3D again.
"""

from __future__ import annotations

import argparse
import os
import re
import shutil
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
DEFAULT_EXAMPLES = ("closedie_compact",)
QUANTITIES = ("pressure", "sig_xx", "sig_zz")


def set_in_class(text: str, header: str, lines: list[str]) -> str:
    """input_dp3D text with the keywords of the class '# HEADER:' replaced by LINES, which
    go after the class's comment lines, where dp3D reads its keywords (an empty class, as
    the release's closedie_viscoplast termination, gets them there too)."""
    out, state = [], "outside"      # outside, comments (after the header), keywords
    for raw in text.splitlines():
        s = raw.strip()
        if state == "comments" and not (s.startswith("#") and not s.endswith(":")):
            out.extend(lines)
            state = "keywords"
        if state == "keywords":
            if s.startswith("#") or not s or s.startswith("___"):
                state = "outside"
            else:
                continue
        out.append(raw)
        if s == f"# {header}:":
            state = "comments"
    if state == "comments":
        out.extend(lines)
    return "\n".join(out) + "\n"


def prepare(example: Path, work: Path, end_density: float | None,
            safe_dt_factor: float = 1.0, sets: tuple[tuple[str, list[str]], ...] = ()) -> Path:
    """A copy of the example in WORK: its termination density>=END_DENSITY, safe_dt times
    the factor, and the classes of SETS (header, lines) replaced."""
    if work.exists():
        shutil.rmtree(work)
    shutil.copytree(example, work)
    inp = work / "input_dp3D"
    text = inp.read_bytes().decode("latin-1")
    if end_density is not None:
        text = set_in_class(text, "simulation termination", [f"density>={end_density}"])
    for header, lines in sets:
        text = set_in_class(text, header, lines)
    if safe_dt_factor != 1.0:
        m = re.search(r"^safe_dt=(\S+)", text, re.M)
        value = float(m.group(1)) * safe_dt_factor
        text = text[:m.start(1)] + f"{value:.4E}" + text[m.end(1):]
    inp.write_bytes(text.encode("latin-1"))
    return work


def dp3d_executable(cores: int) -> str:
    """dp3D_seq on one core; dp3D_openMPn (n OpenMP threads) on n."""
    return "dp3D_seq" if cores == 1 else f"dp3D_openMP{cores}"


def run_dp3d(folder: Path, dp3d_dir: Path, cores: int = 1) -> float:
    (folder / "log").write_text("start\n")        # dp3D appends to an existing log
    t0 = time.perf_counter()
    # large_dens calls the voro++ of dp3D's folder
    env = dict(os.environ, PATH=f"{dp3d_dir}:{os.environ.get('PATH', '')}",
               OMP_NUM_THREADS=str(cores))
    exe = dp3d_dir / dp3d_executable(cores)
    subprocess.run(f"ulimit -s unlimited; exec {exe} > dp3d_screen.txt 2>&1",
                   shell=True, cwd=folder, check=True, env=env)
    return time.perf_counter() - t0


def run_dp3d_once(example: Path, folder: Path, dp3d_dir: Path, end_density: float | None,
                  reuse: bool, safe_dt_factor: float = 1.0,
                  sets: tuple[tuple[str, list[str]], ...] = ()) -> float:
    """dp3D_seq on a fresh copy, or, with reuse, the earlier run of WORK (its time kept in
    dp3d_seconds.txt beside its tstress)."""
    stamp = folder / "dp3d_seconds.txt"
    if reuse and stamp.exists():
        return float(stamp.read_text())
    seconds = run_dp3d(prepare(example, folder, end_density, safe_dt_factor, sets), dp3d_dir)
    stamp.write_text(f"{seconds:.3f}\n")
    return seconds


def run_lmp(case: Path, out: Path, cores: int = 1, time_step: str = "dp3d",
            mass_scaling: str | None = None, tangential_slip: str | None = None,
            object_slip: str | None = None, wall_affine: str | None = None,
            damping: str | None = None) -> float:
    """dp3d-lmp on CASE; a dynamics option left None is dp3d-lmp's default (dp3D's dynamics
    under large_dens, its own elsewhere: translators/dynamics.py)."""
    exe = Path(sys.executable).parent / "dp3d-lmp"
    t0 = time.perf_counter()
    env = dict(os.environ, OMP_NUM_THREADS="1")
    launch = [] if cores == 1 else [str(Path(sys.executable).parent / "mpirun"), "-np",
                                    str(cores)]
    given = {"--mass-scaling": mass_scaling, "--tangential-slip": tangential_slip,
             "--object-slip": object_slip, "--wall-affine": wall_affine, "--damping": damping}
    # dp3D 3.6's reading of eq. (6) (docs/contact_laws.md), dp3d-lmp's default, made explicit
    subprocess.run([*launch, str(exe), str(case), "--out", str(out), "--overwrite",
                    "--plastic-prefactor", "storakers", "--sigma-mixing", "storakers",
                    "--time-step", time_step,
                    *(w for k, v in given.items() if v is not None for w in (k, v))],
                   check=True, env=env, stdout=subprocess.DEVNULL)
    return time.perf_counter() - t0


def read_table(path: Path) -> dict[str, np.ndarray]:
    """A whitespace table with one header line; dp3D's 'C9pmean' becomes 'pmean'."""
    lines = [ln for ln in path.read_text(errors="replace").splitlines() if ln.strip()]
    names = [re.sub(r"^C\d+_?", "", n) for n in lines[0].split()]
    rows = []
    for ln in lines[1:]:
        try:
            rows.append([float(v) for v in ln.split()[:len(names)]])
        except ValueError:
            continue
    data = np.array(rows)
    return {n: data[:, k] for k, n in enumerate(names)}


def dp3d_curves(folder: Path) -> dict[str, np.ndarray]:
    """dp3D's tstress in MPa, compression negative, p positive in compression."""
    t = read_table(folder / "tstress")
    z = read_table(folder / "zave")
    return {"density": t["rou"], "pressure": t["pmean"], "sig_xx": t["sigxx"],
            "sig_zz": t["sigzz"], "z_density": z["rou"], "z": z["zaver"]}


def lmp_curves(folder: Path) -> dict[str, np.ndarray]:
    """dp3d-lmp's tstress (Pa) in the same units as dp3D's (MPa)."""
    t = read_table(folder / "tstress")
    z = read_table(folder / "zave")
    return {"density": t["density"], "pressure": t["pressure"] * 1e-6,
            "sig_xx": t["sig_xx"] * 1e-6, "sig_zz": t["sig_zz"] * 1e-6,
            "z_density": z["density"], "z": z["z_mean"]}


def on_grid(curve: dict[str, np.ndarray], key: str, grid: np.ndarray,
            density_key: str = "density") -> np.ndarray:
    rho, y = curve[density_key], curve[key]
    order = np.argsort(rho, kind="stable")
    return np.interp(grid, rho[order], y[order])


def unloads(curve: dict) -> bool:
    """An unloading (unl_rel): the density falls over the run."""
    return bool(curve["density"][-1] < curve["density"][0])


def differences(ref: dict, other: dict, grid: np.ndarray) -> dict[str, tuple[float, float]]:
    """Relative RMS and largest difference of each quantity to the reference's, and Z's
    absolute ones. On an unloading, whose stresses fall to near zero, relative to the
    reference's largest value on the grid (its start), not to the value there."""
    out = {}
    for q in QUANTITIES:
        a, b = on_grid(ref, q, grid), on_grid(other, q, grid)
        scale = np.full_like(a, np.abs(a).max()) if unloads(ref) else np.abs(a)
        rel = (b - a) / np.maximum(scale, 1e-12)
        out[q] = (float(np.sqrt(np.mean(rel ** 2))), float(np.max(np.abs(rel))))
    a, b = on_grid(ref, "z", grid, "z_density"), on_grid(other, "z", grid, "z_density")
    out["Z"] = (float(np.sqrt(np.mean((b - a) ** 2))), float(np.max(np.abs(b - a))))
    return out


def common_grid(*curves: dict, points: int = 60) -> np.ndarray:
    lo = max(float(c["density"].min()) for c in curves)
    hi = min(float(c["density"].max()) for c in curves)
    lo += 0.02 * (hi - lo)           # past the first rows, where p is near zero
    return np.linspace(lo, hi, points)


def plot(name: str, dp3d: dict, lmp: dict, target: Path) -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6.4, 4.6))
    for q, colour in zip(QUANTITIES, ("k", "tab:blue", "tab:red"), strict=True):
        sign = 1.0 if q == "pressure" else -1.0
        label = "p" if q == "pressure" else f"-{q.replace('sig_', 'sigma_')}"
        ax.plot(dp3d["density"], sign * dp3d[q], "-", color=colour, lw=2.2, alpha=0.45,
                label=f"{label} dp3D 3.6")
        ax.plot(lmp["density"], sign * lmp[q], "--", color=colour, lw=1.2,
                label=f"{label} dp3d-lmp")
    ax.set_xlabel("relative density")
    ax.set_ylabel("stress (MPa, compression positive)")
    ax.set_title(f"{name}: dp3D 3.6 (thick) and dp3d-lmp (dashed)")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(target, dpi=110)
    plt.close(fig)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("examples_dir", type=Path)
    ap.add_argument("dp3d_dir", type=Path)
    ap.add_argument("--examples", nargs="+", default=list(DEFAULT_EXAMPLES))
    ap.add_argument("--end-density", type=float, default=None)
    ap.add_argument("--noise", action="store_true", help="also dp3D at half its safe_dt")
    ap.add_argument("--work", type=Path, default=Path("compare_dp3d_work"))
    ap.add_argument("--write-doc", action="store_true")
    ap.add_argument("--cores", type=int, default=1,
                    help="also time dp3D_openMPn against mpirun -np n dp3d-lmp (n > 1)")
    ap.add_argument("--time-step", choices=("dp3d", "rayleigh"), default="dp3d",
                    help="dp3d-lmp's --time-step")
    ap.add_argument("--mass-scaling", choices=("pressure", "fixed", "dp3d"), default=None,
                    help="dp3d-lmp's --mass-scaling (its default if not given)")
    ap.add_argument("--tangential-slip", default=None,
                    help="dp3d-lmp's --tangential-slip (its default if not given)")
    ap.add_argument("--object-slip", default=None,
                    help="dp3d-lmp's --object-slip (its default if not given)")
    ap.add_argument("--wall-affine", default=None,
                    help="dp3d-lmp's --wall-affine (its default if not given)")
    ap.add_argument("--damping", choices=("cundall", "dp3d"), default=None,
                    help="dp3d-lmp's --damping (its default if not given)")
    ap.add_argument("--set", action="append", default=[], metavar="CLASS=LINES",
                    help="replace the keywords of '# CLASS:' in both copies by LINES (';' "
                         "between lines), e.g. 'general key words=none'")
    ap.add_argument("--reuse-dp3d", action="store_true",
                    help="reuse the dp3D runs of an earlier call with the same WORK")
    args = ap.parse_args()
    sets = tuple((c.split("=", 1)[0], c.split("=", 1)[1].split(";")) for c in args.set)
    sys.path.insert(0, str(HERE))
    from machine import describe

    rows, times, parallel = [], [], []
    for name in args.examples:
        example = args.examples_dir / name
        base = args.work.resolve() / name
        dp3d_case = base / "dp3d"
        t_dp3d = run_dp3d_once(example, dp3d_case, args.dp3d_dir, args.end_density,
                               args.reuse_dp3d, sets=sets)
        lmp_case = prepare(example, base / "case", args.end_density, sets=sets)
        t_lmp = run_lmp(lmp_case, base / "lmp", time_step=args.time_step,
                        mass_scaling=args.mass_scaling, tangential_slip=args.tangential_slip,
                        object_slip=args.object_slip, wall_affine=args.wall_affine,
                        damping=args.damping)
        ref, ours = dp3d_curves(dp3d_case), lmp_curves(base / "lmp")
        curves = [ref, ours]
        noise = None
        if args.noise:
            half = base / "dp3d_half_dt"
            run_dp3d_once(example, half, args.dp3d_dir, args.end_density, args.reuse_dp3d, 0.5,
                          sets)
            noise = dp3d_curves(half)
            curves.append(noise)
        grid = common_grid(*curves)
        diff = differences(ref, ours, grid)
        floor = differences(ref, noise, grid) if noise is not None else None
        rows.append((name, grid, diff, floor))
        times.append((name, t_dp3d, t_lmp))
        if args.cores > 1:     # the same runs on n cores, timed only (results in WORK)
            n = args.cores
            t_dp3d_n = run_dp3d(prepare(example, base / f"dp3d_{n}", args.end_density,
                                        sets=sets), args.dp3d_dir, n)
            t_lmp_n = run_lmp(prepare(example, base / f"case_{n}", args.end_density, sets=sets),
                              base / f"lmp_{n}", n, args.time_step, args.mass_scaling,
                              args.tangential_slip, args.object_slip, args.wall_affine,
                              args.damping)
            parallel.append((name, n, t_dp3d_n, t_lmp_n))
            print(f"{name:18s} wall time on {n} cores: {dp3d_executable(n)} {t_dp3d_n:.1f} s, "
                  f"mpirun -np {n} dp3d-lmp {t_lmp_n:.1f} s (ratio {t_dp3d_n / t_lmp_n:.2f})")
        if args.write_doc:
            plot(name, ref, ours, ROOT / "docs" / f"dp3d_comparison_{name}.png")
        for q, (rms, worst) in diff.items():
            extra = f"   noise floor {floor[q][0]:.4f} / {floor[q][1]:.4f}" if floor else ""
            print(f"{name:18s} {q:9s} RMS {rms:.4f}  max {worst:.4f}{extra}")
        print(f"{name:18s} wall time: dp3D_seq {t_dp3d:.1f} s, dp3d-lmp {t_lmp:.1f} s "
              f"(ratio {t_dp3d / t_lmp:.2f})")
    if args.write_doc:
        write_doc(rows, times, args, describe(), parallel)


def write_doc(rows, times, args, machine: str, parallel=()) -> None:
    end = f"density>={args.end_density}" if args.end_density else "the example's own end"
    out = [
        "# dp3D 3.6 and dp3d-lmp side by side",
        "",
        f"Written by `python benchmarks/compare_dp3d.py EXAMPLES_DIR DP3D_DIR --examples "
        f"{' '.join(args.examples)}" + (f" --end-density {args.end_density}"
                                        if args.end_density else "")
        + (" --noise" if args.noise else "") + " --write-doc` on "
        f"{time.strftime('%Y-%m-%d')} ({machine}). Each example of dp3D's public release "
        f"(dp3D 3.6) runs unchanged from a copy of its folder, to {end}, in `dp3D_seq` and in "
        "`dp3d-lmp --plastic-prefactor storakers --sigma-mixing storakers` (dp3D's eq. 6). "
        "Differences are relative to dp3D's value at the same "
        "density (RMS and largest over a grid of 60 densities between the first few rows "
        "and the end); Z is the mean coordination (absolute difference).",
        "",
        "| example | quantity | RMS | largest | dp3D at half its time step: RMS | largest |",
        "|---|---|---|---|---|---|",
    ]
    for name, grid, diff, floor in rows:
        for q, (rms, worst) in diff.items():
            f = floor[q] if floor else None
            fmt = "{:.4f}" if q == "Z" else "{:.2%}"
            out.append(f"| {name} ({grid[0]:.4f}-{grid[-1]:.4f}) | {q} | {fmt.format(rms)} | "
                       f"{fmt.format(worst)} | "
                       + (f"{fmt.format(f[0])} | {fmt.format(f[1])} |" if f else "- | - |"))
    out += ["", "## Wall time (one core each)", "",
            "| example | dp3D_seq (s) | dp3d-lmp (s) | dp3D / dp3d-lmp |", "|---|---|---|---|"]
    for name, a, b in times:
        out.append(f"| {name} | {a:.1f} | {b:.1f} | {a / b:.2f} |")
    if parallel:
        out += ["", "## Wall time on several cores", "",
                "| example | cores | dp3D_openMPn (s) | mpirun -np n dp3d-lmp (s) | dp3D / "
                "dp3d-lmp | dp3D's speed-up | dp3d-lmp's speed-up |",
                "|---|---|---|---|---|---|---|"]
        one = {name: (a, b) for name, a, b in times}
        for name, n, a, b in parallel:
            out.append(f"| {name} | {n} | {a:.1f} | {b:.1f} | {a / b:.2f} | "
                       f"{one[name][0] / a:.2f} | {one[name][1] / b:.2f} |")
    out += [""] + [f"![{name}](dp3d_comparison_{name}.png)" for name, *_ in rows] + [""]
    out += ["The contact laws one by one, on a chain of four spheres: "
            "docs/dp3d_laws_side_by_side.md (benchmarks/compare_dp3d_chain.py).", ""]
    (ROOT / "docs" / "dp3d_comparison.md").write_text("\n".join(out))


if __name__ == "__main__":
    main()
