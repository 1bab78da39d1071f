"""What the refresh interval of the local densities costs under large_dens (guide 2.7):
the 200-sphere compaction of tests/test_stability.py (examples/elastic_compaction's gas,
isostatic, d1 = 1, test Harthong coefficients) to a relative density of 0.90, with the
tessellation redone each time the volume has changed by REFRESH_STRAIN in |ln(V/V_last)|
(dp3D 3.6's rule, with its 5e-3). Records the wall time, the number of
tessellations, and the deviation of the pressure-density curve from the run that
refreshes most often; regenerates docs/large_dens_refresh.md.

    python benchmarks/large_dens_refresh.py [--write-doc]
"""

from __future__ import annotations

import argparse
import platform
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
BIN = Path(sys.executable).parent
STRAINS = (3e-4, 1e-3, 3e-3, 5e-3, 1e-2)     # the first is the reference
TARGET = 0.90
COEFFICIENTS = ("# test values, not Harthong et al.'s\nalpha1=6.7\nbeta1=0.\ngamma1=0.\n"
                "delta1=0.\nalpha2=20.\n")


def make_case(folder: Path) -> Path:
    case = folder / "case"
    shutil.copytree(ROOT / "examples" / "elastic_compaction", case,
                    ignore=shutil.ignore_patterns("output", "lammps"))
    p = case / "input_dp3D"
    text = p.read_text()
    for a, b in (("\njamming\n", "\nelasto_plasticity\n"),
                 ("# constant_velocity gravity thermal\nnone",
                  "# constant_velocity gravity thermal\nlarge_dens=1."),
                 ("density>=0.6700E+00", f"density>={TARGET:.4E}"),
                 ("E(1)=0.2000E+12", "E(1)=0.1200E+12"),
                 ("poisson(1)=0.3000E+00", "poisson(1)=0.3400E+00"),
                 ("# friction parameters:", "# plastic parameters (Pa for stress):\n"
                  "sigy(1)=0.1000E+09\nMstrain=0.\n\n# bond strength in tension (Pa):\n"
                  "sig_N(1,1)=0.5000E+09\n\n# friction parameters:")):
        assert a in text, a
        text = text.replace(a, b)
    p.write_text(text)
    (case / "harthong_coefficients").write_text(COEFFICIENTS)
    subprocess.run([str(BIN / "dp3d-lmp"), "voronoi", str(case / "gas200")], check=True,
                   capture_output=True)
    return case


def run(case: Path, strain: float) -> tuple[float, int, np.ndarray, np.ndarray]:
    """Runs in a fresh process with the module's REFRESH_STRAIN set to strain."""
    code = ("import sys\nimport dp3d_lmp.translators.large_dens as ld\n"
            f"ld.REFRESH_STRAIN = {strain!r}\nfrom dp3d_lmp.cli import main\n"
            f"sys.exit(main([{str(case)!r}, '--overwrite']))\n")
    t0 = time.perf_counter()
    subprocess.run([sys.executable, "-c", code], check=True, capture_output=True)
    wall = time.perf_counter() - t0
    log = (case / "output" / "log").read_text()
    calls = int(log.split("Number of calls to get_density_voronoi: ")[1].split()[0])
    rows = np.loadtxt(case / "output" / "tstress", skiprows=1)
    head = (case / "output" / "tstress").read_text().split("\n", 1)[0].split()
    dens, press = rows[:, head.index("density")], rows[:, head.index("pressure")]
    return wall, calls, dens, press


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--write-doc", action="store_true")
    args = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        case = make_case(Path(tmp))
        results = [(s, *run(case, s)) for s in STRAINS]
    grid = np.linspace(0.70, TARGET - 0.005, 40)
    ref = np.interp(grid, results[0][3], results[0][4])
    lines = ["| refresh strain | tessellations | wall time (s) | time / reference "
             "| max dev. of p(ρ) | RMS dev. |", "|---|---|---|---|---|---|"]
    for s, wall, n, d, p in results:
        dev = np.interp(grid, d, p) / ref - 1.0
        lines.append(f"| {s:.0e} | {n} | {wall:.1f} | {wall / results[0][1]:.2f} | "
                     f"{np.max(np.abs(dev)):.2%} | {np.sqrt(np.mean(dev ** 2)):.2%} |")
    table = "\n".join(lines)
    print(table)
    if args.write_doc:
        import lammps

        doc = ROOT / "docs" / "large_dens_refresh.md"
        doc.write_text(
            "# large_dens: what the refresh interval of the local densities costs\n\n"
            "Written by `python benchmarks/large_dens_refresh.py --write-doc`: the 200-sphere\n"
            "compaction of `tests/test_stability.py` (isostatic, from the gas, d1 = 1, test\n"
            f"Harthong coefficients: the published ones are not known) to ρ = {TARGET}, the\n"
            "tessellation redone each time the volume has changed by *refresh strain* in\n"
            "|ln(V/V_last)| (isostatic: three times the strain of each axis).\n"
            "Deviations: of the pressure at the same relative density, 0.70 to 0.895, from the\n"
            "run that refreshes most often (the first row). One run each, on one core of\n"
            f"this machine ({platform.processor() or platform.machine()}, "
            f"{platform.system()}), LAMMPS {lammps.__version__}.\n\n"
            f"{table}\n\n"
            "The default, `REFRESH_STRAIN = 5e-3` in `translators/large_dens.py`, is dp3D 3.6's\n"
            "rule, measured on dp3D's own count of its calls to voro++ (docs/contact_laws.md,\n"
            "large_dens); this table says what it costs against refreshing more often. The\n"
            "wall times are of one run each on a shared 2-core machine: read them as rough\n"
            "ratios.\n")
        print(f"wrote {doc}")


if __name__ == "__main__":
    main()
