"""The files we write for other programs, read by those programs: OVITO (the LAMMPS dumps
of 'lmp -in in.dp3d' as one sequence with the material names as particle types, and view's
extended XYZ with its cell and periodicity) and MDAnalysis (the dumps, by their extension).
The commands are those docs/tools.md gives."""

import shutil
import subprocess
import sys
import warnings
from pathlib import Path

import numpy as np
import pytest
from conftest import EXAMPLES
from test_views import HALF_Z, R_OUT, _run_folder, _walled_packing

from dp3d_lmp.dumps import read_dump
from dp3d_lmp.view import view

BIN = Path(sys.executable).parent


@pytest.fixture(scope="module")
def dumps(tmp_path_factory) -> list[Path]:
    """The dumps of examples/elastic_compaction run by 'lmp -in' in its translated folder."""
    tmp = tmp_path_factory.mktemp("clients")
    case = tmp / "case"
    shutil.copytree(EXAMPLES / "elastic_compaction", case,
                    ignore=shutil.ignore_patterns("output", "lammps"))
    done = subprocess.run([str(BIN / "dp3d-lmp"), "translate", str(case), "-o",
                           str(tmp / "run")], capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stdout + done.stderr
    done = subprocess.run([str(BIN / "lmp"), "-in", "in.dp3d", "-log", "none", "-screen",
                           "none"], cwd=tmp / "run", capture_output=True, text=True,
                          timeout=300)
    assert done.returncode == 0, done.stdout + done.stderr
    found = sorted((tmp / "run" / "dumps").glob("coord.*.lammpsdump"),
                   key=lambda p: int(p.name.split(".")[1]))
    assert len(found) >= 3
    return found


@pytest.mark.scene
def test_ovito_reads_the_dumps_as_one_sequence_with_material_types(dumps):
    ovito_io = pytest.importorskip("ovito.io")
    pipeline = ovito_io.import_file(str(dumps[0].parent / "coord.*.lammpsdump"))
    assert pipeline.source.num_frames == len(dumps)          # the last step's dump too
    for k in (0, len(dumps) - 1):
        data = pipeline.compute(k)
        ours = read_dump(dumps[k])[0]
        order = np.argsort(np.asarray(data.particles["Particle Identifier"]))
        types = data.particles["Particle Type"]
        names = {t.id: t.name for t in types.types}
        assert {names[int(t)] for t in np.asarray(types)} == {"material_1"}
        assert np.asarray(data.particles["Position"])[order] == pytest.approx(
            np.array([ours.columns[a] for a in "xyz"]).T, rel=1e-6, abs=1e-12)
        assert np.asarray(data.particles["Radius"])[order] == pytest.approx(
            ours.columns["radius"], rel=1e-6)
        assert tuple(data.cell.pbc) == (True, True, True)
        assert np.diag(np.asarray(data.cell)[:, :3]) == pytest.approx(
            [ours.box[a + 3] - ours.box[a] for a in range(3)], rel=1e-9)


@pytest.mark.scene
def test_mdanalysis_reads_the_dumps_by_their_extension(dumps):
    mda = pytest.importorskip("MDAnalysis")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")      # no masses, no dt: MDAnalysis says so
        u = mda.Universe(str(dumps[-1]), [str(d) for d in dumps],
                         additional_columns=["radius", "material"])
        u.trajectory[-1]
    assert u.trajectory.n_frames == len(dumps)
    ours = read_dump(dumps[-1])[0]
    # MDAnalysis moves the box's lower corner to the origin, and takes the numbers as
    # they are (metres, which it labels angstrom: docs/tools.md)
    lo = np.array(ours.box[:3])
    x = np.array([ours.columns[a] for a in "xyz"]).T
    assert u.atoms.positions == pytest.approx(x - lo, rel=1e-5, abs=1e-10)
    assert u.trajectory.ts.data["radius"] == pytest.approx(ours.columns["radius"], rel=1e-12)
    assert set(u.trajectory.ts.data["material"]) == {1.0}
    assert u.trajectory.ts.data["step"] == ours.timestep


@pytest.mark.scene
def test_ovito_reads_the_view_cell_and_periodicity(tmp_path):
    ovito_io = pytest.importorskip("ovito.io")
    path = _run_folder(tmp_path, _walled_packing(), [False, False, True])
    xyz, _ = view(path, "z")
    data = ovito_io.import_file(str(xyz)).compute()
    assert tuple(data.cell.pbc) == (False, False, True)
    cell = np.asarray(data.cell)
    assert np.diag(cell[:, :3]) == pytest.approx([2 * R_OUT, 2 * R_OUT, 2 * HALF_Z])
    assert cell[:, 3] == pytest.approx([-R_OUT, -R_OUT, -HALF_Z])
    assert data.particles.count == 40 and "coordination" in data.particles.keys()
