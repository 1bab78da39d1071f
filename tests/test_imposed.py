"""Motions and forces imposed on single particles (guide 2.12-2.13; fix dp3d/imposed,
translators/imposed.py): on free spheres against what the keywords say, and a cantilever
of bonded spheres (guide 2.13's fiber, written here with six spheres) against the
deflection of its bonds' moments (eq. 37)."""

import math
import subprocess
import sys
from pathlib import Path

from mpi4py import MPI  # noqa: F401

import pytest
from conftest import read_rows

from dp3d_lmp.translators.coordfile import CoordFile, CoordObject, ObjectKind, Particle

from scenes import sphere_scene

R = 1.0e-4


def _free_spheres(fix_words: str, steps: int, dt: float = 1.0e-3):
    lmp = sphere_scene([(1, 0.0, 0.0, 0.0, 2 * R), (1, 5 * R, 0.0, 0.0, 2 * R)],
                       ["pair_coeff 1 1 hertz 1e11"],
                       after=[f"timestep {dt!r}", "fix n all nve/sphere",
                              "set atom 1 omega 3.0 0 0", "velocity all set 1e-3 2e-3 0",
                              f"fix imposed all dp3d/imposed {fix_words}"], run0=False)
    lmp.command(f"run {steps}")
    out = {k: lmp.numpy.extract_atom(k)[:2].copy() for k in ("x", "v", "f", "omega")}
    lmp.close()
    return out


def test_an_imposed_velocity_moves_the_particle_by_v_dt():
    """deltax=1,V: particle 1 moves along x at V (m/s, as dp3D 3.6 reads it), whatever its
    velocity was; its other components, and particle 2, keep theirs."""
    out = _free_spheres("velocity 1 x -2.0e-3", 100)
    assert out["x"][0][0] == pytest.approx(-2.0e-3 * 100 * 1.0e-3, rel=1e-12)
    assert out["x"][0][1] == pytest.approx(2.0e-3 * 0.1, rel=1e-12)
    assert out["x"][1][0] == pytest.approx(5 * R + 1.0e-3 * 0.1, rel=1e-12)


def test_an_imposed_rotation_stops_the_particle_turning():
    out = _free_spheres("rotation 1", 10)
    assert list(out["omega"][0]) == [0.0, 0.0, 0.0]


def test_a_force_rate_grows_the_force_with_time():
    """deltaFz=2,RATE: a force RATE t on particle 2 (dF = RATE dt each step, guide 2.13)."""
    out = _free_spheres("force_rate 2 z 5.0e-6", 40)
    assert out["f"][1][2] == pytest.approx(5.0e-6 * 40 * 1.0e-3, rel=1e-12)
    assert out["f"][0][2] == 0.0


# ---------------------------------------------------------------- a fiber through dp3d-lmp
SPHERES, SPACING = 6, 0.0192307       # mm: the spacing of the release's fiber20
RADIUS, KN, KT = 0.01, 3.1416e9, 3.1416e8


def fiber_input(rate: float, end: float) -> str:
    from dp3d_cases import SEPARATOR

    blocks = [
        ("# coordinate file:", "fiber"), ("# mode key word:", "elasto_plasticity"),
        ("# general key words:", "none"),
        ("# elasto_plasticiy and jamming key words:", "bonds"),
        ("# bond key words:", "stiffness\nRankine"), ("# friction model:", "Hertz_Mindlin"),
        ("# adhesion model:", "DMT"), ("# simulation termination:", f"time>={end:.4E}"),
        ("# writing coordinate files:", f"time={end / 10:.4E}"),
        ("# writing output files:", f"time={end / 10:.4E}"),
        ("# writing contact history files:", "end"),
        ("# periodic conditions:", "0x0y0z"),
        ("# loading conditions (Pa for stress):",
         "epsxdot=0.0000E+00\nepsydot=0.0000E+00\nepszdot=0.0000E+00"),
        ("# imposed disp. (i,m/s), rotation (i,0.), force (i,N/s) on part i:",
         f"deltax=1,0.\ndeltay=1,0.\ndeltaz=1,0.\ndeltar=1,0.\ndeltaFz={SPHERES},{rate:.4E}"),
        ("# bond stiffnesses (tension and shear) (Pa):",
         f"K_N(0)={KN:.5E}\nK_T(0)={KN:.5E}\nK_N(2)={KN:.5E}\nK_T(2)={KT:.5E}"),
        ("# plastic parameters (Pa for stress):",
         "sigy(0)=0.8000E+33\nsigy(2)=0.8000E+33\nMstrain=0.0000E+00"),
        ("# friction parameters:", "frict(0,2)=0.0000E+00\nfrict(2,2)=0.0000E+00"),
        ("# work of adhesion parameters (J.m-2):", "adhes(0,2)=0.\nadhes(2,2)=0."),
        ("# bond strength in tension (Pa):", "sig_N(0,2)=20.0E+30\nsig_N(2,2)=20.0E+30"),
        ("# bond strength in shear (Pa):", "sig_T(0,2)=20.0E+30\nsig_T(2,2)=20.0E+30"),
        ("# density (g.mm-3):", "ro(2)=1.0E-03"),
        ("# affine motion conditions:", "0x0y0z"),
        ("# control of strain-rates for quasi-static conditions:", "none"),
        ("# numerical parameters:", "fixed_dt=0.1\nupscale(1)=0.1000E+01\ndamping=0.5000E-01"),
    ]
    return "".join(f"{head}\n{body}\n{SEPARATOR}\n" for head, body in blocks)


def write_fiber(folder: Path, rate: float, end: float) -> None:
    from dp3d_lmp.translators.coordfile import format_coord, in_millimetres

    folder.mkdir(parents=True)
    y0 = SPACING * (SPHERES - 1) / 2
    particles = tuple(Particle(2, "cu^" if k == SPHERES - 1 else "cu", 0.0, y0 - k * SPACING,
                               0.0, RADIUS) for k in range(SPHERES))
    # two planes far above and below, bounding the box as the release's do (no particle
    # touches them)
    coord = CoordFile(box=(-0.06, -0.1, -0.2, 0.06, 0.1, 0.2), particles=particles,
                      objects=tuple(CoordObject(0, ObjectKind.PLANE, (0.0, 0.0, nz, 0.19))
                                    for nz in (1.0, -1.0)),
                      bonds=tuple((k, k + 1) for k in range(1, SPHERES)), bond_type="geom")
    (folder / "fiber").write_text(format_coord(in_millimetres(coord, "mm")))
    (folder / "input_dp3D").write_text(fiber_input(rate, end))


def cantilever_deflection(force: float) -> float:
    """The free end's deflection (m) of SPHERES spheres held at the first, a force at the
    last: each bond turns by its moment over 2 K_N R*^3 (eq. 37) and slides by the shear
    force over 2 K_T R* (eq. 35), R* = R/2, the moment arm of bond k from the end
    s (n - k - 1/2)."""
    s, rstar = SPACING * 1e-3, RADIUS * 1e-3 / 2
    k_bend, k_shear = 2 * KN * rstar ** 3, 2 * KT * rstar
    arms = [s * (SPHERES - k - 0.5) for k in range(1, SPHERES)]
    return force * sum(d * d for d in arms) / k_bend + force * (SPHERES - 1) / k_shear


@pytest.mark.scene
def test_a_cantilever_of_bonds_bends_as_its_moments_say(tmp_path):
    """Guide 2.13 with six spheres: the first held (deltax= deltay= deltaz= deltar=), a force
    growing at the last (deltaFz=). Its _spy z follows the bonds' bending (eq. 37) and
    shear (eq. 35) to 2 % while the deflection is small (below 0.05 of the length): 0.987
    of it at every output (the tangential springs, whose lever arm R is not s/2, stiffen
    the bending a little)."""
    rate, end = 2.0e-9, 5.0e4
    folder = tmp_path / "fiber"
    write_fiber(folder, rate, end)
    subprocess.run([str(Path(sys.executable).parent / "dp3d-lmp"), str(folder)], check=True,
                   capture_output=True)
    rows = read_rows(folder / "output" / f"_spy{SPHERES:07d}")
    length = SPACING * (SPHERES - 1) * 1e-3
    checked = 0
    for r in rows[3:]:
        force = rate * r["time(s)"]
        z = r["z(micron)"] * 1e-6
        assert z == pytest.approx(cantilever_deflection(force), rel=2e-2)
        assert z < 0.05 * length
        checked += 1
    assert checked >= 5
    cstatus = read_rows(folder / "output" / "cstatus")
    assert cstatus[-1]["C17bonded"] == SPHERES - 1
    assert math.isfinite(rows[-1]["x(micron)"]) and rows[-1]["x(micron)"] == 0.0
