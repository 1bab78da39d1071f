"""The sintering examples (guide 2.16-2.17) side by side in dp3D 3.6 and dp3d-lmp.

    python benchmarks/compare_dp3d_sinter.py EXAMPLES_DIR DP3D_DIR [--work DIR] [--png FILE]

EXAMPLES_DIR is the release's dp3D_examples folder (its sinter_velocity and
sinter_ramp_temperature, run as they are but for their empty termination class, which dp3D
refuses: density>=0.70 and time>=2200 here); DP3D_DIR holds dp3D_seq. Each case runs in both
codes, each on one core, and the script prints the time each reaches a density (free
sintering) or the density at given times (the temperature stages), the stresses at the end,
the steps and the wall times; --png draws density against time and the densification rate
against density for both.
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

CASES = {
    "sinter_velocity": dict(termination="density>=0.70", densities=(0.645, 0.66, 0.68, 0.69,
                                                                     0.70)),
    "sinter_ramp_temperature": dict(termination="time>=2200.",
                                    times=(100, 300, 500, 600, 800, 1000, 1500, 2000, 2200)),
}


def prepare(src: Path, folder: Path, termination: str) -> Path:
    shutil.copytree(src, folder)
    p = folder / "input_dp3D"
    text = p.read_text(errors="replace")
    marker = "# sigzz= none end\n"
    if marker not in text:
        raise SystemExit(f"{p}: no termination class to fill")
    p.write_text(text.replace(marker, marker + termination + "\n", 1))
    return folder


def run(folder: Path, dp3d_dir: Path | None) -> tuple[dict, float]:
    start = time.perf_counter()
    table = read_table(run_code(folder, dp3d_dir) / "tstress")
    return table, time.perf_counter() - start


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("examples", type=Path)
    ap.add_argument("dp3d_dir", type=Path)
    ap.add_argument("--work", type=Path, default=Path("/tmp/compare_dp3d_sinter"))
    ap.add_argument("--png", type=Path)
    a = ap.parse_args()
    if a.work.exists():
        shutil.rmtree(a.work)
    curves = {}
    for name, spec in CASES.items():
        tables = {}
        for code in ("dp3D", "dp3d-lmp"):
            folder = prepare(a.examples / name, a.work / f"{name}_{code}", spec["termination"])
            tables[code], wall = run(folder, a.dp3d_dir if code == "dp3D" else None)
            t = tables[code]
            print(f"{name} {code}: {int(t['istep'][-1])} steps, {wall:.1f} s wall, final "
                  f"density {t['rou'][-1]:.5f}, sigma {t['sigxx'][-1]:.4e} {t['sigyy'][-1]:.4e} "
                  f"{t['sigzz'][-1]:.4e} MPa")
        curves[name] = tables
        dp, ours = tables["dp3D"], tables["dp3d-lmp"]
        if "densities" in spec:
            print(f"  {'density':>8s} {'dp3D t (s)':>11s} {'dp3d-lmp t (s)':>15s} {'ratio':>7s}")
            for rho in spec["densities"]:
                t0 = np.interp(rho, dp["rou"], dp["time(s)"])
                t1 = np.interp(rho, ours["rou"], ours["time(s)"])
                print(f"  {rho:8.4f} {t0:11.4f} {t1:15.4f} {t1 / t0:7.4f}")
        else:
            print(f"  {'time (s)':>8s} {'T (C)':>7s} {'dp3D density':>13s} {'dp3d-lmp':>9s}")
            for t in spec["times"]:
                print(f"  {t:8.0f} {np.interp(t, dp['time(s)'], dp['Temp(C)']):7.1f} "
                      f"{np.interp(t, dp['time(s)'], dp['rou']):13.5f} "
                      f"{np.interp(t, ours['time(s)'], ours['rou']):9.5f}")
    if a.png:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        fig, axes = plt.subplots(2, 2, figsize=(11, 8))
        for row, (name, tables) in enumerate(curves.items()):
            for code, style in (("dp3D", "-"), ("dp3d-lmp", "--")):
                t = tables[code]
                axes[row][0].plot(t["time(s)"][1:], t["rou"][1:], style, label=code)
                axes[row][1].semilogy(t["rou"][1:], np.abs(t["Ddot"][1:]), style, label=code)
            axes[row][0].set(xlabel="time (s)", ylabel="relative density", title=name)
            axes[row][1].set(xlabel="relative density", ylabel="densification rate (1/s)",
                             title=name)
            if name == "sinter_velocity":
                axes[row][0].set_xscale("log")
            for ax in axes[row]:
                ax.legend()
                ax.grid(alpha=0.3)
        fig.tight_layout()
        fig.savefig(a.png, dpi=110)
        print(f"wrote {a.png}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
