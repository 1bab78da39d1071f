"""Particle-steps per second: pair dp3d against native pair granular, on one core.

Same periodic packing (the end of examples/elastic_compaction, replicated), same fix deform,
fix damping/cundall, no damping force in the pairs (native: damping velocity 0):
frictionless Hertz (native: tangential linear_nohistory 0 0) and Hertz-Mindlin
(native: tangential mindlin/force NULL 0 mu). Prints one table of ratios measured in one run.
Usage: python benchmarks/throughput_hertz.py [REPLICATE]   (default 3 -> 5400 spheres)
"""

from __future__ import annotations

import sys
import tempfile
import time
from pathlib import Path

from mpi4py import MPI  # noqa: F401

import lammps

from dp3d_lmp.case_io import translate_case

ROOT = Path(__file__).resolve().parents[1]
STEPS = 2000


def packed_data(rep: int, work: Path) -> Path:
    tr = translate_case(ROOT / "examples" / "elastic_compaction")
    folder = tr.write(work / "tr")
    lmp = lammps.lammps(cmdargs=["-screen", "none", "-log", "none", "-var", "dp3d_dir",
                                 str(folder)])
    lmp.command(f"include {folder}/case.lmp")
    lmp.command("run 5000000")      # fix halt of case.lmp ends it at density 0.67
    lmp.command(f"replicate {rep} {rep} {rep}")
    lmp.command(f"write_data {work}/packed.data")
    lmp.close()
    return work / "packed.data"


def timed(data: Path, pair: list[str], estar: float) -> tuple[float, int]:
    lmp = lammps.lammps(cmdargs=["-screen", "none", "-log", "none"])
    for c in ("units si", "atom_style sphere", "boundary p p p", "newton on",
              "comm_modify vel yes", f"read_data {data}", "neighbor 1e-5 bin",
              "neigh_modify delay 0 every 1 check yes", *pair, "timestep 1e-2",
              "fix i all nve/sphere", "fix c all damping/cundall 0.05 0.05",
              "fix d all deform 1 x trate -1e-5 y trate -1e-5 z trate -1e-5 remap x",
              "run 100"):
        lmp.command(c)
    n = lmp.get_natoms()
    t0 = time.perf_counter()
    lmp.command(f"run {STEPS}")
    dt = time.perf_counter() - t0
    lmp.close()
    return n * STEPS / dt, n


def main() -> None:
    rep = int(sys.argv[1]) if len(sys.argv) > 1 else 3
    with tempfile.TemporaryDirectory() as tmp:
        data = packed_data(rep, Path(tmp))
        e, nu, mu = 2.0e11, 0.3, 0.3
        estar = e / (2.0 * (1.0 - nu * nu))
        gstar = e / (4.0 * (2.0 - nu) * (1.0 + nu))
        runs = {
            "native hertz/material, frictionless": ["pair_style granular",
                f"pair_coeff * * hertz/material {e!r} 0.0 {nu!r} tangential linear_nohistory "
                "0.0 0.0 damping velocity"],
            "pair dp3d hertz, frictionless": ["pair_style dp3d",
                                              f"pair_coeff * * hertz {estar!r}"],
            "native hertz/material + mindlin/force": ["pair_style granular",
                f"pair_coeff * * hertz/material {e!r} 0.0 {nu!r} tangential mindlin/force NULL "
                f"0.0 {mu} damping velocity"],
            "pair dp3d hertz + mindlin (affine slip)": ["pair_style dp3d affine yes",
                f"pair_coeff * * hertz {estar!r} mindlin {gstar!r} {mu}"],
        }
        rates = {}
        for name, lines in runs.items():
            rates[name], n = timed(data, lines, estar)
    print(f"| path ({n} spheres, {STEPS} steps, 1 core) | particle-steps/s | ratio to native |")
    print("|---|---|---|")
    names = list(runs)
    for k, name in enumerate(names):
        native = rates[names[k - k % 2]]
        print(f"| {name} | {rates[name]:.3e} | {rates[name] / native:.2f} |")


if __name__ == "__main__":
    main()
