"""Every '# simulation termination:' condition stops the run inside LAMMPS (fix halt)."""

import shutil
import subprocess
import sys
from pathlib import Path

import pytest
from conftest import read_rows, run_edited_example

ROOT = Path(__file__).resolve().parents[1]
BIN = Path(sys.executable).parent


def run_with(tmp_path, condition):
    case = run_edited_example(tmp_path, lambda s: s.replace("density>=0.6700E+00", condition))
    return read_rows(case / "output" / "tstress"), read_rows(case / "output" / "zave")


@pytest.mark.parametrize("condition,column,file,op,value", [
    ("density>=0.5000E+00", "density", "tstress", ">=", 0.5),
    ("epsilon>=0.1000E+00", "eps_zz", "tstress", "<=", -0.1),
    ("time>=0.5000E+03", "time", "tstress", ">=", 500.0),
    ("timestep>=5000", "timestep", "tstress", "==", 5000),
    ("pressure>=0.1000E+06", "pressure", "tstress", ">=", 1e5),
    ("sigzz<=-0.1000E+06", "sig_zz", "tstress", "<=", -1e5),
    ("aoR>=0.2000E-01", "aoR", "zave", ">=", 0.02),
])
@pytest.mark.scene
def test_condition_stops_the_run(tmp_path, condition, column, file, op, value):
    tstress, zave = run_with(tmp_path, condition)
    rows = tstress if file == "tstress" else zave
    last, before = rows[-1][column], rows[-2][column]
    if op == ">=":
        assert last >= value and before < value
    elif op == "<=":
        assert last <= value and before > value
    else:
        assert last == value
    # it stopped at the first step that met the condition: the step before did not
    assert tstress[-1]["timestep"] == zave[-1]["timestep"]


def test_condition_true_at_the_start_stops_at_once(tmp_path):
    tstress, _ = run_with(tmp_path, "pressure<=0.1000E+01")
    assert tstress[-1]["timestep"] == 1


def test_any_of_several_conditions(tmp_path):
    tstress, _ = run_with(tmp_path, "density>=0.9000E+00\ntimestep>=3000")
    assert tstress[-1]["timestep"] == 3000


@pytest.mark.scene
def test_fracture_after_a_stress_maximum(tmp_path):
    """fracture=0.5 with epsilon>=: unloading a compact stops once |sigma_zz| has fallen to
    half its maximum (guide 2.9)."""
    from dp3d_lmp.translators.coordfile import format_coord, read_coord

    tstress, _ = run_with(tmp_path / "compact", "density>=0.6700E+00")
    dense = read_coord(sorted((tmp_path / "compact" / "case" / "output").glob("_coord*"))[-1])
    case = tmp_path / "unload"
    shutil.copytree(ROOT / "examples" / "elastic_compaction", case,
                    ignore=shutil.ignore_patterns("output", "lammps"))
    (case / "gas200").write_text(format_coord(dense))
    p = case / "input_dp3D"
    p.write_text(p.read_text().replace("density>=0.6700E+00", "epsilon>=0.5\nfracture=0.5")
                 .replace("epsxdot=-0.1000E-03\nepsydot=-0.1000E-03\nepszdot=-0.1000E-03",
                          "epsxdot=0.\nepsydot=0.\nepszdot=0.1000E-04"))
    out = subprocess.run([str(BIN / "dp3d-lmp"), str(case)], capture_output=True, text=True,
                         timeout=600)
    assert out.returncode == 0, out.stdout + out.stderr
    lines = (case / "output" / "tstress").read_text().splitlines()
    head = lines[0].split()
    rows = [dict(zip(head, map(float, x.split()), strict=True)) for x in lines[1:]]
    peak = max(abs(r["sig_zz"]) for r in rows)
    assert abs(rows[-1]["sig_zz"]) <= 0.5 * peak < abs(rows[-2]["sig_zz"])
    assert rows[-1]["eps_zz"] < 0.5                      # stopped by fracture=, not epsilon
