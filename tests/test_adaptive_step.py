"""dp3D's adaptive time step (docs/numerics.md, fix dp3d/timestep): dt = 4 pi safe_dt
sqrt(m / (2 E* a)) with m the mean particle mass and a the mean contact radius, every N
steps, at most dt_max, growing at most twofold per update."""

import math
from pathlib import Path

import pytest

from dp3d_lmp.case_io import load_case
from dp3d_lmp.translators.lammps_input import translate

from scenes import sphere_scene

ROOT = Path(__file__).resolve().parents[1]
ESTAR = 1.0e9
R = 1.0e-3
DENSITY = 2000.0


def _pressed_pair(overlap: float, dt0: float, dt_max: float, every: int = 10, period: str = ""):
    """Two equal spheres held at a fixed overlap (no integrator: they do not move)."""
    lmp = sphere_scene([(1, 0.0, 0.0, 0.0, 2 * R), (1, 2 * R - overlap, 0.0, 0.0, 2 * R)],
                       [f"pair_coeff 1 1 hertz {ESTAR!r}"],
                       after=[f"set group all density {DENSITY!r}", f"timestep {dt0!r}",
                              "compute st all dp3d/state",
                              f"fix ts all dp3d/timestep {every} 0.01 {ESTAR!r} {dt_max!r} st"
                              f" {period}"],
                       run0=False)
    return lmp


def _expected(overlap: float, period: float = 4.0 * math.pi) -> float:
    mass = DENSITY * 4.0 / 3.0 * math.pi * R ** 3
    a = math.sqrt(R / 2.0 * overlap)                      # Hertz: a^2 = R* delta
    return period * 0.01 * math.sqrt(mass / (2.0 * ESTAR * a))


def test_the_step_of_dp3ds_masses_has_its_own_period():
    """fix dp3d/timestep ... period P: dt = P safe_dt sqrt(m / (2 E* a)); with dp3D's masses
    the translation writes P = 1.94, dp3D's step measured on its closedie_compact log."""
    expected = _expected(1e-5, 1.94)
    lmp = _pressed_pair(1e-5, dt0=0.9 * expected, dt_max=1.0, period="period 1.94")
    try:
        lmp.command("run 10")
        assert lmp.extract_global("dt") == pytest.approx(expected, rel=1e-12)
    finally:
        lmp.close()
    case_dir = ROOT / "examples" / "closedie_compact"
    case, coord = load_case(case_dir)
    for masses, written in (("dp3d", ["period", "1.9400000000e+00"]), ("pressure", [])):
        tr = translate(case, coord, case_dir, plastic_options={"mass_scaling": masses})
        line = next(x for x in tr.case_lmp.splitlines() if "dp3d/timestep" in x)
        assert line.split()[9:] == written, line


def test_the_step_follows_the_mean_contact():
    expected = _expected(1e-5)
    lmp = _pressed_pair(1e-5, dt0=0.9 * expected, dt_max=1.0)
    try:
        lmp.command("run 10")
        assert lmp.extract_global("dt") == pytest.approx(expected, rel=1e-12)
        lmp.command("run 10")                            # at the formula it stays
        assert lmp.extract_global("dt") == pytest.approx(expected, rel=1e-12)
        # a four times deeper contact: a doubles, dt falls by sqrt(2) at once
        lmp.command(f"set atom 2 x {2 * R - 4e-5!r}")
        lmp.command("run 10")
        assert lmp.extract_global("dt") == pytest.approx(expected / math.sqrt(2.0), rel=1e-12)
    finally:
        lmp.close()


def test_the_step_grows_at_most_twofold_per_update_up_to_its_cap():
    expected = _expected(1e-5)
    dt0 = expected / 10.0
    lmp = _pressed_pair(1e-5, dt0=dt0, dt_max=0.5 * expected)
    try:
        steps = []
        for _ in range(4):
            lmp.command("run 10")
            steps.append(lmp.extract_global("dt"))
        assert steps == pytest.approx([2 * dt0, 4 * dt0, 0.5 * expected, 0.5 * expected],
                                      rel=1e-12)
        # the time is the sum of the steps taken: 10 at each step in force
        time = lmp.get_thermo("time")
        assert time == pytest.approx(10 * (dt0 + 2 * dt0 + 4 * dt0 + 0.5 * expected), rel=1e-12)
    finally:
        lmp.close()


def test_without_contacts_the_step_goes_to_its_cap():
    lmp = sphere_scene([(1, 0.0, 0.0, 0.0, 2 * R), (1, 3 * R, 0.0, 0.0, 2 * R)],
                       [f"pair_coeff 1 1 hertz {ESTAR!r}"],
                       after=["timestep 1e-6", "compute st all dp3d/state",
                              f"fix ts all dp3d/timestep 5 0.01 {ESTAR!r} 1.5e-6 st"],
                       run0=False)
    try:
        lmp.command("run 10")
        assert lmp.extract_global("dt") == pytest.approx(1.5e-6, rel=1e-12)
    finally:
        lmp.close()


@pytest.mark.parametrize("example", ["closedie_compact", "elastic_compaction"])
def test_the_translation_writes_the_fix_below_safe_dt_0_1(example):
    """closedie_compact's safe_dt=0.01: the fix, from the fixed step up to 0.1 Rayleigh
    time; elastic_compaction's safe_dt=0.1: dp3D's step would always exceed that cap, so
    the step is the fixed one and no fix is written."""
    case_dir = ROOT / "examples" / example
    case, coord = load_case(case_dir)
    fixed = translate(case, coord, case_dir, plastic_options={"time_step": "rayleigh"})
    assert "dp3d/timestep" not in fixed.case_lmp
    adaptive = translate(case, coord, case_dir)
    safe_dt = case.value("numerical parameters", "safe_dt")
    # it starts from the fixed step
    assert adaptive.numerics.timestep == pytest.approx(fixed.numerics.timestep, rel=1e-12)
    lines = [x for x in adaptive.case_lmp.splitlines() if "dp3d/timestep" in x]
    if safe_dt >= 0.1:
        assert lines == [] and adaptive.numerics.adaptive is None
        return
    every, fix_safe_dt, estar, dt_max = lines[0].split()[4:8]
    assert int(every) == 100 and float(fix_safe_dt) == pytest.approx(safe_dt)
    assert float(dt_max) == pytest.approx(0.1 * adaptive.numerics.critical_time, rel=1e-9)
    # E* of the particles' material (closedie_compact has one)
    assert float(estar) == pytest.approx(max(_estars(adaptive.case_lmp)), rel=1e-9)


def _estars(case_lmp: str) -> list[float]:
    return [float(x.split()[4]) for x in case_lmp.splitlines() if x.startswith("pair_coeff")]


@pytest.mark.scene
def test_the_adaptive_step_follows_the_fixed_one(tmp_path):
    """examples/closedie_compact (400 plastic spheres, shear friction, safe_dt=0.01) from
    0.6288 to 0.638 twice: dp3D's step grows to its cap, 0.1 Rayleigh time (ten times the
    fixed step), and the stresses stay within a few percent of the fixed-step run's, in a
    tenth of the steps. Measured to 0.645 against a run at half the fixed step (RMS): the
    fixed step 0.5 % on p and 1.5 % on sigma_zz, the adaptive one 2.2 % and 5.4 % (dp3D
    against itself at half its step: 1.1 % and 3.4 % on the release's closed die,
    docs/dp3d_comparison.md); tolerances here: twice those."""
    import shutil
    import subprocess

    import numpy as np
    from conftest import BIN, EXAMPLES, read_rows

    rows = {}
    for mode in ("rayleigh", "dp3d"):
        case = tmp_path / mode
        shutil.copytree(EXAMPLES / "closedie_compact", case,
                        ignore=shutil.ignore_patterns("output", "lammps", "*.png"))
        p = case / "input_dp3D"
        p.write_text(p.read_text().replace("density>=0.8500E+00", "density>=0.6380E+00"))
        out = subprocess.run([str(BIN / "dp3d-lmp"), str(case), "--time-step", mode,
                              "--mass-scaling", "fixed"],
                             capture_output=True, text=True, timeout=600)
        assert out.returncode == 0, out.stdout + out.stderr
        rows[mode] = read_rows(case / "output" / "tstress")
    fixed, adaptive = rows["rayleigh"], rows["dp3d"]
    assert {r["C27dt(s)"] for r in fixed} == {fixed[0]["C27dt(s)"]}
    assert adaptive[-1]["C27dt(s)"] == pytest.approx(10 * fixed[0]["C27dt(s)"], rel=1e-3)
    assert adaptive[-1]["C5istep"] < fixed[-1]["C5istep"] / 5
    grid = np.linspace(0.632, 0.638, 7)
    for name, tolerance in (("C9pmean", 0.045), ("C11sigxx", 0.045), ("C13sigzz", 0.11)):
        a = np.interp(grid, [r["C1rou"] for r in fixed], [r[name] for r in fixed])
        b = np.interp(grid, [r["C1rou"] for r in adaptive], [r[name] for r in adaptive])
        assert np.sqrt(np.mean(((b - a) / a) ** 2)) < tolerance, (name, a, b)


def test_the_strain_rate_control_keeps_the_fixed_step():
    from dp3d_lmp.translators.input_dp3d import parse_input_text

    case_dir = ROOT / "examples" / "closedie_compact"
    case, coord = load_case(case_dir)
    text = (case_dir / "input_dp3D").read_text()
    start = text.index("# control of strain-rates")
    k = text.index("\nnone", start)
    controlled = parse_input_text(text[:k] + "\nkin_energy=1.E-07\nctrl_fact=10." +
                                  text[k + 5:], str(case_dir / "input_dp3D"))
    tr = translate(controlled, coord, case_dir)
    assert tr.numerics.adaptive is None and "dp3d/timestep" not in tr.case_lmp
    assert any("time step: fixed, under the strain-rate control" in n for n in tr.notes)
