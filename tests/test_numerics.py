"""Time step, upscaling, Cundall damping and the Love stress (guide eq. 63)."""

import math
from pathlib import Path

from mpi4py import MPI  # noqa: F401

import lammps
import numpy as np
import pytest

from dp3d_lmp.case_io import load_case
from dp3d_lmp.translators.lammps_input import translate
from dp3d_lmp.translators.numerics import INERTIAL_NUMBER_TARGET, effective_modulus
from dp3d_lmp.translators.scene import Material

from scenes import sphere_scene

ROOT = Path(__file__).resolve().parents[1]


def test_time_step_is_safe_dt_times_rayleigh_time():
    case, coord = load_case(ROOT / "examples" / "elastic_compaction")
    tr = translate(case, coord, ROOT / "examples" / "elastic_compaction")
    e, nu, rho = 2.0e11, 0.3, 7.89e-3 * 1e6
    mm = 1e-3                 # the example's coordinate file is in mm (docs/units.md)
    r_min = min(p.radius for p in coord.particles) * mm
    d_mean = 2.0 * sum(p.radius for p in coord.particles) / coord.n_particles * mm
    # computed upscaling: inertial number 1e-3 at the reference stress 1e-4 E*
    p_ref = 1e-4 * effective_modulus(e, nu, e, nu)
    s = (INERTIAL_NUMBER_TARGET / (1e-4 * d_mean)) ** 2 * p_ref / rho
    assert tr.numerics.mass_scale == pytest.approx(s, rel=1e-12)
    g = e / (2.0 * (1.0 + nu))
    t_r = math.pi * r_min * math.sqrt(rho * s / g) / (0.1631 * nu + 0.8766)
    assert tr.numerics.timestep == pytest.approx(0.1 * t_r, rel=1e-12)      # safe_dt=0.1
    assert f"timestep {tr.numerics.timestep:.10e}" in tr.case_lmp


def test_cundall_damping():
    """fix damping/cundall: F_k <- F_k - gamma |F_k| sign(F_k v_k) (docs/references.md
    section 4); a component
    with v_k = 0 is reduced too in this LAMMPS (sign(0) = +1)."""
    gamma = 0.05
    lmp = lammps.lammps(cmdargs=["-screen", "none", "-log", "none"])
    for c in ("units si", "atom_style sphere", "boundary f f f",
              "region b block -1 1 -1 1 -1 1", "create_box 1 b", "create_atoms 1 single 0 0 0",
              "velocity all set 1.0 -1.0 0.0", "fix f all addforce 2.0 2.0 -2.0",
              f"fix d all damping/cundall {gamma} {gamma}", "run 0"):
        lmp.command(c)
    f = lmp.numpy.extract_atom("f")[0]
    assert f[0] == pytest.approx(2.0 * (1 - gamma), rel=1e-14)   # F.v > 0: reduced
    assert f[1] == pytest.approx(2.0 * (1 + gamma), rel=1e-14)   # F.v < 0: increased
    assert f[2] == pytest.approx(-2.0 * (1 - gamma), rel=1e-14)  # v = 0: reduced
    lmp.close()


def test_love_stress_of_three_particles():
    """sigma_ij V = -sum over contacts of f_i l_j (tension positive), hand computed."""
    estar, r = 1.0e10, 1.0e-3
    pos = np.array([[0.0, 0.0, 0.0], [1.99e-3, 0.0, 0.0], [0.5e-3, 1.9e-3, 0.3e-3]])
    lmp = sphere_scene([(1, *map(float, p), 2 * r) for p in pos],
                       [f"pair_coeff 1 1 hertz {estar!r}"], boundary="p p p", half_edge=4e-3,
                       after=["compute s all pressure NULL virial", "variable sxy equal -c_s[4]",
                              "thermo_style custom step c_s[1] c_s[2] c_s[3] c_s[4] c_s[5] "
                              "c_s[6] vol"])
    th = lmp.last_thermo()
    lmp.close()
    sigma = np.zeros((3, 3))
    for i in range(3):
        for j in range(i + 1, 3):
            lvec = pos[i] - pos[j]
            dist = np.linalg.norm(lvec)
            delta = 2 * r - dist
            if delta <= 0:
                continue
            n = 4.0 / 3.0 * estar * math.sqrt(r / 2 * delta) * delta     # eq. (1)
            f = n * lvec / dist                                           # on i, repulsive
            sigma -= np.outer(f, lvec)
    vol = 8e-3 ** 3
    sigma /= vol
    assert np.count_nonzero(sigma) > 4            # two contacts, off-diagonal terms present
    p = [th[f"c_s[{k}]"] for k in range(1, 7)]
    lammps_sigma = -np.array([[p[0], p[3], p[4]], [p[3], p[1], p[5]], [p[4], p[5], p[2]]])
    assert lammps_sigma == pytest.approx(sigma, rel=1e-12, abs=1e-12 * np.abs(sigma).max())


def test_geometric_density_counts_each_overlap_once():
    """c_dp3d_state[4] is the lens volume of the overlaps: two spherical caps."""
    r1, r2, d = 1.0e-3, 1.5e-3, 2.3e-3
    lmp = sphere_scene([(1, 0.0, 0.0, 0.0, 2 * r1), (1, d, 0.0, 0.0, 2 * r2)],
                       ["pair_coeff 1 1 hertz 1e9"], boundary="p p p", half_edge=4e-3,
                       after=["compute st all dp3d/state",
                              "thermo_style custom step c_st[1] c_st[4]"])
    th = lmp.last_thermo()
    lmp.close()
    x = (d * d + r1 * r1 - r2 * r2) / (2 * d)        # plane of the intersection circle
    h1, h2 = r1 - x, r2 - (d - x)

    def cap(r, h):
        return math.pi * h * h * (3 * r - h) / 3

    assert th["c_st[1]"] == 1
    assert th["c_st[4]"] == pytest.approx(cap(r1, h1) + cap(r2, h2), rel=1e-12)


@pytest.mark.parametrize("upscale,factor", [("0.0000E+00", 0.0), ("0.2000E+01", 2.0)])
def test_upscale_none_or_multiplier(tmp_path, upscale, factor):
    import shutil

    from dp3d_lmp.translators.input_dp3d import parse_input_text

    case_dir = ROOT / "examples" / "elastic_compaction"
    case, coord = load_case(case_dir)
    computed = translate(case, coord, case_dir).numerics.mass_scale
    text = (case_dir / "input_dp3D").read_text().replace("upscale(1)=0.1000E+01",
                                                          f"upscale(1)={upscale}")
    edited = translate(parse_input_text(text, str(tmp_path / "input_dp3D")), coord, tmp_path)
    expected = 1.0 if factor == 0.0 else factor * computed
    assert edited.numerics.mass_scale == pytest.approx(expected, rel=1e-12)
    shutil.rmtree(tmp_path, ignore_errors=True)


def test_rotation_and_velocity_keywords_reach_the_input(tmp_path):
    from dp3d_lmp.translators.input_dp3d import parse_input_text

    case_dir = ROOT / "examples" / "elastic_compaction"
    _, coord = load_case(case_dir)
    text = (case_dir / "input_dp3D").read_text().replace(
        "# constant_velocity gravity thermal\nnone",
        "# constant_velocity gravity thermal\nno_rotation\nconstant_velocity")
    lmp = translate(parse_input_text(text), coord, tmp_path).case_lmp
    assert "fix dp3d_integrate all nve\n" in lmp + "\n"     # no rotations integrated
    assert "velocity constant" in lmp                      # v = l0 epsdot


@pytest.mark.parametrize("fixed_dt, warns", [(0.05, True), (0.005, False)])
def test_a_fixed_dt_far_above_the_safe_step_warns(fixed_dt, warns):
    """Guide 2.7's fixed_dt=0.05 s, with the masses dp3d-lmp computes for its 0.5 mm
    particles (Rayleigh time ~0.09 s), is 0.57 of the Rayleigh time: a warning that names
    safe_dt (above 0.2 of it); a tenth of that step passes silently."""
    from dp3d_lmp.translators.numerics import choose_numerics

    n = choose_numerics(r_min=4.75e-4, d_mean=1e-3, materials={1: Material(1e11, 0.34, 7890.0)},
                        estar_max=5.65e10, strain_rate=1e-4, safe_dt=0.1, upscale=1.0,
                        fixed_dt=fixed_dt)
    assert n.timestep == fixed_dt
    assert ("WARNING: fixed_dt=" in n.warning and "safe_dt=" in n.warning) == warns
    assert (fixed_dt / n.critical_time > 0.2) == warns


@pytest.mark.parametrize("friction, law", [("shear", "shear"), ("Hertz_Mindlin", "mindlin")])
def test_shear_friction_translates_to_a_law_that_sticks(tmp_path, friction, law):
    """`shear` sticks as Hertz_Mindlin does (dp3D 3.6, docs/contact_laws.md): it gets G*
    and a contact history, as Mindlin does."""
    from dp3d_lmp.translators.input_dp3d import parse_input_text
    from dp3d_lmp.translators.numerics import effective_shear_modulus

    case_dir = ROOT / "examples" / "elastic_compaction"
    _, coord = load_case(case_dir)
    text = (case_dir / "input_dp3D").read_text()
    for a, b in (("\nHertz_Mindlin\n", f"\n{friction}\n"), ("frict(1,1)=0.", "frict(1,1)=0.1")):
        assert a in text, a
        text = text.replace(a, b)
    lmp = translate(parse_input_text(text), coord, tmp_path).case_lmp
    gs = effective_shear_modulus(0.2e12, 0.3, 0.2e12, 0.3)
    assert f" {law} {gs:.10e} {0.1:.10e}" in lmp
