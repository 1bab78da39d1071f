"""A dp3d-lmp run restarted in dp3D 3.6 from dp3d-lmp's own last _coordNNNN and _NNNN_histc.

    python benchmarks/restart_in_dp3d.py DP3D_DIR [--law plastic|large_dens|mindlin]
        [--work DIR]

DP3D_DIR holds dp3D 3.6's executables (dp3D_seq), from its public release. The cases are
written here: the chain of four spheres of benchmarks/compare_dp3d_chain.py (plastic,
large_dens) or the lattice of benchmarks/compare_dp3d_mindlin.py (mindlin, mu = 10, whose
contacts stick). Three stages, each restarted from the last _coord and _histc of the one
before (guide 2.5), the same way in both codes:

1. compaction (chain: strain 0.1; lattice: 0.01) with the contact history written at the end;
2. an unloading (epsxdot = +1e-3 /s) by a strain of 1e-4, so that the contacts are below
   their largest overlap (plast_unl, unload_ld) where the history decides the force;
3. dp3D restarted from the end of stage 2, five steps on.

Prints each code's restart of its own stage 1 (the first row of stage 2 against the last
of stage 1) and, for each code's stage 2, its last sigma_xx and sigma_zz, and the first of dp3D's
stage 3 restarted from them, with and without the _histc: 'dp3d-lmp -> dp3D' is our
_histc read by dp3D; 'dp3D -> dp3D' is dp3D's own restart, to compare with.
"""

from __future__ import annotations

import argparse
import os
import shutil
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "benchmarks"))
import compare_dp3d_chain  # noqa: E402
import compare_dp3d_mindlin  # noqa: E402

LMP = Path(sys.executable).parent / "dp3d-lmp"


def write_stage1(folder: Path, law: str) -> str:
    """The case of stage 1 in folder; returns its coordinate file's name."""
    if law == "mindlin":
        compare_dp3d_mindlin.write_case(folder, 10.0, 0.01, "Hertz_Mindlin")
        return "lattice"
    compare_dp3d_chain.write_case(folder, law, 0.1, 0.0, 120e9)
    text = (folder / "input_dp3D").read_text().replace(
        "# writing contact history files:\nnone", "# writing contact history files:\nend")
    (folder / "input_dp3D").write_text(text)
    return "chain4"


def edited_input(text: str, name: str, termination: str, rate: str) -> str:
    """The input of a restart: the coordinate file 'restart', a new end, the new rate, an
    output every step, and the contact history written at the end."""
    out, section = [], ""
    for line in text.splitlines():
        if line.startswith("# "):
            section = line
        body = not line.startswith(("#", "_"))
        if body and line == name:
            line = "restart"
        elif body and section.startswith("# simulation termination"):
            line = termination
        elif body and section.startswith(("# writing output files",
                                          "# writing coordinate files")):
            line = "timestep=1" if section.startswith("# writing output") else "end"
        elif body and section.startswith("# writing contact history files"):
            line = "end"
        elif body and line.startswith("epsxdot="):
            line = f"epsxdot={rate}"
        out.append(line)
    return "\n".join(out) + "\n"


def last_files(folder: Path) -> tuple[Path, Path | None]:
    """The last _coordNNNN of a run's folder and its _NNNN_histc (None if absent)."""
    coords = sorted(p for p in folder.glob("_coord*") if p.name[6:].isdigit())
    histc = folder / f"_{coords[-1].name[6:]}_histc"
    return coords[-1], histc if histc.exists() else None


def run(code: str, case: Path, dp3d_dir: Path) -> Path:
    """Runs the case in folder `case` with dp3D_seq or dp3d-lmp; returns its output folder."""
    if code == "dp3D":
        (case / "log").write_text("start\n")
        env = dict(os.environ, PATH=f"{dp3d_dir}:{os.environ.get('PATH', '')}")
        subprocess.run(f"ulimit -s unlimited; {dp3d_dir / 'dp3D_seq'} > out.txt 2>&1",
                       shell=True, cwd=case, check=True, env=env)
        return case
    subprocess.run([str(LMP), str(case)], check=True, capture_output=True)
    return case / "output"


def restart(source: Path, case: Path, stage1: Path, name: str, termination: str,
            with_histc: bool = True) -> None:
    """Folder `case`: the last _coord (and _histc) of the run in `source` as 'restart'."""
    case.mkdir(parents=True)
    coord, histc = last_files(source)
    shutil.copy(coord, case / "restart")
    if with_histc and histc is not None:
        shutil.copy(histc, case / "restart_histc")
    if (stage1 / f"{name}_voronoi_dens").exists():     # large_dens's initial densities
        shutil.copy(stage1 / f"{name}_voronoi_dens", case / "restart_voronoi_dens")
    text = (stage1 / "input_dp3D").read_text()
    (case / "input_dp3D").write_text(edited_input(text, name, termination, "0.1000E-02"))


def stresses(tstress: Path, row: int) -> tuple[float, float]:
    """sigma_xx, sigma_zz (MPa) of a row of a tstress in dp3D's layout (both codes')."""
    lines = tstress.read_text().splitlines()
    head, values = lines[0].split(), lines[row].split()
    return float(values[head.index("C11sigxx")]), float(values[head.index("C13sigzz")])


def ratios(got: tuple[float, float], reference: tuple[float, float]) -> str:
    return " ".join(f"{g / r:.6f}" if r else "-" for g, r in zip(got, reference, strict=True))


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("dp3d_dir", type=Path)
    ap.add_argument("--law", choices=("plastic", "large_dens", "mindlin"), default="plastic")
    ap.add_argument("--work", type=Path, default=Path("/tmp/restart_in_dp3d"))
    a = ap.parse_args()
    if a.work.exists():
        shutil.rmtree(a.work)
    print(f"{a.law}: sigma_xx, sigma_zz (MPa) at the end of the unloading, and dp3D's first "
          "row restarted from it")
    for code in ("dp3d-lmp", "dp3D"):
        stage1 = a.work / code / "1_compaction"
        name = write_stage1(stage1, a.law)
        out1 = run(code, stage1, a.dp3d_dir)
        stage2 = a.work / code / "2_unloading"
        restart(out1, stage2, stage1, name, "epsilon>=1.0000E-04")
        out2 = run(code, stage2, a.dp3d_dir)
        before, after = stresses(out1 / "tstress", -1), stresses(out2 / "tstress", 1)
        print(f"  {code} compaction ends at  {before[0]:12.5e} {before[1]:12.5e}; {code} "
              f"restarted from it: {after[0]:12.5e} {after[1]:12.5e} "
              f"(ratio {ratios(after, before)})")
        end = stresses(out2 / "tstress", -1)
        print(f"  {code} unloading ends at   {end[0]:12.5e} {end[1]:12.5e}")
        for with_histc in (True, False):
            stage3 = a.work / code / f"3_dp3D_{'with' if with_histc else 'without'}_histc"
            restart(out2, stage3, stage1, name, "timestep>=5", with_histc)
            run("dp3D", stage3, a.dp3d_dir)
            first = stresses(stage3 / "tstress", 1)
            ratio = ratios(first, end)
            print(f"  {code} -> dp3D, {'with' if with_histc else 'without'} the _histc: "
                  f"{first[0]:12.5e} {first[1]:12.5e}  (ratio {ratio})")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
