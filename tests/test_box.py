"""fix dp3d/box: strain rates, affine axes, the affine slip of contacts, pressure control."""

import math
import shutil
import subprocess
import sys
from pathlib import Path

from mpi4py import MPI  # noqa: F401

import numpy as np
import pytest
from conftest import read_rows, run_edited_example

from dp3d_lmp.translators.coordfile import read_coord

from scenes import sphere_scene

ROOT = Path(__file__).resolve().parents[1]
BIN = Path(sys.executable).parent


def box_lmp(fix_args, positions, dt=1e-3, diameter=1e-4, pair="pair_coeff * * hertz 1e9"):
    return sphere_scene([(1, *map(float, p), diameter) for p in positions], [pair],
                        pair_style="dp3d" + (" affine yes" if "mindlin" in pair else ""),
                        boundary="p p p", run0=False,
                        after=["compute s all pressure NULL virial", f"timestep {dt!r}",
                               f"fix b all dp3d/box {fix_args}"])


def test_true_strain_rate_and_affine_axes():
    rate, dt, steps = -0.2, 1e-3, 500
    lmp = box_lmp(f"x rate {rate} z rate {rate} affine 1 1 0", [(0.004, 0.0, 0.004)], dt)
    lmp.command(f"run {steps}")
    t = steps * dt
    box = lmp.extract_box()
    lx = box[1][0] - box[0][0]
    assert lx == pytest.approx(0.02 * math.exp(rate * t), rel=1e-12)    # L = L0 exp(epsdot t)
    x = lmp.numpy.extract_atom("x")[0]
    assert x[0] == pytest.approx(0.004 * math.exp(rate * t), rel=1e-12)  # affine on x
    assert x[2] == pytest.approx(0.004, rel=1e-15)                       # not on z
    assert lmp.numpy.extract_fix("b", 0, 1, 3) == pytest.approx(2 * rate)  # volumetric rate
    lmp.close()


def test_constant_velocity():
    rate, dt, steps = -0.2, 1e-3, 500
    lmp = box_lmp(f"y rate {rate} velocity constant", [(0.0, 0.0, 0.0)], dt)
    lmp.command(f"run {steps}")
    box = lmp.extract_box()
    assert box[1][1] - box[0][1] == pytest.approx(0.02 * (1 + rate * steps * dt), rel=1e-12)
    lmp.close()


def test_affine_slip_of_a_sheared_contact():
    """A pair at 45 degrees under pure shear (x extends, y shortens) slides tangentially at
    epsdot * r; with the affine correction the Mindlin force grows as 8 G* a epsdot r t
    (docs/references.md section 4), although the particles have no velocity."""
    d, delta, rate, dt, steps = 1e-4, 1e-7, 1e-2, 1e-6, 50
    r = d - delta
    c = r / math.sqrt(2.0) / 2.0
    gstar, mu = 1e9, 1.0
    lmp = box_lmp(f"x rate {rate} y rate {-rate}", [(-c, -c, 0.0), (c, c, 0.0)], dt, d,
                  f"pair_coeff * * hertz 1e9 mindlin {gstar} {mu}")
    lmp.command(f"run {steps}")
    f = lmp.numpy.extract_atom("f")[:2]
    n = np.array([1.0, 1.0, 0.0]) / math.sqrt(2.0)
    ft = f[1] - np.dot(f[1], n) * n
    a = math.sqrt(d / 4.0 * delta)
    expected = 8.0 * gstar * a * rate * r * steps * dt
    assert np.linalg.norm(ft) == pytest.approx(expected, rel=1e-3)
    lmp.close()


def test_the_kinetic_energy_holds_the_affine_field_as_dp3ds():
    """compute dp3d/kinetic_energy: 1/2 m |v + g (x - c)|^2, g the affine axes' rates (the
    box's h_rate / h), c the box's centre; 0 on an axis that is not affine. Two spheres at
    rest, apart, in a box strained on x (affine) and z (not): the energy is the affine
    field's on x alone, whatever their own velocity there; and a velocity adds as it
    should."""
    rate, dt, d = -0.2, 1e-3, 1e-4
    pos = [(0.004, 0.001, 0.003), (-0.002, -0.005, -0.006)]
    lmp = box_lmp(f"x rate {rate} z rate {rate} affine 1 0 0", pos, dt, d,
                  "pair_coeff * * hertz 1e9")
    lmp.command("compute ke_dp3d all dp3d/kinetic_energy")
    g = (math.exp(rate * dt) - 1.0) / dt    # the next step's h_rate / h of the true rate

    def affine_energy(vz: float) -> float:
        lmp.command("run 1")
        mass = lmp.numpy.extract_atom("rmass")[:2]
        x = lmp.numpy.extract_atom("x")[:2]
        box = lmp.extract_box()
        centre = 0.5 * (box[0][0] + box[1][0])
        expected = sum(0.5 * m * ((g * (p[0] - centre)) ** 2 + vz ** 2)
                       for m, p in zip(mass, x, strict=True))
        assert expected > 0.0
        return lmp.extract_compute("ke_dp3d", 0, 0) / expected

    assert affine_energy(0.0) == pytest.approx(1.0, rel=1e-9)
    lmp.command("velocity all set 0.0 0.0 1e-3")    # z: no affine field there
    assert affine_energy(1e-3) == pytest.approx(1.0, rel=1e-9)
    lmp.close()


def test_dp3ds_kinetic_energy_column_holds_the_affine_field():
    """dp3D 3.6 measured (dp3D_seq, 2026-12-24): two spheres of R = 0.1 mm overlapping by
    2e-3 R along the diagonal of the x-z plane (centres at -+(R - 1e-3 R)/sqrt(2) on x and
    z), in a periodic box strained at epsxdot = -1e-3 /s (affine 1x1y1z, its masses: the
    density 2372 s^2 x 0.7 MPa / L0^2). Their own velocities are 1e-6 mm/s and less; its
    first tstress row has C26kin_mJ = 0.1721E-02: the affine field's energy, epsxdot x, per
    particle, with v in mm/s (0.7 % off at its first step, the spheres already moving)."""
    from dp3d_lmp import dp3d_tables as t
    from dp3d_lmp.translators.numerics import DP3D_MASS_CONSTANT, DP3D_MASS_PRESSURE_FLOOR

    radius = 1.0e-4
    x = (radius - 1e-3 * radius) / math.sqrt(2.0)
    density = DP3D_MASS_CONSTANT * DP3D_MASS_PRESSURE_FLOOR / radius ** 2
    mass = density * 4.0 / 3.0 * math.pi * radius ** 3
    kinetic = 2 * 0.5 * mass * (1e-3 * x) ** 2
    assert t.dp3d_kinetic_energy({"kin_energy_dp3d": kinetic, "rot_energy": 0.0,
                                  "atoms": 2}) == pytest.approx(
        0.1721e-2, rel=1e-2)


def _run_case(tmp_path, edit):
    case = run_edited_example(tmp_path, edit)
    return case, read_rows(case / "output" / "tstress")


def coordination_without_rattlers(coord) -> float:
    """Mean contact number of the particles with at least 4 contacts, found recursively."""
    x = np.array([[p.x, p.y, p.z] for p in coord.particles])
    rad = np.array([p.radius for p in coord.particles])
    box = np.array(coord.box[3:]) - np.array(coord.box[:3])
    d = x[:, None, :] - x[None, :, :]
    d -= box * np.round(d / box)
    touching = np.linalg.norm(d, axis=2) < rad[:, None] + rad[None, :]
    np.fill_diagonal(touching, False)
    keep = np.ones(len(x), bool)
    while True:
        z = (touching & keep[None, :]).sum(axis=1)
        drop = keep & (z < 4)
        if not drop.any():
            break
        keep &= ~drop
    return float(z[keep].mean())


@pytest.mark.scene
def test_pressure_control_jams_a_frictionless_packing(tmp_path):
    """pressure=1 MPa: the proportional controller reaches and holds the pressure; the
    frictionless packing jams near phi_J = 0.64 with isostatic Z = 6 (docs/references.md
    section 6)."""
    case, rows = _run_case(tmp_path, lambda s: s.replace(
        "density>=0.6700E+00", "epsvdot<=0.1000E-07\ntime>=0.2000E+05").replace(
        "epszdot=-0.1000E-03", "epszdot=-0.1000E-03\npressure=0.1000E+07"))
    last = rows[-1]
    assert last["time"] < 2.0e4                          # stopped on epsvdot, not on time
    assert last["pressure"] == pytest.approx(1.0e6, rel=1e-3)
    assert 0.62 <= last["density"] <= 0.65
    coord = read_coord(sorted((case / "output").glob("_coord*"))[-1])
    z = coordination_without_rattlers(coord)
    assert 5.7 <= z <= 6.3


@pytest.mark.scene
def test_axis_stress_control(tmp_path):
    """sigzz=-1 MPa (tension positive) on z, the other axes held: sigma_zz reaches it."""
    case, rows = _run_case(tmp_path, lambda s: s.replace(
        "density>=0.6700E+00", "epsvdot<=0.1000E-08\ntime>=0.2000E+05").replace(
        "epsxdot=-0.1000E-03\nepsydot=-0.1000E-03\nepszdot=-0.1000E-03",
        "epsxdot=0.\nepsydot=0.\nepszdot=-0.1000E-02\nsigzz=-0.1000E+07"))
    last = rows[-1]
    assert last["sig_zz"] == pytest.approx(-1.0e6, rel=1e-2)
    assert last["eps_xx"] == 0.0 and last["eps_zz"] < 0.0


@pytest.mark.scene
def test_pid_controller_reaches_and_holds_the_pressure(tmp_path):
    case, rows = _run_case(tmp_path, lambda s: s.replace(
        "density>=0.6700E+00", "time>=0.4000E+04").replace(
        "# constant_velocity gravity thermal\nnone", "# constant_velocity gravity thermal\n"
        "PID_controller").replace(
        "epszdot=-0.1000E-03", "epszdot=-0.1000E-03\npressure=0.1000E+07"))
    lmp = (case / "output" / "lammps" / "case.lmp").read_text()
    assert " pid " in lmp
    held = [r["pressure"] for r in rows if r["time"] >= 3.0e3]
    assert held, "the run reaches the holding period"
    assert max(abs(p - 1.0e6) for p in held) <= 0.02e6


def test_equal_stress_is_refused_with_its_reason(tmp_path):
    with pytest.raises(AssertionError, match="equal_stress=1"):
        _run_case(tmp_path, lambda s: s.replace("epszdot=-0.1000E-03",
                                                "epszdot=-0.1000E-03\nequal_stress=1"))


@pytest.mark.scene
def test_jamming_of_400_frictionless_monodisperse_spheres(tmp_path):
    """Frictionless monodisperse jamming: phi in [0.62, 0.65], Z in [5.7, 6.3] without
    rattlers (O'Hern et al. 2003; docs/references.md section 6)."""
    from dp3d_lmp.translators.gas import generate_gas

    case = tmp_path / "jam"
    shutil.copytree(ROOT / "examples" / "elastic_compaction", case,
                    ignore=shutil.ignore_patterns("output", "lammps", "gas200"))
    (case / "input_gas").write_text(
        "# coordinate file:\ngas200\n# packing density to reach:\npacking_density=0.30\n"
        "# boundary conditions:\n1x1y1z\n# size distribution:\nplus_minus\n"
        "# prop. of class (particle sizes in microm) 1:\nnumber=400\nmat=1\nname=cu\n"
        "particle_size=100.\ndeviation=0.\n# random seed:\nrandom_seed=5\n")
    generate_gas(case)
    p = case / "input_dp3D"
    p.write_text(p.read_text().replace(
        "density>=0.6700E+00", "epsvdot<=0.1000E-07\ntime>=0.2000E+05").replace(
        "epszdot=-0.1000E-03", "epszdot=-0.1000E-03\npressure=0.1000E+07"))
    out = subprocess.run([str(BIN / "dp3d-lmp"), str(case)], capture_output=True, text=True,
                         timeout=600)
    assert out.returncode == 0, out.stdout + out.stderr
    coord = read_coord(sorted((case / "output").glob("_coord*"))[-1])
    phi = sum(4.0 / 3.0 * math.pi * q.radius ** 3 for q in coord.particles) / np.prod(
        np.array(coord.box[3:]) - np.array(coord.box[:3]))
    assert 0.62 <= phi <= 0.65
    assert 5.7 <= coordination_without_rattlers(coord) <= 6.3


def test_an_axis_stress_without_a_rate_gets_dp3d_s(example_copy):
    """sigzz= with no epszdot=: dp3D 3.6 gives its controller 1e-4 /s (its log's 'loading,
    strnx,strny,strnz' line, a chain under sigxx= alone, 2026-12-25), and so does dp3d-lmp,
    signed as the target, with a note; an axis without a target keeps its 0."""
    from dp3d_lmp.case_io import translate_case

    p = example_copy / "input_dp3D"
    text = p.read_text()
    old = "epsxdot=-0.1000E-03\nepsydot=-0.1000E-03\nepszdot=-0.1000E-03"
    assert old in text
    p.write_text(text.replace(old, "epsxdot=0.\nsigzz=-0.1000E+07"))
    tr = translate_case(example_copy)
    assert "dp3d/box z stress -1.0000000000e+06 -1.0000000000e-04" in tr.case_lmp
    assert " x rate" not in tr.case_lmp and " y rate" not in tr.case_lmp
    assert any("sigzz= without epszdot=: its controller's strain rate is 0.0001 /s" in n
               for n in tr.notes)
