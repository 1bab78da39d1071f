"""kin_energy= and ctrl_fact= (guide 2.9 and section 6): a proportional control of the
loading rates on the normalised kinetic energy of eq. (24), the multiplier of the rates
bounded by [1/ctrl_fact, ctrl_fact]."""

import shutil
import subprocess
import sys
from pathlib import Path

import pytest
from conftest import EXAMPLES, read_rows

from dp3d_lmp.case_io import translate_case
from dp3d_lmp.translators.errors import Dp3dInputError, NotSupportedYet

BIN = Path(sys.executable).parent
RATE = -1.0e-6          # epszdot of examples/closedie_compact


def with_control(text: str, control: str) -> str:
    """input_dp3D text with the 'none' of '# control of strain-rates ...' replaced."""
    lines = text.splitlines()
    start = next(k for k, s in enumerate(lines) if s.startswith("# control of strain-rates"))
    k = next(k for k in range(start, len(lines)) if lines[k].strip() == "none")
    lines[k] = control
    return "\n".join(lines) + "\n"


def closedie_case(tmp_path: Path, control: str, stop: str) -> Path:
    """examples/closedie_compact (400 particles, epszdot = -1e-6) with a rate control and
    another termination."""
    case = tmp_path / "closedie"
    shutil.copytree(EXAMPLES / "closedie_compact", case,
                    ignore=shutil.ignore_patterns("output", "lammps", "*.png"))
    p = case / "input_dp3D"
    text = with_control(p.read_text(), control).replace("density>=0.8500E+00", stop)
    p.write_text(text)
    return case


def run(case: Path, *options: str) -> list[dict[str, float]]:
    out = subprocess.run([str(BIN / "dp3d-lmp"), str(case), *options], capture_output=True,
                         text=True, timeout=600)
    assert out.returncode == 0, out.stdout + out.stderr
    return read_rows(case / "output" / "tstress")


@pytest.mark.scene
def test_vmax_holds_the_largest_particle_speed(tmp_path):
    """vmax=100, ctrl_fact=100 (guide 6: the rates times vmax/vmax_actual, between
    1/ctrl_fact and ctrl_fact). dp3D 3.6's vmax_actual, measured on the release's
    closedie_compact (2026-12-24, docs/numerics.md), is the largest particle speed |v| in its
    units of velocity, the mean radius per its time unit of 1e6 s: its _coord files hold it
    at 99 (geometric mean, vmax=100) and 49 (vmax=50). The tstress column vmax is that
    speed: at the last step it is the largest |v| of the last _coord file over (R_mean /
    1e6 s) to the file's four digits; the control holds it, RMS of log10(vmax/target)
    below 0.12 past the start (0.053 measured), geometric mean within 10 % (0.998), with
    a multiplier inside its bounds, not pinned at either."""
    import math

    from dp3d_lmp.translators.coordfile import read_coord

    target = 100.0
    case = closedie_case(tmp_path, f"vmax={target}\nctrl_fact=100.", "density>=0.6450E+00")
    p = case / "input_dp3D"
    p.write_text(p.read_text().replace("timestep=\ndensity=0.1000E-02",
                                       "timestep=\ntimestep=500"))
    all_rows = run(case)
    rows = [r for r in all_rows if r["timestep"] >= 10000]    # past the start's transient
    assert len(rows) >= 20
    logs = [math.log10(r["vmax"] / target) for r in rows]
    assert math.sqrt(sum(x * x for x in logs) / len(logs)) < 0.12
    assert abs(sum(logs) / len(logs)) < math.log10(1.1)
    for r in rows:
        assert 0.01 < r["rate_factor"] < 100.0
        assert r["epsvdot"] == pytest.approx(RATE * r["rate_factor"], rel=1e-9)
    last = sorted((case / "output").glob("_coord*"))[-1]
    coord = read_coord(last)
    speeds = zip(*(coord.column(f"u{a}_mmps") for a in "xyz"), strict=True)
    largest = max(math.sqrt(x * x + y * y + z * z) for x, y, z in speeds)   # mm/s
    assert largest * 1.0e6 / coord.computed_mean_radius() == \
        pytest.approx(all_rows[-1]["vmax"], rel=2e-3)
    lmp_in = (case / "output" / "lammps" / "case.lmp").read_text()
    assert " proportional 1.0000000000e+02 1.0000000000e+02 1000 1.0 dp3d_vmax_ctrl" in lmp_in


def test_vmax_speed_unit_without_upscaling(tmp_path):
    """dp3D's time unit is 1e6 s with mass upscaling and 1e-6 s with upscale(1)=0 (its
    log's 'time (sec)', measured): the speed unit is R_mean (0.145 mm) over it."""
    units = {}
    for upscale in ("0.1000E+01", "0.0000E+00"):
        case = closedie_case(tmp_path / upscale, "vmax=100.\nctrl_fact=100.",
                             "density>=0.6450E+00")
        p = case / "input_dp3D"
        p.write_text(p.read_text().replace("upscale(1)=0.1000E+01", f"upscale(1)={upscale}"))
        out = subprocess.run([str(BIN / "dp3d-lmp"), "translate", str(case), "-o",
                              str(tmp_path / upscale / "t")], capture_output=True, text=True)
        assert out.returncode == 0, out.stdout + out.stderr
        lmp = (tmp_path / upscale / "t" / "case.lmp").read_text()
        line = next(x for x in lmp.splitlines() if x.startswith("variable dp3d_vmax_ctrl"))
        units[upscale] = float(line.rsplit("/", 1)[1])
    assert units["0.1000E+01"] == pytest.approx(0.145e-3 / 1.0e6, rel=1e-9)
    assert units["0.0000E+00"] == pytest.approx(0.145e-3 / 1.0e-6, rel=1e-9)


@pytest.mark.scene
def test_kin_energy_holds_the_normalised_kinetic_energy(tmp_path):
    """kin_energy=1e-7, ctrl_fact=100: once the die compaction is under way (above a
    density of 0.635), eq. (24) stays within 15 % of the target at every output row, with
    a multiplier inside its bounds; the rates printed in tstress are the multiplied ones.
    The multiplier starts at 1/ctrl_fact, as dp3D 3.6's (the release's crushing and
    Brazilian_test load at epsdot/100 at their first steps, measured)."""
    target = 1.0e-7
    rows = run(closedie_case(tmp_path, f"kin_energy={target}\nctrl_fact=100.",
                             "density>=0.6400E+00"))
    assert rows[0]["rate_factor"] == pytest.approx(0.01, rel=1e-12)
    assert rows[0]["epsvdot"] == pytest.approx(RATE * 0.01, rel=1e-9)
    held = [r for r in rows if r["density"] >= 0.635]
    assert len(held) >= 4
    for r in held:
        assert r["ekin_norm"] == pytest.approx(target, rel=0.15)
        assert 0.01 <= r["rate_factor"] <= 100.0
        assert r["epsvdot"] == pytest.approx(RATE * r["rate_factor"], rel=1e-9)
    # the factor is not pinned: the control, not its bound, sets the rate
    assert 0.01 < min(r["rate_factor"] for r in held) < max(r["rate_factor"] for r in held) < 100


@pytest.mark.scene
def test_ferror_holds_the_force_error(tmp_path):
    """ferror=0.03, ctrl_fact=10 (guide 6: the rates times ferror/ferror_actual, between
    1/ctrl_fact and ctrl_fact): dp3D's force error (tstress C28, 0.39 at the start) is held
    at the target, RMS of log10(C28/target) below 0.1 over rows every 4000 steps past the
    start's transient (0.061 measured), while the multiplier swings inside its bounds, as
    dp3D 3.6's does: on the release's closedie_compact with ferror=0.01 its rate swings
    between its bounds while it holds its C28 at 0.0094 (median) to 0.638 (measured
    2026-12-24, docs/numerics.md). The rates printed are the multiplied ones."""
    import math

    target = 0.03
    case = closedie_case(tmp_path, f"ferror={target}\nctrl_fact=10.", "density>=0.6320E+00")
    p = case / "input_dp3D"
    p.write_text(p.read_text().replace("timestep=\ndensity=0.1000E-02",
                                       "timestep=\ntimestep=4000"))
    rows = [r for r in run(case) if r["timestep"] >= 10000]    # past the start's transient
    assert len(rows) >= 10
    logs = [math.log10(r["C28ferror"] / target) for r in rows]
    assert math.sqrt(sum(x * x for x in logs) / len(logs)) < 0.1
    for r in rows:
        assert 0.1 <= r["rate_factor"] <= 10.0
        assert r["epsvdot"] == pytest.approx(RATE * r["rate_factor"], rel=1e-9)
    assert min(r["rate_factor"] for r in rows) < 0.5 and max(r["rate_factor"] for r in rows) > 2
    lmp_in = (case / "output" / "lammps" / "case.lmp").read_text()
    assert " proportional 3.0000000000e-02 1.0000000000e+01 10 1.0 dp3d_ferror_ctrl" in lmp_in
    assert "variable dp3d_ferror_ctrl equal c_dp3d_force_error" in lmp_in


@pytest.mark.scene
def test_ctrl_fact_1_is_the_uncontrolled_run(tmp_path):
    """With ctrl_fact=1 the multiplier is held at 1: the trajectory is the one of 'none',
    step for step (with the fixed time step, which the control keeps: docs/numerics.md, and
    the same masses: kin_energy= takes dp3D's by default, translators/dynamics.py)."""
    free = run(closedie_case(tmp_path / "a", "none", "density>=0.6300E+00"), "--time-step",
               "rayleigh", "--mass-scaling", "fixed")
    held = run(closedie_case(tmp_path / "b", "kin_energy=1.E-07\nctrl_fact=1.",
                             "density>=0.6300E+00"), "--mass-scaling", "fixed")
    assert len(free) == len(held) >= 2
    for a, b in zip(free, held, strict=True):
        assert b["rate_factor"] == 1.0
        assert (b["timestep"], b["sig_zz"], b["kin_energy"]) == (a["timestep"], a["sig_zz"],
                                                                 a["kin_energy"])


@pytest.mark.scene
@pytest.mark.parametrize("target, factor", [(1.0e-2, 4.0), (1.0e-14, 0.25)])
def test_the_multiplier_stops_at_ctrl_fact(tmp_path, target, factor):
    """A target far above what the packing reaches drives the multiplier to ctrl_fact, one
    far below to 1/ctrl_fact, and no further (guide 6: the multiplier lies in
    [1/ctrl_fact, ctrl_fact])."""
    rows = run(closedie_case(tmp_path, f"kin_energy={target}\nctrl_fact=4.",
                             "timestep>=40000"))
    last = rows[-1]
    assert last["rate_factor"] == pytest.approx(factor, rel=1e-12)
    assert last["epsvdot"] == pytest.approx(RATE * factor, rel=1e-9)


@pytest.mark.scene
def test_epsilon_divides_the_rates_past_a_strain(tmp_path):
    """epsilon=0.002 with ctrl_fact=2 (guide 6: strain rates are divided by ctrl_fact when
    any strain is greater than epsilon): epszdot = -1e-6 up to |eps_zz| = 0.002, -5e-7
    after, to the end of the run."""
    case = closedie_case(tmp_path, "epsilon=0.2000E-02\nctrl_fact=2.", "epsilon>=0.3000E-02")
    p = case / "input_dp3D"
    p.write_text(p.read_text().replace("\ndensity=0.1000E-02", "\ntimestep=2000"))
    rows = run(case)
    before = [r for r in rows[1:] if abs(r["eps_zz"]) < 0.0019]
    after = [r for r in rows if abs(r["eps_zz"]) > 0.0021]
    assert len(before) >= 5 and len(after) >= 5
    assert all(r["rate_factor"] == 1.0 and r["epsvdot"] == pytest.approx(RATE, rel=1e-12)
               for r in before)
    assert all(r["rate_factor"] == 0.5 and r["epsvdot"] == pytest.approx(RATE / 2, rel=1e-12)
               for r in after)
    assert abs(rows[-1]["eps_zz"]) >= 0.003


def _translate_error(tmp_path: Path, example: str, control: str, edit=lambda s: s):
    case = tmp_path / example
    shutil.copytree(EXAMPLES / example, case, ignore=shutil.ignore_patterns("output", "lammps"))
    p = case / "input_dp3D"
    p.write_text(edit(with_control(p.read_text(), control)))
    with pytest.raises(Dp3dInputError) as err:
        translate_case(case)
    return err.value, p


def test_kin_energy_input_errors(tmp_path):
    err, p = _translate_error(tmp_path / "a", "closedie_compact", "kin_energy=1.E-07")
    assert "needs ctrl_fact=" in str(err) and str(p) in str(err) and err.line is not None
    err, _ = _translate_error(tmp_path / "b", "closedie_compact", "ctrl_fact=100.")
    assert "give kin_energy=" in str(err)
    err, _ = _translate_error(tmp_path / "c", "closedie_compact",
                              "kin_energy=-1.\nctrl_fact=100.")
    assert "expected a value > 0, found '-1.'" in str(err) and err.line is not None
    err, _ = _translate_error(tmp_path / "d", "closedie_compact",
                              "kin_energy=1.E-07\nctrl_fact=0.5")
    assert "expected a value >= 1, found '0.5'" in str(err)
    err, _ = _translate_error(tmp_path / "e", "closedie_compact",
                              "kin_energy=1.E-07\nctrl_fact=100.",
                              lambda s: s.replace("epszdot=-0.1000E-05", "epszdot=0.0"))
    assert "has none" in str(err)
    err, _ = _translate_error(tmp_path / "g", "closedie_compact",
                              "kin_energy=1.E-07\nepsilon=0.01\nctrl_fact=100.")
    assert isinstance(err, NotSupportedYet) and "together" in str(err)
    err, _ = _translate_error(tmp_path / "h", "closedie_compact", "epsilon=0.01")
    assert "epsilon= needs ctrl_fact=" in str(err)
    err, _ = _translate_error(tmp_path / "i", "closedie_compact", "vmax=100.")
    assert "vmax= needs ctrl_fact=" in str(err) and err.line is not None


@pytest.mark.scene
def test_lmp_in_follows_the_same_controlled_trajectory(tmp_path):
    """The control is in the generated input (fix dp3d/box): lmp -in in.dp3d ends where
    dp3d-lmp does, to the printed digits of the density, which the multiplied rates set."""
    case = closedie_case(tmp_path, "kin_energy=1.E-07\nctrl_fact=100.", "timestep>=20000")
    last = run(case)[-1]
    assert last["rate_factor"] != 1.0
    out = subprocess.run([str(BIN / "dp3d-lmp"), "translate", str(case), "-o",
                          str(tmp_path / "t")], capture_output=True, text=True)
    assert out.returncode == 0, out.stdout + out.stderr
    out = subprocess.run([str(BIN / "lmp"), "-in", "in.dp3d", "-log",
                          str(tmp_path / "lmp.log")], capture_output=True, text=True,
                         timeout=600, cwd=tmp_path / "t")
    assert out.returncode == 0, out.stdout + out.stderr
    line = [x for x in (tmp_path / "lmp.log").read_text().splitlines()
            if x.startswith("dp3d: terminated at step")][-1]
    assert int(line.split()[4]) == 20000
    assert float(line.split()[-1]) == pytest.approx(last["density"], rel=1e-12)


@pytest.mark.parametrize("control, reason", [
    ("break=0.0001\nctrl_fact=100.", "bonds are not supported yet"),
])
def test_other_rate_criteria_are_refused_with_their_reason(tmp_path, control, reason):
    err, _ = _translate_error(tmp_path, "closedie_compact", control)
    assert isinstance(err, NotSupportedYet) and reason in str(err)


def column_between_planes(folder: Path, control: str, top_motion: tuple = (),
                          rate: str = "-0.1000E-02") -> Path:
    """Four elastic spheres (R = 0.1 mm, frictionless, no yield) in a column along z,
    every contact overlapped by 1e-3 mm, between two planes normal to z that close at
    epszdot = -1e-3 (x and y periodic, the box wide enough for no lateral contact)."""
    from dp3d_cases import write_case

    from dp3d_lmp.translators.coordfile import CoordFile, CoordObject, Particle

    r, gap = 0.1, 0.199
    zs = [(-1.5 + k) * gap for k in range(4)]
    top = zs[-1] + r - 0.0005
    coord = CoordFile(box=(-0.15, -0.15, -top, 0.15, 0.15, top),
                      particles=tuple(Particle(1, "cu", 0.0, 0.0, z, r) for z in zs),
                      objects=(CoordObject(0, "plane", (0.0, 0.0, 1.0, top), motions=top_motion),
                               CoordObject(0, "plane", (0.0, 0.0, -1.0, top))))
    return write_case(folder, coord, {
        "# periodic conditions:": "1x1y0z",
        "# general key words:": "no_rotation",
        "# simulation termination:": "epsilon>=0.2000E-02",
        "# writing output files:": "epsilon=0.1000E-03",
        "# plastic parameters (Pa for stress):":
            "sigy(1)=1.0000E+13\nsigy(0)=20.5E+33\nMstrain=0.0000E+00\nNvisco=0.0000E+00",
        "# loading conditions (Pa for stress):":
            f"epsxdot=0.0000E+00\nepsydot=0.0000E+00\nepszdot={rate}",
        "# control of strain-rates for quasi-static conditions:": control})


@pytest.mark.scene
def test_kin_energy_moves_the_planes_at_the_multiplied_rate(tmp_path):
    """kin_energy=1e-8, ctrl_fact=100 with the loading done by two planes (guide 2.9: the
    release's crushing and buckling), closing at epszdot = -1e-5: dp3D 3.6 moves its planes
    at the multiplied rate (measured on the release's crushing: tstress C20epsxdot goes
    from epsxdot/100 to its bound of 100 epsxdot). Every row's printed rate, which the
    planes' own rate gives (objects.walled_strain_rates), is epszdot times the multiplier;
    the multiplier moves inside its bounds; with dp3D's masses (kin_energy='s default) the
    control holds eq. (24) near its target: the geometric mean over the rows within a
    factor 5 of it (2.8 measured), where the same column with the same masses and step but
    no control runs at more than 10 times the controlled mean (59 measured); both end at
    the same stress, the elastic column's at that strain (4 digits)."""
    import math

    rate = -1.0e-5
    rows = run(column_between_planes(tmp_path / "ke", "kin_energy=1.E-08\nctrl_fact=100.",
                                     rate="-0.1000E-04"))
    lmp_in = (tmp_path / "ke" / "output" / "lammps" / "case.lmp").read_text()
    assert lmp_in.count("rate_factor dp3d_box") == 2
    held = rows[1:]
    assert len(held) >= 15
    for r in held:
        assert r["C22epszdot"] == pytest.approx(rate * r["rate_factor"], rel=1e-3)  # 4 digits
        assert 0.01 <= r["rate_factor"] <= 100.0
    factors = sorted({round(r["rate_factor"], 6) for r in held})
    assert len(factors) >= 5 and 0.01 < factors[0] < factors[-1] < 100.0

    def geometric_mean(rows: list[dict[str, float]]) -> float:
        return math.exp(sum(math.log(r["ekin_norm"]) for r in rows) / len(rows))

    mean = geometric_mean(held)
    assert 1.0e-8 / 5 < mean < 5 * 1.0e-8
    free = run(column_between_planes(tmp_path / "free", "none", rate="-0.1000E-04"),
               "--mass-scaling", "dp3d", "--time-step", "rayleigh")
    assert geometric_mean(free[1:]) > 10 * mean
    assert free[-1]["C13sigzz"] == pytest.approx(rows[-1]["C13sigzz"], rel=1e-3)


def test_kin_energy_leaves_an_objects_own_motion_line_as_it_is(tmp_path):
    """A plane with an irate line of its own (guide 4.4) keeps its rate under the control,
    as dp3D 3.6 does (measured on this column, its top plane at 'irate 0 0 0 -1e-5' and
    epszdot=-1e-5, kin_energy=1e-8: its multiplier at 1/100, the gap closes at -0.505e-5
    /s, C4epsz -0.1001E-03 at 20.23 s: the top plane at its own rate, the other at the
    multiplied one); only the other plane reads the multiplier. epsilon= with objects is
    refused: its strain is the box's."""
    from dp3d_lmp.translators.coordfile import Motion

    case = column_between_planes(tmp_path / "c", "kin_energy=1.E-08\nctrl_fact=100.",
                                 (Motion("irate", (0.0, 0.0, 0.0, -1.0e-5)),), rate="-0.1000E-04")
    out = subprocess.run([str(BIN / "dp3d-lmp"), "translate", str(case), "-o",
                          str(tmp_path / "t")], capture_output=True, text=True)
    assert out.returncode == 0, out.stdout + out.stderr
    fixes = [ln for ln in (tmp_path / "t" / "case.lmp").read_text().splitlines()
             if " dp3d/object plane" in ln]
    assert len(fixes) == 2
    assert "rate_factor" not in fixes[0] and " rate_factor dp3d_box" in fixes[1]
    case = column_between_planes(tmp_path / "e", "epsilon=0.001\nctrl_fact=100.")
    with pytest.raises(NotSupportedYet) as err:
        translate_case(case)
    assert "epsilon= with objects" in str(err.value)
