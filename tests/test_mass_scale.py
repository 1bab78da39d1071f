"""The mass upscaling that follows the mean pressure (docs/numerics.md, fix dp3d/mass_scale):
s = max(s_min, s_per_pascal max(p, p_floor)) every N steps, by at most a factor
change_limit per update; the masses, the time step and fix dp3d/timestep's cap follow it
(the step as the square root of the mass)."""

import math
from pathlib import Path

import pytest

from dp3d_lmp.case_io import load_case
from dp3d_lmp.translators.lammps_input import translate
from dp3d_lmp.translators.numerics import (
    INERTIAL_NUMBER_TARGET,
    MASS_SCALE_INERTIAL_NUMBER,
    REFERENCE_STRESS_FRACTION_OF_ESTAR,
)

from scenes import sphere_scene

ROOT = Path(__file__).resolve().parents[1]
R = 1.0e-3
DENSITY = 2000.0
S_PER_PASCAL = 1.0e-3
P_FLOOR = 1.0e3
DT0 = 1.0e-6


def _masses(lmp) -> list[float]:
    rmass = lmp.numpy.extract_atom("rmass")
    return [float(m) for m in rmass[:lmp.extract_global("nlocal")]]


def _pair(pressure: float, s_now: float, extra: tuple[str, ...] = (), keep: bool = False):
    """Two spheres apart (no force, no integrator), the pressure a variable set by hand;
    keep: 'timestep keep' (--mass-scaling dp3d)."""
    return sphere_scene([(1, 0.0, 0.0, 0.0, 2 * R), (1, 3 * R, 0.0, 0.0, 2 * R)],
                        ["pair_coeff 1 1 hertz 1e9"],
                        after=[f"set group all density {DENSITY * s_now!r}",
                               f"timestep {DT0!r}", f"variable p equal {pressure!r}", *extra,
                               f"fix ms all dp3d/mass_scale 10 v_p {S_PER_PASCAL!r} "
                               f"{P_FLOOR!r} 1.0 {s_now!r} 2"
                               + (" timestep keep" if keep else "")],
                        run0=False)


def test_the_masses_take_the_pressure_s_scale_at_the_start_then_follow_it_twofold():
    real = DENSITY * 4.0 / 3.0 * math.pi * R ** 3
    lmp = _pair(5.0e4, s_now=10.0)               # s(p) = 1e-3 x 5e4 = 50
    try:
        lmp.command("run 0")                      # the first setup: s = 50 at once
        assert _masses(lmp) == pytest.approx([50 * real] * 2, rel=1e-12)
        assert lmp.extract_global("dt") == pytest.approx(DT0 * math.sqrt(5.0), rel=1e-12)
        assert lmp.extract_fix("ms", 0, 0) == pytest.approx(50.0, rel=1e-12)
        lmp.command("run 5 pre no post no")       # a later setup changes nothing
        assert _masses(lmp) == pytest.approx([50 * real] * 2, rel=1e-12)
        lmp.command("variable p equal 1.0e6")     # s(p) = 1000: 100, 200, 400, 800, 1000
        scales = []
        for _ in range(6):
            lmp.command("run 10 pre no post no")
            scales.append(lmp.extract_fix("ms", 0, 0))
        assert scales == pytest.approx([100, 200, 400, 800, 1000, 1000], rel=1e-12)
        assert _masses(lmp) == pytest.approx([1000 * real] * 2, rel=1e-12)
        assert lmp.extract_global("dt") == pytest.approx(DT0 * math.sqrt(100.0), rel=1e-12)
        # below the floor the scale is that of p_floor, s_per_pascal p_floor = 1
        lmp.command("variable p equal -5.0e5")    # tension counts as the floor
        for _ in range(12):
            lmp.command("run 10 pre no post no")
        assert lmp.extract_fix("ms", 0, 0) == pytest.approx(1.0, rel=1e-12)
        assert _masses(lmp) == pytest.approx([real] * 2, rel=1e-12)
    finally:
        lmp.close()


@pytest.mark.parametrize("keep", [False, True])
def test_dp3d_timestep_s_cap_follows_the_masses(keep):
    """The adaptive step's cap is a fraction of the Rayleigh time, which goes as sqrt(m):
    without contacts the step is the cap, and a fourfold mass doubles it; also where the
    mass scaling keeps the step (--mass-scaling dp3d), which the adaptive step then sets."""
    lmp = _pair(4.0e3, s_now=1.0, extra=("compute st all dp3d/state",), keep=keep)
    lmp.command("fix ts all dp3d/timestep 5 0.01 1e9 1.5e-6 st")
    try:
        lmp.command("run 10")                     # s = 4 from the start: the cap is 3e-6
        assert lmp.extract_fix("ms", 0, 0) == pytest.approx(4.0, rel=1e-12)
        assert lmp.extract_global("dt") == pytest.approx(3.0e-6, rel=1e-12)
    finally:
        lmp.close()


def test_the_pressure_of_the_virial_is_read_in_one_run_and_in_chunks_alike():
    """A periodic box of 8 pressed spheres, the pressure LAMMPS's virial: one run of 300
    steps and 30 runs of 10 (dp3d-lmp's chunks) give the same masses, steps and positions."""
    spheres = [(1, x * 1.9 * R, y * 1.9 * R, z * 1.9 * R, 2 * R)
               for x in (0, 1) for y in (0, 1) for z in (0, 1)]
    results = []
    for chunk in (300, 10):
        lmp = sphere_scene(spheres, ["pair_coeff 1 1 hertz 1e9"], boundary="p p p",
                           region=(-0.95 * R, 2.85 * R) * 3,
                           after=[f"set group all density {DENSITY!r}", "timestep 1e-7",
                                  "fix nve all nve/sphere",
                                  "compute press all pressure NULL virial",
                                  "variable p equal c_press",
                                  "fix ms all dp3d/mass_scale 100 v_p 1e-6 1.0 1.0 1.0 2"],
                           run0=False)
        try:
            lmp.command("run 0 post no")
            for _ in range(300 // chunk):
                lmp.command(f"run {chunk} pre no post no")
            results.append((lmp.extract_fix("ms", 0, 0), lmp.extract_global("dt"),
                            lmp.numpy.extract_atom("x")[:8].copy()))
        finally:
            lmp.close()
    (s1, dt1, x1), (s2, dt2, x2) = results
    assert s1 > 1.0                                # the pressure scaled the masses
    assert (s1, dt1) == (s2, dt2)
    assert (x1 == x2).all()


def test_the_translation_writes_the_fix_with_the_inertial_number_s_scale():
    case_dir = ROOT / "examples" / "closedie_compact"
    case, coord = load_case(case_dir)
    fixed = translate(case, coord, case_dir, plastic_options={"mass_scaling": "fixed"})
    assert "dp3d/mass_scale" not in fixed.case_lmp and fixed.numerics.mass_following is None
    tr = translate(case, coord, case_dir)             # the default
    line = next(x for x in tr.case_lmp.splitlines() if "dp3d/mass_scale" in x).split()
    every, var, s_per_pascal, p_floor, s_min, s_now, limit = line[4:11]
    assert (int(every), var, float(limit)) == (1000, "v_dp3d_pressure", 2.0)
    estar = max(float(x.split()[4]) for x in tr.case_lmp.splitlines()
                if x.startswith("pair_coeff"))
    # I = epsdot d sqrt(s rho / p) = MASS_SCALE_INERTIAL_NUMBER at every pressure; the fixed
    # upscaling has I_target at the reference stress P = 1e-4 E*
    p_ref = REFERENCE_STRESS_FRACTION_OF_ESTAR * estar
    ratio = (MASS_SCALE_INERTIAL_NUMBER / INERTIAL_NUMBER_TARGET) ** 2
    assert float(s_per_pascal) == pytest.approx(tr.numerics.mass_scale * ratio / p_ref,
                                                rel=1e-9)
    assert float(s_now) == pytest.approx(tr.numerics.mass_scale, rel=1e-9)
    assert float(s_min) == 1.0
    # below p_floor (10 P) the masses are the fixed upscaling's: s(p_floor) = s_fixed
    assert float(p_floor) == pytest.approx(p_ref / ratio, rel=1e-9)
    assert float(p_floor) * float(s_per_pascal) == pytest.approx(float(s_now), rel=1e-9)
    # defined before fix dp3d/timestep, which reads the masses it sets
    assert tr.case_lmp.index("fix dp3d_mass_scale") < tr.case_lmp.index("fix dp3d_timestep")



def test_a_change_within_rounding_is_none():
    """The input's digits of s_per_pascal and p_floor give the masses' own scale only to
    rounding: a relative change below 1e-9 leaves the masses and the step as they are."""
    real = DENSITY * 4.0 / 3.0 * math.pi * R ** 3
    s_now = 10.0 * (1.0 + 3e-12)                 # s(p) = 1e-3 x 1e4 = 10
    lmp = _pair(1.0e4, s_now=s_now)
    try:
        lmp.command("run 0")
        assert lmp.extract_fix("ms", 0, 0) == s_now
        assert lmp.extract_global("dt") == DT0
        assert _masses(lmp) == pytest.approx([s_now * real] * 2, rel=1e-15)
    finally:
        lmp.close()


@pytest.mark.scene
def test_an_unloading_with_the_masses_following_p_follows_the_fixed_masses(tmp_path):
    """examples/unl_rel (400 plastic spheres unloaded from 0.85 and about 400 MPa to 1 MPa)
    twice: with the masses following p they start 5.6 times heavier (the log's ups(1): p is
    37 times the reference stress, and they follow from 10 times it), come back to the
    fixed masses as the compact unloads, the run takes fewer steps, and the stresses stay
    those of the fixed masses. Measured: 14 182 steps against 19 975; on this grid the RMS
    difference on p is 0.52 % (1.3 % at 10 MPa, 0.1 % above 100 MPa); tolerance here
    1 %, above the last MPa (where a relative difference is one of small numbers)."""
    import re
    import shutil
    import subprocess

    import numpy as np
    from conftest import BIN, EXAMPLES, read_rows

    rows, ups = {}, {}
    for mode in ("fixed", "pressure"):
        case = tmp_path / mode
        shutil.copytree(EXAMPLES / "unl_rel", case,
                        ignore=shutil.ignore_patterns("output", "lammps", "*.png"))
        out = subprocess.run([str(BIN / "dp3d-lmp"), str(case), "--mass-scaling", mode],
                             capture_output=True, text=True, timeout=600)
        assert out.returncode == 0, out.stdout + out.stderr
        rows[mode] = read_rows(case / "output" / "tstress")
        ups[mode] = [float(u) for u in re.findall(r"^ups\(1\) +(\S+)\t",
                                                   (case / "output" / "log").read_text(),
                                                   re.M)]
    fixed, following = rows["fixed"], rows["pressure"]
    assert len(set(ups["fixed"])) == 1                        # one scale throughout
    assert ups["pressure"][0] > 3.0 * ups["fixed"][0]         # heavier at 400 MPa
    assert ups["pressure"][-1] == ups["fixed"][-1]            # the fixed ones at 1 MPa
    assert following[-1]["C5istep"] < 0.85 * fixed[-1]["C5istep"]
    lo = max(fixed[-1]["C1rou"], following[-1]["C1rou"])
    grid = np.linspace(lo + 0.002, 0.849, 12)          # above the last MPa
    for name in ("C9pmean", "C11sigxx", "C13sigzz"):
        a = np.interp(grid, [r["C1rou"] for r in fixed][::-1], [r[name] for r in fixed][::-1])
        b = np.interp(grid, [r["C1rou"] for r in following][::-1],
                      [r[name] for r in following][::-1])
        assert np.sqrt(np.mean(((b - a) / a) ** 2)) < 0.01, (name, a, b)


@pytest.mark.scene
def test_the_following_masses_are_those_of_one_rank_on_two(tmp_path):
    """examples/unl_rel on 1 and 2 MPI ranks: every rank reads the same global pressure, so
    both take the same scales (the log's ups(1)) and end at the same state (measured: step
    14 182 against 14 178, stresses within 1e-4 of the start's: the ranks only add forces in
    another order, and the unloading's last rows, a few MPa of the start's 380, part by up to
    0.5 % of themselves since the slip is capped at the contact radius, 2026-12-24)."""
    import os
    import re
    import shutil
    import subprocess

    from conftest import BIN, EXAMPLES, read_rows

    mpirun = BIN / "mpirun"
    if not mpirun.exists():
        pytest.skip("the mpich wheel's mpirun is missing")
    runs = {}
    for n in (1, 2):
        case = tmp_path / f"np{n}"
        shutil.copytree(EXAMPLES / "unl_rel", case,
                        ignore=shutil.ignore_patterns("output", "lammps", "*.png"))
        out = subprocess.run([str(mpirun), "-np", str(n), str(BIN / "dp3d-lmp"), str(case)],
                             capture_output=True, text=True, timeout=600,
                             env=dict(os.environ, OMP_NUM_THREADS="1"))
        assert out.returncode == 0, out.stdout + out.stderr
        ups = re.findall(r"^ups\(1\) +(\S+)\t", (case / "output" / "log").read_text(), re.M)
        runs[n] = (ups, read_rows(case / "output" / "tstress"))
    (ups1, rows1), (ups2, rows2) = runs[1], runs[2]
    assert len(set(ups1)) > 3
    k = min(len(ups1), len(ups2)) - 2             # the last rows may fall a step apart
    assert ups1[:k] == ups2[:k]
    assert rows2[-1]["C5istep"] == pytest.approx(rows1[-1]["C5istep"], abs=20)
    for name in ("C9pmean", "C13sigzz"):
        scale = abs(rows1[0][name])        # an unloading: relative to its start, as compared
        for a, b in zip(rows1[:k], rows2[:k], strict=False):
            assert b[name] == pytest.approx(a[name], abs=2e-3 * scale), name
