"""Close-die compaction in the elasto_plasticity mode (guide 2.3) on a jammed packing."""

import math
import subprocess
import sys
from pathlib import Path

import pytest
from conftest import read_rows, run_edited_example

BIN = Path(sys.executable).parent


def closedie(jammed: Path, case: Path, sigy: str, friction: str = "shear"
             ) -> list[dict[str, float]]:
    case.mkdir()
    (case / "p200").write_text(jammed.read_text())
    text = (Path(__file__).resolve().parents[1] / "examples" / "elastic_compaction" /
            "input_dp3D").read_text()
    for a, b in (("gas200\n", "p200\n"), ("\njamming\n", "\nelasto_plasticity\n"),
                 ("density>=0.6700E+00", "density>=0.7000E+00"),
                 ("\nHertz_Mindlin\n", f"\n{friction}\n"), ("E(1)=0.2000E+12", "E(1)=0.1200E+12"),
                 ("poisson(1)=0.3000E+00", "poisson(1)=0.3400E+00"),
                 ("frict(1,1)=0.", "frict(1,1)=0.1"),
                 ("epsxdot=-0.1000E-03\nepsydot=-0.1000E-03", "epsxdot=0.\nepsydot=0."),
                 ("timestep= none end\nnone", "timestep= none end\nend"),
                 ("# friction parameters:", "# plastic parameters (Pa for stress):\n"
                  f"sigy(1)={sigy}\nMstrain=0.\n\n# friction parameters:")):
        assert a in text, a
        text = text.replace(a, b)
    (case / "input_dp3D").write_text(text)
    out = subprocess.run([str(BIN / "dp3d-lmp"), str(case)], capture_output=True, text=True,
                         timeout=900)
    assert out.returncode == 0, out.stdout + out.stderr
    assert "plasticity: Storakers eq. (6) with the storakers prefactor" in (
        case / "output" / "log").read_text()
    return read_rows(case / "output" / "tstress")


@pytest.mark.scene
def test_closedie_compaction_of_plastic_particles(tmp_path):
    jam = run_edited_example(tmp_path / "jam", lambda s: s.replace(
        "density>=0.6700E+00", "epsvdot<=0.1000E-07\ntime>=0.2000E+05").replace(
        "epszdot=-0.1000E-03", "epszdot=-0.1000E-03\npressure=0.1000E+07"))
    jammed = sorted((jam / "output").glob("_coord*"))[-1]
    plastic = closedie(jammed, tmp_path / "plastic", "0.4000E+09")
    last = plastic[-1]
    assert last["density"] >= 0.70
    # close-die: the axial stress is the largest in magnitude (guide 2.3 exercise)
    assert last["sig_zz"] < last["sig_xx"] < 0 and last["sig_zz"] < last["sig_yy"] < 0
    assert last["eps_xx"] == 0.0 and last["eps_yy"] == 0.0
    status = read_rows(tmp_path / "plastic" / "output" / "cstatus")[-1]
    assert status["plastic"] > 0 and status["plast_unl"] > 0
    # the mean coordination grows with density (the check), from the jammed
    # packing's to the end: compare the first and last tenth of the rows
    zave = read_rows(tmp_path / "plastic" / "output" / "zave")
    tenth = max(1, len(zave) // 10)
    z_start = sum(r["z_mean"] for r in zave[:tenth]) / tenth
    z_end = sum(r["z_mean"] for r in zave[-tenth:]) / tenth
    assert z_end > z_start + 0.5
    # the same compaction of elastic particles (sigy = 0.4E+33, the guide's exercise) is
    # much stiffer, and none of its contacts yields
    elastic = closedie(jammed, tmp_path / "elastic", "0.4000E+33")
    assert abs(elastic[-1]["sig_zz"]) > 2.0 * abs(last["sig_zz"])
    status = read_rows(tmp_path / "elastic" / "output" / "cstatus")[-1]
    assert status["plastic"] == 0 and status["plast_unl"] == 0
    assert math.isfinite(last["pressure"]) and last["pressure"] > 0


@pytest.mark.scene
def test_restart_from_the_contact_history(tmp_path):
    """An unloading restarted from the last _coord and its _histc starts from the stress the
    compaction ended with (guide 2.5); without the _histc it does not (the guide's
    exercise): plastified contacts that were unloading would reload plastically."""
    jam = run_edited_example(tmp_path / "jam", lambda s: s.replace(
        "density>=0.6700E+00", "epsvdot<=0.1000E-07\ntime>=0.2000E+05").replace(
        "epszdot=-0.1000E-03", "epszdot=-0.1000E-03\npressure=0.1000E+07"))
    jammed = sorted((jam / "output").glob("_coord*"))[-1]
    # Hertz_Mindlin: its friction is contact history; 'shear' friction would depend on the
    # velocities, which a _coord file does not keep
    compaction = closedie(jammed, tmp_path / "compact", "0.4000E+09", "Hertz_Mindlin")
    out = tmp_path / "compact" / "output"
    last = sorted(p for p in out.glob("_coord*") if p.name[6:].isdigit())[-1]
    histc = out / f"_{last.name[6:]}_histc"
    assert histc.exists()

    def unload(name, with_history, ranks=1):
        case = tmp_path / name
        case.mkdir()
        (case / "p200").write_text(last.read_text())
        if with_history:
            (case / "p200_histc").write_text(histc.read_text())
        text = (tmp_path / "compact" / "input_dp3D").read_text()
        text = text.replace("density>=0.7000E+00", "timestep>=200").replace(
            "epszdot=-0.1000E-03", "epszdot=0.1000E-03")
        (case / "input_dp3D").write_text(text)
        mpi = [str(BIN / "mpirun"), "-np", str(ranks)] if ranks > 1 else []
        r = subprocess.run([*mpi, str(BIN / "dp3d-lmp"), str(case)], capture_output=True,
                           text=True, timeout=600)
        assert r.returncode == 0, r.stdout + r.stderr
        return read_rows(case / "output" / "tstress")[0]

    # The restart point itself: a _coord file keeps no velocities (guide 4), so later steps
    # of a restarted run cannot follow the continuous one; its forces at the restart can.
    # Tolerance: positions are written with 12 significant digits, ~1e-16 m here, on
    # overlaps of ~1e-7 m: up to 1e-9 relative in delta and 1.5e-9 in a force, errors that
    # the stress sum averages out (the 1e-9 holds: measured on 1 and 2 ranks).
    end = compaction[-1]
    for ranks in (1, 2):
        if ranks == 2 and not (BIN / "mpirun").exists():
            pytest.skip("the mpich wheel's mpirun is missing")
        restarted = unload(f"with{ranks}", True, ranks)
        for k in ("sig_xx", "sig_yy", "sig_zz", "sig_xy", "sig_xz", "sig_yz"):
            assert restarted[k] == pytest.approx(end[k], rel=1e-9,
                                                 abs=1e-9 * abs(end["sig_zz"])), (ranks, k)
    blind = unload("without", False)
    assert abs(blind["sig_zz"] - end["sig_zz"]) > 1e-3 * abs(end["sig_zz"])
