"""dp3D 3.6's large_dens contacts in its own run, against the law dp3d-lmp computes.

    python benchmarks/large_dens_slopes.py RELEASE --work DIR [--end 0.62]
        [--safe-dt-factors 1 0.5 0.25] [--reuse]

Runs dp3D_seq (RELEASE/dp3D) on the release's large_dens case (its 4000 particles in a
cylinder between two pistons, from 0.50) to --end, writing a _coord and a _histc every 0.01
of density, once for each factor of its safe_dt. Between two consecutive _histc files, a
contact that was loading plastically in both (its overlap C4 at its largest, C5 h1) and
whose h1 grew by 5 % or more gives dp3D's slope dN1/d(h1) (C31 N1, compression negative,
in uN; lengths in mm). The law's slope over the same h1 (the mean over the interval) is
that of guide eq. (14), k S with S = 2 sigma* R* (S1 + S2) of eqs. (15)-(18), written here
from the guide's equations as dp3d-lmp reads them (an independent reading, as the tests'
is: the plugin's is lammps_plugins/laws/large_dens.h): R* the file's C40 rpeq, rho the mean local
density of the two particles over the interval (the mean of the `density` column of the
_coord files at its two ends) and rho0 theirs in the packing's _voronoi_dens; against an
object the particle meets its mirror image (R*/2 and 2 delta), with its own densities.
The parameters are those of dp3d-lmp's translation of the same case (its pair_coeff
lines). Only contacts that the bond stiffness K = 2 E* f a (f >= 1, eq. 20) cannot cap are
kept (k S < 2 E* a), so that the law's slope is k S itself. Prints, per interval, dp3D's
time step and the median (and quartiles) of dp3D's slope over the law's, for the
cylinder, the two pistons and the particle pairs.
"""

from __future__ import annotations

import argparse
import math
import subprocess
import sys
from pathlib import Path

import numpy as np

from dp3d_lmp.translators.coordfile import read_coord
from dp3d_lmp.translators.histc import read_histc

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
from compare_dp3d import read_table, run_dp3d, set_in_class  # noqa: E402
from compare_dp3d_large_dens import dp3d_variant, make_case  # noqa: E402


def law_parameters(case: Path) -> dict[tuple[int, int], list[float]]:
    """E*, sigma*, alpha1, beta1, gamma1, delta1, alpha2, d1 and k of each type pair of
    dp3d-lmp's translation of CASE (type 1: the objects' material 0; 2: the particles')."""
    subprocess.run([str(Path(sys.executable).parent / "dp3d-lmp"), "translate", str(case)],
                   check=True, capture_output=True)
    out = {}
    for line in (case / "lammps" / "case.lmp").read_text().splitlines():
        t = line.split()
        if t[:1] == ["pair_coeff"] and "large_dens" in t:
            e = float(t[t.index("hertz") + 1])
            ld = [float(v) for v in t[t.index("large_dens") + 1:][:11]]
            # sigma*, alpha1..alpha2, d1 and k (M, sigma_N and nu_factor play no part here)
            out[(int(t[1]), int(t[2]))] = [e, ld[0], *ld[2:7], ld[7], ld[9]]
    return out


def law_slope(p: list[float], rstar: float, delta: float, rho: float, rho0: float,
              mirror: bool) -> tuple[float, float]:
    """k S of eqs. (14)-(18) (N/m; SI), and 2 E* a, the least bond stiffness of eq. (20)."""
    _, sigma, a1, b1, g1, d1c, a2, d1, k = p
    a = math.sqrt(2.0 * rstar * delta)
    r, d = (0.5 * rstar, 2.0 * delta) if mirror else (rstar, delta)
    x = d / (2.0 * r)
    s1 = a1 * math.exp(b1 * x) + g1 * math.exp(-d1c * x)                  # eq. (17)
    s2 = a2 * max(0.0, rho - rho0) ** 2 / (d1 - rho)                       # eq. (18)
    return k * 2.0 * sigma * r * (s1 + s2), 2.0 * p[0] * a


def loading_state(path: Path, n_particles: int, n_objects: int
                  ) -> dict[tuple[int, int], tuple[float, ...]]:
    """Each touching contact of a dp3D _histc: its overlap C4, h1 (C5), N1 (N, repulsive
    positive; C31) as the project's reader gives them (lengths in mm), and dp3D's R*
    (C40rpeq, mm), which that reader does not keep."""
    rows = read_histc(path, n_particles, n_objects, "mm")
    lines = path.read_text(encoding="latin-1").splitlines()
    k = lines[1].split().index("C40rpeq")
    rstar = {(int(t[0]), int(t[1])): float(t[k]) for t in map(str.split, lines[2:]) if t}
    return {(r.i, r.j): (r.delta, r.delta_max, r.n1, rstar[(r.i, r.j)]) for r in rows}


def local_densities(path: Path) -> np.ndarray:
    """The 'density' column of a dp3D 3.6 _coord (the last tessellation's)."""
    return np.array(read_coord(path).column("density"))


def time_steps(folder: Path) -> dict[int, float]:
    """dp3D's step at each of its _coord files: tstress's C27dt(s) on the row nearest the
    density its log gives before the file's notice ('relative density=  0.510030')."""
    table = read_table(folder / "tstress")
    rho, dt = table["rou"], table["dt(s)"]
    out, density = {}, float("nan")
    for line in (folder / "log").read_text(encoding="latin-1").splitlines():
        if line.strip().startswith("relative density="):
            density = float(line.split("=")[1])
        elif "writing coord file" in line:
            number = int(line.split("_coord")[1].split()[0])
            out[number] = float(dt[np.argmin(np.abs(rho - density))])
    return out


def slopes(folder: Path, params: dict, n_particles: int, n_objects: int) -> list[tuple]:
    rho0 = np.array([float(ln.split()[1]) for ln in
                     (folder / "pack_voronoi_dens").read_text().splitlines() if ln.strip()])
    cylinder = n_particles + 1
    files = sorted(folder.glob("_[0-9][0-9][0-9][0-9]_histc"))
    out = []
    for a, b in zip(files, files[1:], strict=False):
        before = loading_state(a, n_particles, n_objects)
        after = loading_state(b, n_particles, n_objects)
        # the local densities over the interval: the mean of its two ends' (they change
        # between two _histc files, most near the pistons)
        rho = 0.5 * (local_densities(folder / f"_coord{a.name[1:5]}")
                     + local_densities(folder / f"_coord{b.name[1:5]}"))
        ratios: dict[str, list[float]] = {"cylinder": [], "pistons": [], "pairs": []}
        capped = 0
        for key, (d_a, h_a, n1_a, _) in before.items():
            if key not in after:
                continue
            d_b, h_b, n1_b, rstar = after[key]
            if not (d_a >= h_a > 0.0 and d_b >= h_b and h_b > 1.05 * h_a):
                continue
            measured = (n1_b - n1_a) / ((h_b - h_a) * 1e-3)      # N/m
            i, j = key[0] - 1, key[1] - 1
            obj = key[1] > n_particles
            r, r0 = (rho[i], rho0[i]) if obj else (0.5 * (rho[i] + rho[j]),
                                                   0.5 * (rho0[i] + rho0[j]))
            grid = np.linspace(h_a, h_b, 21) * 1e-3
            ks, least_k = zip(*(law_slope(params[(1, 2) if obj else (2, 2)], rstar * 1e-3,
                                          x, r, r0, obj) for x in grid), strict=True)
            if max(ks) >= min(least_k):
                capped += 1
                continue
            group = "pairs" if not obj else ("cylinder" if key[1] == cylinder else "pistons")
            ratios[group].append(measured / float(np.mean(ks)))
        cells = []
        for group in ("cylinder", "pistons", "pairs"):
            v = np.array(ratios[group])
            cells.append(f"{len(v):5d} {np.median(v):.3f} ({np.percentile(v, 25):.3f}-"
                         f"{np.percentile(v, 75):.3f})" if len(v) else "-")
        out.append((a.name[1:5], b.name[1:5], cells, capped))
    return out


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("release", type=Path)
    ap.add_argument("--work", type=Path, required=True)
    ap.add_argument("--end", type=float, default=0.62)
    ap.add_argument("--safe-dt-factors", type=float, nargs="+", default=[1.0, 0.5, 0.25])
    ap.add_argument("--reuse", action="store_true", help="keep dp3D runs already in WORK")
    args = ap.parse_args()
    dp3d_dir = args.release / "dp3D"
    src = args.work / "src"
    if not src.exists():
        make_case(src, args.release, 4000, args.end, True, release_packing=True)
        path = src / "input_dp3D"
        text = path.read_bytes().decode("latin-1")
        for header in ("writing coordinate files", "writing contact history files"):
            text = set_in_class(text, header, ["density=0.01"])
        path.write_bytes(text.encode("latin-1"))
    params = law_parameters(src)
    packing = read_coord(src / "pack")
    n_particles, n_objects = packing.n_particles, len(packing.objects)
    for factor in args.safe_dt_factors:
        folder = args.work / f"dp3d_safe_dt_x{factor:g}"
        if not (args.reuse and (folder / "tstress").exists()):
            if folder.exists():
                raise SystemExit(f"{folder} exists: remove it or give --reuse")
            seconds = run_dp3d(dp3d_variant(src, folder, safe_dt_factor=factor), dp3d_dir)
            print(f"dp3D_seq at {factor:g} x safe_dt: {seconds:.0f} s")
        steps = time_steps(folder)
        print(f"\ndp3D at {factor:g} x its safe_dt: dp3D's slope dN1/dh1 over the law's, "
              "median (quartiles), contacts loading in both files")
        print("_histc | dp3D's dt (s) | cylinder | pistons | particle pairs | left out "
              "(K may cap)")
        for a, b, cells, capped in slopes(folder, params, n_particles, n_objects):
            print(f"{a}-{b} | {steps.get(int(b), float('nan')):.3f} | " + " | ".join(cells)
                  + f" | {capped}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
