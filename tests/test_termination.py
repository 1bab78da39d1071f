"""Every '# simulation termination:' condition stops the run inside LAMMPS (fix dp3d/halt)."""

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
    # fix dp3d/halt watched the distance to the fracture: the last step was tallied
    assert "its last rows: the step as the run computed it" in \
        (case / "output" / "log").read_text()


def _pressed_pair(condition: str, watch: str = ""):
    """Two Hertz spheres pressed together (velocity towards each other), fix dp3d/halt on
    condition (and its watch words), thermo only at the run's ends."""
    from scenes import sphere_scene

    r = 1.0e-4
    return sphere_scene(
        [(1, 0.0, 0.0, 0.0, 2 * r), (1, 1.999 * r, 0.0, 0.0, 2 * r)],
        ["pair_coeff 1 1 hertz 6.7e10"],
        after=["fix nve all nve/sphere", "timestep 1e-9", "velocity all set 0 0 0",
               "set atom 2 vx -1e-3", "compute pr all pressure NULL virial",
               "compute st all dp3d/state", "thermo_style custom step", "thermo 1000",
               f'variable stop equal "{condition}"', "variable q equal step",
               f"fix h all dp3d/halt v_stop {watch}"])


def test_dp3d_halt_stops_at_the_step_and_asks_only_for_its_computes():
    """fix dp3d/halt ends the run at the first step its variable is non-zero, as fix halt
    does, and the next run goes on; unlike fix halt it does not ask every compute for every
    step (LAMMPS's fix halt does: pair dp3d then tallied its statistics and the virial on
    every step, a third of closedie_compact's time, docs/performance.md), only those its
    variable uses: a condition on the step leaves compute dp3d/state untallied at step
    7, and one on the pressure keeps the pressure current at every step."""
    lmp = _pressed_pair("step >= 7")
    lmp.command("run 20 pre no post no")
    assert lmp.get_thermo("step") == 7                       # halted at the step
    with pytest.raises(Exception, match="not tallied on this time step"):
        lmp.command("variable z equal c_st[1]")
        lmp.extract_variable("z")
    lmp.command("variable stop equal 0")
    lmp.command("run 5 pre no post no")                   # the next run goes on
    assert lmp.get_thermo("step") == 12
    lmp.close()
    lmp = _pressed_pair("c_pr > 1e30")                     # never met: runs to its end
    lmp.command("run 9 pre no post no")
    assert lmp.get_thermo("step") == 9
    lmp.command("variable p equal c_pr")                    # current at step 9
    assert lmp.extract_variable("p") != 0.0
    lmp.close()


def test_dp3d_halt_has_the_step_it_ends_at_tallied_when_it_watches_the_quantity():
    """With 'watch v_q >= 7' fix dp3d/halt has every compute tallied on the steps its
    quantity, carried on two steps at its last change, reaches 7: the run ends at step 7 with
    compute dp3d/state current there, and the fix's scalar says so (1; 0 without watch)."""
    lmp = _pressed_pair("step >= 7", "watch v_q >= 7")
    lmp.command("run 20 pre no post no")
    assert lmp.get_thermo("step") == 7
    assert lmp.extract_fix("h", 0, 0) == 1.0
    lmp.command("variable z equal c_st[1]")
    assert lmp.extract_variable("z") == 1.0                # the one contact, tallied
    lmp.close()
    lmp = _pressed_pair("step >= 7")
    lmp.command("run 20 pre no post no")
    assert lmp.extract_fix("h", 0, 0) == 0.0
    lmp.close()


def test_ferror_stops_at_once_without_contacts(tmp_path):
    """ferror<= reads dp3D's force error (tstress C28), 0 for a particle without contacts:
    the gas of examples/elastic_compaction, whose particles do not touch yet, stops at its
    first step, as dp3D 3.6 does (measured: the release's large_dens case with ferror<=0.04
    stops at its first step, C28 = 0)."""
    tstress, _ = run_with(tmp_path, "ferror<=0.4000E-01")
    assert tstress[-1]["timestep"] == 1 and tstress[-1]["C28ferror"] == 0.0


@pytest.mark.scene
def test_ferror_stops_when_the_force_error_falls_to_it(tmp_path):
    """The chain of three of benchmarks/dp3d_damping.py (damping 0): its C28 falls from
    0.958 as the spheres part; with ferror<=0.95 dp3D 3.6 stops at 0.37 s (its last row
    0.9490, the row before 0.9496: it tests the step before's value), dp3d-lmp at the
    first row at or below 0.95, a step earlier; with ferror<=0.5 it runs to its end."""
    from conftest import load_benchmark

    bench = load_benchmark("dp3d_damping")
    stops = {}
    for limit in ("0.95", "0.5"):
        case = tmp_path / limit
        bench.write_chain(case, damping=0.0, steps=100)
        p = case / "input_dp3D"
        p.write_text(p.read_text().replace("timestep>=100", f"timestep>=100\nferror<={limit}"))
        stops[limit] = read_rows(bench.run_lmp(case) / "tstress")
    rows = stops["0.95"]
    assert rows[-1]["C28ferror"] <= 0.95 < rows[-2]["C28ferror"]
    assert rows[-1]["C6time(s)"] == pytest.approx(0.36, abs=1e-9)
    assert stops["0.5"][-1]["timestep"] == 100


def _closedie_until(tmp_path: Path, stop: str, rows: str | None = None) -> Path:
    """examples/closedie_compact (400 plastic particles, shear friction) run until stop, its
    tstress rows every `rows` (as the input writes a schedule) when given."""
    case = tmp_path / "case"
    shutil.copytree(ROOT / "examples" / "closedie_compact", case,
                    ignore=shutil.ignore_patterns("output", "lammps", "*.png"))
    p = case / "input_dp3D"
    text = p.read_text().replace("density>=0.8500E+00", stop)
    if rows is not None:
        text = text.replace("timestep=\ndensity=0.1000E-02", f"timestep=\n{rows}")
    p.write_text(text)
    out = subprocess.run([str(BIN / "dp3d-lmp"), str(case)], capture_output=True, text=True,
                         timeout=600)
    assert out.returncode == 0, out.stdout + out.stderr
    return case / "output"


@pytest.mark.scene
def test_the_last_rows_are_the_state_of_the_last_step(tmp_path):
    """The step a run ends at is written as the run computed it, as any other output row.
    A recomputation of its forces after the run would not give them: its velocities are a
    half step on, which turns the shear friction of its sliding plastic contacts, its
    plastic contacts read as unloading and its sliding ones as sticking (measured, before
    fix dp3d/halt had that step tallied: at step 12 000 of this close die, C28 0.00544
    against 0.00665, sigma_zz 3.5e-4 off, zave's %stick 90.2 against 57.6 and %kelastu
    51.0 against 25.0). So the last rows of a run ended by timestep>=12000 are the rows of
    step 12 000 of a longer run, in every column of tstress, zave and cstatus; and a run
    ended by density>= at a step N ends on the rows a run ended by timestep>=N writes."""
    longer = _closedie_until(tmp_path / "longer", "timestep>=12100", "timestep=1000")
    ended = _closedie_until(tmp_path / "ended", "timestep>=12000")
    for name in ("tstress", "zave", "cstatus"):
        last = read_rows(ended / name)[-1]
        same = [r for r in read_rows(longer / name) if r["timestep"] == 12000]
        assert len(same) == 1 and last["timestep"] == 12000
        assert last == same[0], name
    by_density = _closedie_until(tmp_path / "density", "density>=0.6330E+00")
    step = int(read_rows(by_density / "tstress")[-1]["timestep"])
    assert step % 100 != 0                               # not a chunk end of the driver
    by_step = _closedie_until(tmp_path / "step", f"timestep>={step}")
    for name in ("tstress", "zave", "cstatus"):
        assert read_rows(by_density / name)[-1] == read_rows(by_step / name)[-1], name
    for out in (ended, by_density, by_step):
        assert "its last rows: the step as the run computed it" in (out / "log").read_text()
