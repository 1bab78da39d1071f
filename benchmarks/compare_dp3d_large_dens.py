"""Both halves of the guide's Fig. 10 (2.7, large_dens) in dp3D 3.6 and in dp3d-lmp.

    python benchmarks/compare_dp3d_large_dens.py RELEASE [--particles 300 | --release-packing]
        [--end-density 0.90] [--work DIR] [--png FILE] [--object-slip particle]
        [--wall-affine no] [--tangential-slip whole] [--damping dp3d] [--mass-scaling dp3d]
        [--reuse-dp3d] [--noise] [--quarter-step] [--rate-noise]

RELEASE is a checkout of dp3D's public release (its dp3D/ and dp3D_examples/ folders). The
release's large_dens input_dp3D is copied (never written to) and edited in the copy: our
packing (examples/large_dens/make_coord.py with --particles spheres, and its Voronoi
densities; with --release-packing the release's own p4kpartp5, 4000 spheres, and its
p4kpartp5_voronoi_dens), the termination density>=END (the release's termination class is
empty, which dp3D refuses), an output row every 0.005 of density, and safe_dt=0.1 for
fixed_dt=0.05 in both codes (dp3d-lmp's mass upscaling makes 0.05 s far from quasi-static).
"without" is the same case without large_dens (and sig_N = 0). Each case runs in dp3D_seq
and in dp3d-lmp (its defaults); prints the RMS and largest relative differences of sigma_zz
(the top piston's) and sigma_xx (the cylinder's) over a density grid, the wall times, and
writes a PNG of the four curves. --noise also runs dp3D at half its safe_dt, --rate-noise at
a tenth of its strain rates (ten times its steps), and prints their differences to dp3D's
run on the same grid: dp3D's own noise floor, and how far its run is from quasi-static.
--quarter-step runs dp3D at a quarter of its safe_dt too. dp3D's error in its step is of
the first order (benchmarks/large_dens_slopes.py), so with the half step it also prints
Richardson's extrapolation to a zero step, 2 D(dt/2) - D(dt); dp3d-lmp is compared with
each of these dp3D runs.

dp3D 3.6's tstress holds Love's stress of the particles (its log: "stress calculated from
BC as x: particle y: particle z: plane"), not the stress_ref objects' stresses, which it
writes to its `object` file; dp3d-lmp's tstress holds the objects' (guide 4.5). So the
walls are compared with the walls: dp3D's top piston (object 2, 2sigz) and cylinder
(object 1, 1sigrr) from its `object` file; dp3D's Love's stress is printed beside them.
"""

from __future__ import annotations

import argparse
import re
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
sys.path.insert(0, str(HERE))
from compare_dp3d import (  # noqa: E402
    common_grid,
    dp3d_curves,
    lmp_curves,
    on_grid,
    run_dp3d,
    run_lmp,
    set_in_class,
)


def dp3d_wall_curves(folder: Path) -> dict[str, np.ndarray]:
    """The top piston's axial and the cylinder's radial stress from dp3D's object file
    (MPa, compression positive there), in tstress's sign (tension positive)."""
    lines = (folder / "object").read_text().splitlines()
    head = lines[0].split()
    rows = np.array([[float(v) for v in ln.split()] for ln in lines[1:] if ln.strip()])
    return {"density": rows[:, head.index("rou")], "sig_zz": -rows[:, head.index("2sigz(MPa)")],
            "sig_xx": -rows[:, head.index("1sigrrMPa)")]}


def make_case(folder: Path, release: Path, particles: int, end: float, large_dens: bool,
              release_packing: bool = False) -> None:
    folder.mkdir(parents=True)
    example = release / "dp3D_examples" / "large_dens"
    if release_packing:      # the release's own packing and its densities (copies)
        shutil.copy(example / "p4kpartp5", folder / "pack")
        shutil.copy(example / "p4kpartp5_voronoi_dens", folder / "pack_voronoi_dens")
    else:
        subprocess.run([sys.executable, str(ROOT / "examples" / "large_dens" / "make_coord.py"),
                        str(particles), "pack"], cwd=folder, check=True, capture_output=True)
        subprocess.run([str(Path(sys.executable).parent / "dp3d-lmp"), "voronoi",
                        str(folder / "pack")], check=True, capture_output=True)
        dens = folder / "pack_voronoi_dens"     # dp3D's layout: no header line
        dens.write_text("".join(ln + "\n" for ln in dens.read_text().splitlines()
                                if not ln.startswith("#")))
    text = (example / "input_dp3D").read_bytes().decode("latin-1")
    text = set_in_class(text, "coordinate file", ["pack"])
    text = set_in_class(text, "simulation termination", [f"density>={end}"])
    text = set_in_class(text, "writing output files", ["density=0.005"])
    text = text.replace("fixed_dt=0.05", "safe_dt=0.1000E+00")
    if not large_dens:
        text = "\n".join(ln for ln in text.splitlines() if ln.strip() != "large_dens") + "\n"
        text = text.replace("sig_N(1,1)=5.E+09", "sig_N(1,1)=0.")
    (folder / "input_dp3D").write_bytes(text.encode("latin-1"))


def dp3d_variant(src: Path, folder: Path, safe_dt_factor: float = 1.0,
                 rate_factor: float = 1.0) -> Path:
    """A copy of the case SRC in FOLDER with safe_dt and the three strain rates scaled."""
    shutil.copytree(src, folder)
    path = folder / "input_dp3D"
    text = path.read_bytes().decode("latin-1")

    def scaled(factor: float):
        return lambda m: f"{m.group(1)}{float(m.group(2)) * factor:.4E}"
    text = re.sub(r"^(safe_dt=)(\S+)$", scaled(safe_dt_factor), text, flags=re.M)
    text = re.sub(r"^(eps[xyz]dot=)(\S+)$", scaled(rate_factor), text, flags=re.M)
    path.write_bytes(text.encode("latin-1"))
    return folder


def relative_differences(ref: dict[str, np.ndarray], other: dict[str, np.ndarray]
                         ) -> tuple[np.ndarray, dict[str, np.ndarray]]:
    """The density grid past the loose gas, and the relative differences of the walls'
    sigma_zz and sigma_xx of OTHER to REF on it."""
    grid = common_grid(ref, other)
    grid = grid[grid > grid[0] + 0.25 * (grid[-1] - grid[0])]
    rel = {}
    for q in ("sig_zz", "sig_xx"):
        x = on_grid(ref, q, grid)
        rel[q] = (on_grid(other, q, grid) - x) / np.maximum(np.abs(x), 1e-12)
    return grid, rel


def wall_differences(ref: dict[str, np.ndarray], other: dict[str, np.ndarray]) -> str:
    """RMS and largest relative differences of the walls' sigma_zz and sigma_xx past the
    loose gas (the grid of the comparison)."""
    grid, rel = relative_differences(ref, other)
    return f"{grid[0]:.3f}-{grid[-1]:.3f}: " + "; ".join(
        f"{q} RMS {np.sqrt(np.mean(r ** 2)):.2%}, largest {np.max(np.abs(r)):.2%}"
        for q, r in rel.items())


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("release", type=Path)
    ap.add_argument("--particles", type=int, default=300)
    ap.add_argument("--release-packing", action="store_true",
                    help="the release's own 4000-particle p4kpartp5 instead of ours")
    ap.add_argument("--end-density", type=float, default=0.90)
    ap.add_argument("--work", type=Path, default=Path("/tmp/compare_dp3d_large_dens"))
    ap.add_argument("--png", type=Path)
    ap.add_argument("--cases", default="with,without",
                    help="which halves to run (comma-separated); the PNG also shows a half "
                         "run earlier in the same --work folder")
    ap.add_argument("--object-slip", default=None,
                    help="dp3d-lmp's --object-slip (its default if not given)")
    ap.add_argument("--wall-affine", default=None,
                    help="dp3d-lmp's --wall-affine (its default if not given)")
    ap.add_argument("--tangential-slip", default=None,
                    help="dp3d-lmp's --tangential-slip (its default if not given)")
    ap.add_argument("--damping", default=None,
                    help="dp3d-lmp's --damping (its default if not given)")
    ap.add_argument("--mass-scaling", default=None,
                    help="dp3d-lmp's --mass-scaling (its default if not given)")
    ap.add_argument("--noise", action="store_true",
                    help="also run dp3D at half its safe_dt: its own noise floor")
    ap.add_argument("--quarter-step", action="store_true",
                    help="also run dp3D at a quarter of its safe_dt")
    ap.add_argument("--rate-noise", action="store_true",
                    help="also run dp3D at a tenth of its strain rates (ten times its steps)")
    ap.add_argument("--reuse-dp3d", action="store_true",
                    help="keep the dp3D runs (and cases) an earlier call left in WORK; rerun "
                         "dp3d-lmp only")
    a = ap.parse_args()
    cases = [c for c in a.cases.split(",") if c]
    if not set(cases) <= {"with", "without"}:
        ap.error(f"--cases takes with and/or without, not {a.cases!r}")
    def reused(case: str) -> bool:
        return a.reuse_dp3d and (a.work / case / "dp3d" / "object").exists()

    for case in cases:
        if reused(case):
            shutil.rmtree(a.work / case / "lmp", ignore_errors=True)
        elif (a.work / case).exists():
            shutil.rmtree(a.work / case)
    curves = {}
    noise: dict[tuple[str, str], dict[str, np.ndarray]] = {}   # dp3D's own variants
    for case, with_ld in (("with", True), ("without", False)):
        if case not in cases:
            if (a.work / case / "lmp" / "tstress").exists():   # an earlier run's half
                curves[case] = (dp3d_wall_curves(a.work / case / "dp3d"),
                                lmp_curves(a.work / case / "lmp"))
            continue
        src = a.work / case / "src"
        stamp = a.work / case / "dp3d_seconds.txt"
        if reused(case):
            t_dp3d = float(stamp.read_text()) if stamp.exists() else float("nan")
        else:
            make_case(src, a.release, a.particles, a.end_density, with_ld, a.release_packing)
            shutil.copytree(src, a.work / case / "dp3d")
            t_dp3d = run_dp3d(a.work / case / "dp3d", a.release / "dp3D")
            stamp.write_text(f"{t_dp3d:.3f}\n")
        t_lmp = run_lmp(src, a.work / case / "lmp", object_slip=a.object_slip,
                        wall_affine=a.wall_affine, tangential_slip=a.tangential_slip,
                        damping=a.damping, mass_scaling=a.mass_scaling)
        variants = [("half_safe_dt", 0.5, 1.0)] if a.noise else []
        variants += [("quarter_safe_dt", 0.25, 1.0)] if a.quarter_step else []
        variants += [("tenth_rate", 1.0, 0.1)] if a.rate_noise else []
        for name, dt_factor, rate_factor in variants:
            folder = a.work / case / f"dp3d_{name}"
            if not (a.reuse_dp3d and (folder / "object").exists()):
                shutil.rmtree(folder, ignore_errors=True)
                run_dp3d(dp3d_variant(src, folder, dt_factor, rate_factor),
                         a.release / "dp3D")
            noise[(case, name)] = dp3d_wall_curves(folder)
            print(f"{case:8s} dp3D {name} against dp3D, "
                  + wall_differences(dp3d_wall_curves(a.work / case / "dp3d"),
                                     noise[(case, name)]))
        love = dp3d_curves(a.work / case / "dp3d")
        ref, ours = dp3d_wall_curves(a.work / case / "dp3d"), lmp_curves(a.work / case / "lmp")
        if (case, "half_safe_dt") in noise:      # a first-order error: 2 D(dt/2) - D(dt)
            half = noise[(case, "half_safe_dt")]
            noise[(case, "zero_step")] = {"density": ref["density"], **{
                q: 2.0 * np.interp(ref["density"], half["density"], half[q]) - ref[q]
                for q in ("sig_zz", "sig_xx")}}
        for (c, name), other in noise.items():
            if c == case:
                print(f"{case:8s} dp3d-lmp against dp3D {name}, "
                      + wall_differences(other, ours))
        if (case, "quarter_safe_dt") in noise and (case, "zero_step") in noise:
            print(f"{case:8s} dp3D zero_step against dp3D quarter_safe_dt, "
                  + wall_differences(noise[(case, "quarter_safe_dt")],
                                     noise[(case, "zero_step")]))
        curves[case] = (ref, ours)
        grid, rels = relative_differences(ref, ours)
        for q, rel in rels.items():
            x, y = on_grid(ref, q, grid), on_grid(ours, q, grid)
            rms = float(np.sqrt(np.mean(rel ** 2)))
            print(f"{case:8s} {q}: {grid[0]:.3f}-{grid[-1]:.3f}: RMS {rms:.2%}, largest "
                  f"{np.max(np.abs(rel)):.2%}; at {grid[-1]:.3f}: dp3D {x[-1]:.1f} MPa, "
                  f"dp3d-lmp {y[-1]:.1f} MPa (dp3D's Love's stress "
                  f"{on_grid(love, q, grid)[-1]:.1f} MPa)")
        print(f"{case:8s} wall time: dp3D_seq {t_dp3d:.1f} s, dp3d-lmp {t_lmp:.1f} s")
    if a.png:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        fig, ax = plt.subplots(figsize=(6.4, 4.6))
        for case, colour in (("with", "tab:red"), ("without", "tab:blue")):
            if case not in curves:
                continue
            ref, ours = curves[case]
            for q, style in (("sig_zz", "-"), ("sig_xx", ":")):
                ax.plot(ref["density"], -ref[q], style, color=colour, lw=2.4, alpha=0.4,
                        label=f"-{q} {case} large_dens, dp3D 3.6")
                ax.plot(ours["density"], -ours[q], style, color=colour, lw=1.1,
                        label=f"-{q} {case} large_dens, dp3d-lmp")
                for (c, name), other in noise.items():
                    if c == case:
                        ax.plot(other["density"], -other[q], style, lw=0.9,
                                color={"tenth_rate": "tab:green", "quarter_safe_dt": "tab:purple",
                                       "zero_step": "black"}.get(name, "tab:gray"),
                                label=f"-{q} {case} large_dens, dp3D at {name}")
        ax.set_xlabel("relative density")
        ax.set_ylabel("stress (MPa, compression positive)")
        n = 4000 if a.release_packing else a.particles
        ax.set_title(f"guide Fig. 10, {n} particles: dp3D 3.6 (thick), dp3d-lmp (thin)")
        ax.legend(fontsize=7)
        ax.grid(alpha=0.3)
        fig.tight_layout()
        fig.savefig(a.png, dpi=110)
        print(f"wrote {a.png}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
