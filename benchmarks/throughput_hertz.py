"""Particle-steps per second: pair dp3d (Hertz) against native pair granular hertz/material.

Same periodic packing (the end of examples/elastic_compaction, replicated), same fix deform,
frictionless, no damping force in the pair (native: damping velocity 0 and
tangential linear_nohistory 0 0). Prints one table of ratios measured in one run.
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
    lmp.command("run 140000")       # to the jammed state, density ~0.67
    lmp.command(f"replicate {rep} {rep} {rep}")
    lmp.command(f"write_data {work}/packed.data")
    lmp.close()
    return work / "packed.data"


def timed(data: Path, pair: list[str], estar: float) -> tuple[float, int]:
    lmp = lammps.lammps(cmdargs=["-screen", "none", "-log", "none"])
    for c in ("units si", "atom_style sphere", "boundary p p p", "newton on",
              "comm_modify vel yes", f"read_data {data}", "neighbor 1e-5 bin",
              "neigh_modify delay 0 every 1 check yes", *pair, "timestep 1e-2",
              "fix i all nve/sphere",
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
        e, nu = 2.0e11, 0.3
        estar = e / (2.0 * (1.0 - nu * nu))
        ours, n = timed(data, ["pair_style dp3d", f"pair_coeff * * hertz {estar!r}"], estar)
        native, _ = timed(data, ["pair_style granular",
                                 f"pair_coeff * * hertz/material {e!r} 0.0 {nu!r} "
                                 "tangential linear_nohistory 0.0 0.0 damping velocity"],
                          estar)
    print(f"| path ({n} spheres, {STEPS} steps, 1 core) | particle-steps/s | ratio |")
    print("|---|---|---|")
    print(f"| native granular hertz/material | {native:.3e} | 1.00 |")
    print(f"| pair dp3d hertz | {ours:.3e} | {ours / native:.2f} |")


if __name__ == "__main__":
    main()
