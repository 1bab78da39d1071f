"""The strains dp3D 3.6 prints and stops on, and the volume it divides by inside a cylinder
(translators/printed_strain.py, docs/outputs.md "Strains").

dp3D figures used here, measured on dp3D_seq (release dp3D 3.6) with the scene that
`diagonal_pair` writes (two spheres of R = 0.1 mm on a diagonal, between two planes at
z = +-0.18 mm, inside a fixed cylinder of radius 0.3 mm along z, epszdot=-1e-3,
frictionless): its first tstress row reads C1rou 0.289352, the particles' radial extent
(0.06 + 0.1 mm) and not the cylinder's radius setting the volume; C4epsz is 2.000 times
-1e-3 t; C2epsx is ln of the particles' extent in x over its start.
"""

from __future__ import annotations

import math
import subprocess

import pytest
from conftest import BIN, read_rows
from dp3d_cases import write_case

from dp3d_lmp.translators.coordfile import CoordFile, CoordObject, ObjectKind, Particle, read_coord
from dp3d_lmp.translators.objects import ObjectFix
from dp3d_lmp.translators.printed_strain import printed_strain_commands

R = 0.1                      # mm
OFFSET = 0.06                # mm, the centres' distance from the axis
DP3D_FIRST_DENSITY = 0.289352


def diagonal_pair(folder):
    """The scene of the module's docstring, in dp3D 3.6's files."""
    c = OFFSET / math.sqrt(2.0)
    coord = CoordFile(box=(-0.3, -0.3, -0.18, 0.3, 0.3, 0.18),
                      particles=(Particle(1, "cu", -c, -c, -0.08, R),
                                 Particle(1, "cu", c, c, 0.08, R)),
                      objects=(CoordObject(0, "plane", (0.0, 0.0, 1.0, 0.18), stress_ref=True),
                               CoordObject(0, "plane", (0.0, 0.0, -1.0, 0.18)),
                               CoordObject(0, ObjectKind.CYLINDER, (0.0, 0.0, 1.0, 0.3),
                                           axis_point=(0.0, 0.0, 0.0))))
    write_case(folder, coord, name="pair")


def _cylinder(number: int, radius: float, inside: bool = True,
              default_motion: bool = True) -> ObjectFix:
    return ObjectFix(f"dp3d_obj{number}", number, 2, 1 if inside else -1, (), "cylinder",
                     radius, False, default_motion)


SPHERES = [(-1e-4, 0.0, 0.0, 1e-4), (2e-4, 0.0, 0.0, 1e-4)]


def _defined(lines: list[str], name: str) -> str:
    return next(ln.split(" equal ", 1)[1] for ln in lines if ln.startswith(f"variable {name} "))


@pytest.mark.parametrize("cylinders, factor", [(0, ""), (1, "2*"), (2, "3*")])
def test_the_axis_along_cylinders_counts_once_more_per_cylinder(cylinders, factor):
    objects = [_cylinder(3 + k, 1e-3 * (1 + k), inside=k == 0) for k in range(cylinders)]
    lines = printed_strain_commands(objects, (-1e-3, -1e-3, -1e-3), set(), SPHERES)
    assert _defined(lines, "dp3d_epsz") == f"{factor}v_dp3d_eps_zz"


def test_across_a_fixed_cylinder_the_particles_extent_across_a_moving_one_its_radius():
    fixed = printed_strain_commands([_cylinder(3, 1e-3)], (0.0, 0.0, -1e-3), set(), SPHERES)
    extent0 = 5e-4                               # from -2e-4 to 3e-4 (m)
    assert _defined(fixed, "dp3d_epsx") == (
        f"ln((c_dp3d_extent_hi[1]-c_dp3d_extent_lo[1])/{extent0:.16e})")
    assert "variable dp3d_hi_x atom x+radius" in fixed
    assert "compute dp3d_extent_lo all reduce min v_dp3d_lo_x v_dp3d_lo_y" in fixed
    for rates, controlled, motion in (((-1e-3, -1e-3, 0.0), set(), True),
                                      ((0.0, 0.0, -1e-3), {0, 1}, True),
                                      ((0.0, 0.0, -1e-3), set(), False)):
        moving = printed_strain_commands([_cylinder(3, 1e-3, default_motion=motion)], rates,
                                         controlled, SPHERES)
        assert _defined(moving, "dp3d_epsx") == f"ln(f_dp3d_obj3[4]/{1e-3:.16e})"
        assert not any("extent" in ln for ln in moving)


def test_no_cylinder_no_extra_computes():
    lines = printed_strain_commands([], (-1e-3, 0.0, 0.0), set(), SPHERES)
    assert [_defined(lines, f"dp3d_eps{a}") for a in "xyz"] == [
        f"v_dp3d_eps_{a}{a}" for a in "xyz"]
    assert not any(ln.startswith("compute") for ln in lines)


@pytest.mark.scene
def test_two_spheres_in_a_fixed_cylinder_print_and_stop_as_dp3d(tmp_path):
    case = tmp_path / "pair"
    diagonal_pair(case)
    out = subprocess.run([str(BIN / "dp3d-lmp"), str(case)], capture_output=True, text=True,
                         timeout=600)
    assert out.returncode == 0, out.stdout + out.stderr
    rows = read_rows(case / "output" / "tstress")
    # the volume: pi (the particles' radial extent)^2 times the gap, not the cylinder's
    assert rows[0]["C1rou"] == pytest.approx(DP3D_FIRST_DENSITY, abs=5e-7)
    assert rows[0]["density"] == pytest.approx(
        2 * 4 / 3 * math.pi * R ** 3 / (math.pi * (OFFSET + R) ** 2 * 0.36), rel=1e-9)
    for r in rows[1:]:
        # one cylinder along z: twice the planes' strain -1e-3 t (4 digits in dp3D's
        # column), the planes moving (our eps_zz: the length the volume divides by, the
        # smaller of their gap and the particles' extent)
        assert r["C4epsz"] == pytest.approx(2.0 * -1e-3 * r["time"], rel=5e-4)
        assert r["eps_zz"] <= -1e-3 * r["time"] * (1.0 - 1e-6)
    # across the fixed cylinder: the particles' extent, here from the last _coord file,
    # written at the end with the last row
    last = rows[-1]
    end = read_coord(sorted((case / "output").glob("_coord[0-9]*"))[-1])
    extent = (max(p.x + p.radius for p in end.particles)
              - min(p.x - p.radius for p in end.particles))
    extent0 = 2 * (OFFSET / math.sqrt(2.0) + R)
    assert extent > extent0 * 1.001                # frictionless: they slid apart
    assert last["C2epsx"] == pytest.approx(math.log(extent / extent0), rel=5e-4)
    # epsilon>=0.02 stops on the printed strains, as dp3D does
    printed = max(abs(last["C2epsx"]), abs(last["C3epsy"]), abs(last["C4epsz"]))
    before = rows[-2]
    assert printed >= 0.02 > max(abs(before["C2epsx"]), abs(before["C4epsz"]))
