"""No input is ever written to (issue 17): an output folder that holds the case's inputs is
refused, --overwrite removes only an earlier run's files, translate keeps a hand-edited
in.dp3d unless asked, and dp3d-lmp gas never writes over its input_gas."""

import shutil
import subprocess

from conftest import BIN, EXAMPLES

from dp3d_lmp.output_folder import clear_earlier_run, is_run_output


def run(*args, cwd=None):
    out = subprocess.run([str(BIN / "dp3d-lmp"), *map(str, args)], capture_output=True,
                         text=True, timeout=300, cwd=cwd)
    return out.returncode, out.stdout + out.stderr


def test_an_output_folder_holding_the_inputs_is_refused(example_copy):
    """dp3d-lmp CASE --out CASE --overwrite, with the coordinate file named like an output
    (_coord0001): refused before anything is written; the inputs are unchanged."""
    (example_copy / "gas200").rename(example_copy / "_coord0001")
    p = example_copy / "input_dp3D"
    p.write_text(p.read_text().replace("gas200\n", "_coord0001\n", 1))
    before = {q.name: q.read_bytes() for q in example_copy.iterdir()}
    rc, text = run(example_copy, "--out", example_copy, "--overwrite")
    assert rc == 1 and "Traceback" not in text
    assert "holds the case's inputs (input_dp3D, _coord0001)" in text
    assert {q.name: q.read_bytes() for q in example_copy.iterdir()} == before


def test_overwrite_removes_only_an_earlier_runs_files(tmp_path):
    out = tmp_path / "out"
    (out / "lammps").mkdir(parents=True)
    (out / "lammps" / "in.dp3d").write_text("x")
    mine = ("log", "tstress", "zave", "cstatus", "object", "warnings", "_coord0001",
            "_coord0042", "_0042_histc", "_tag0000001_0000002", "_spy0000003")
    theirs = ("notes.txt", "_coord0001_voronoi_dens", "input_dp3D", "_coord12", "tstress.png")
    for name in mine + theirs:
        (out / name).write_text(name)
    removed = clear_earlier_run(out)
    assert sorted(removed) == sorted([*mine, "lammps/"])
    assert sorted(q.name for q in out.iterdir()) == sorted(theirs)
    assert not is_run_output(out / "notes.txt")


def test_translate_keeps_a_hand_edited_input_unless_asked(example_copy, tmp_path):
    t = tmp_path / "t"
    assert run("translate", example_copy, "-o", t)[0] == 0
    assert run("translate", example_copy, "-o", t)[0] == 0       # the same text: fine
    edited = (t / "in.dp3d").read_text() + "# my edit\n"
    (t / "in.dp3d").write_text(edited)
    rc, text = run("translate", example_copy, "-o", t)
    assert rc == 1 and "differs from the in.dp3d this translation writes" in text
    assert (t / "in.dp3d").read_text() == edited
    rc, text = run("translate", example_copy, "-o", t, "--overwrite")
    assert rc == 0 and "# my edit" not in (t / "in.dp3d").read_text()


def test_gas_never_writes_over_its_input_gas(tmp_path):
    d = tmp_path / "g"
    shutil.copytree(EXAMPLES / "generate_gas_particles", d)
    p = d / "input_gas"
    p.write_text(p.read_text().replace("# coordinate file:\nfile_init",
                                       "# coordinate file:\ninput_gas", 1))
    before = p.read_bytes()
    rc, text = run("gas", d, "--overwrite")
    assert rc == 1 and "Traceback" not in text
    assert "is input_gas itself" in text and p.read_bytes() == before
