"""The output schedules of guide section 6 under 'timestep=N': dp3D writes its rows and files
every N steps, and so does dp3d-lmp, which checks its schedules every run_chunk steps."""

import subprocess
import sys
from pathlib import Path

import pytest
from conftest import load_benchmark, read_rows

from dp3d_lmp.case_io import load_case
from dp3d_lmp.translators.lammps_input import RUN_CHUNK, run_chunk

ROOT = Path(__file__).resolve().parents[1]
BIN = Path(sys.executable).parent


def _with_schedules(case_dir: Path, coordinates: str, outputs: str) -> Path:
    p = case_dir / "input_dp3D"
    text = p.read_text()
    text = text.replace("timestep= none end\ndensity=0.5000E-01",
                        f"timestep= none end\n{coordinates}")
    text = text.replace("timestep= none end\ndensity=0.2000E-02",
                        f"timestep= none end\n{outputs}")
    assert f"timestep= none end\n{coordinates}" in text and f"end\n{outputs}" in text
    p.write_text(text)
    return case_dir


@pytest.mark.parametrize(("coordinates", "outputs", "chunk"), [
    ("density=0.5000E-01", "density=0.2000E-02", RUN_CHUNK),   # no step schedule
    ("density=0.5000E-01", "timestep=10", 10),
    ("timestep=40", "timestep=30", 10),                       # both: their common divisor
    ("timestep=150", "density=0.2000E-02", 75),               # a divisor up to RUN_CHUNK
    ("timestep=1000", "timestep=37", 1),
])
def test_the_chunk_divides_every_step_schedule(example_copy, coordinates, outputs, chunk):
    case, _ = load_case(_with_schedules(example_copy, coordinates, outputs))
    assert run_chunk(case) == chunk


@pytest.mark.scene
def test_rows_and_coordinate_files_every_ten_steps(tmp_path):
    """benchmarks/dp3d_masses.py's chain of four spheres (dp3D writes a row and a _coord
    every 10 steps there, from step 2: its first step is numbered 2), 40 steps: a row and a
    file every 10 steps, from step 0, the files numbered from _coord0000 as dp3D's are."""
    case = tmp_path / "chain"
    load_benchmark("dp3d_masses").write_case(case)
    out = subprocess.run([str(BIN / "dp3d-lmp"), str(case), "--mass-scaling", "dp3d"],
                         capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, out.stdout + out.stderr
    rows = read_rows(case / "output" / "tstress")
    assert [int(r["C5istep"]) for r in rows] == [0, 10, 20, 30, 40]
    coords = sorted(p.name for p in (case / "output").glob("_coord*") if p.name[6:].isdigit())
    assert coords == [f"_coord{k:04d}" for k in range(5)]


@pytest.mark.scene
@pytest.mark.parametrize(("coordinates", "written"), [
    ("end", ["_coord0000", "_coord0001"]), ("none", [])])
def test_coordinate_files_at_the_end_and_none_as_dp3d_writes_them(example_copy, coordinates,
                                                                   written):
    """dp3D 3.6 (measured on the closedie packing, 2026-12-24): 'end' writes _coord0000 at
    the start and _coord0001 at the end; 'none' writes no _coord."""
    case = _with_schedules(example_copy, coordinates, "density=0.2000E-02")
    p = case / "input_dp3D"
    p.write_text(p.read_text().replace("density>=0.6700E+00", "density>=0.3100E+00"))
    out = subprocess.run([str(BIN / "dp3d-lmp"), str(case)], capture_output=True, text=True,
                         timeout=300)
    assert out.returncode == 0, out.stdout + out.stderr
    coords = sorted(p.name for p in (case / "output").glob("_coord*") if p.name[6:].isdigit())
    assert coords == written
