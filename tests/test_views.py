"""Views that tell the truth (vdp3D, guide 3.1): the XYZ cell is the periodic box along
periodic axes and the container along walled ones, with pbc saying which; the objects are
drawn; colour bars carry units; -disp of a lone _coord says its zeros mean nothing."""

import json
import math
from pathlib import Path

import numpy as np
import pytest

from dp3d_lmp.info import periodicity
from dp3d_lmp.outlines import object_outlines, view_cell
from dp3d_lmp.translators.coordfile import (
    CoordFile,
    CoordObject,
    ObjectKind,
    Particle,
    format_coord,
)
from dp3d_lmp.view import colour_bar_label, displacement_without_reference, view

R_OUT, R_IN, HALF_Z = 5.0, 1.5, 2.0          # mm


def _walled_packing() -> CoordFile:
    """Particles in the annulus between two cylinders along z (periodic along z), the box
    as LAMMPS's shrink-wrap leaves it: the particles' extent, not the container."""
    rng = np.random.default_rng(3)
    parts = []
    while len(parts) < 40:
        x, y = rng.uniform(-R_OUT, R_OUT, 2)
        if R_IN + 0.5 < math.hypot(x, y) < R_OUT - 0.5:
            parts.append(Particle(1, "cu", float(x), float(y), float(rng.uniform(-HALF_Z, HALF_Z)),
                                  0.4))
    xs = [p.x for p in parts]
    ys = [p.y for p in parts]
    box = (min(xs) - 0.4, min(ys) - 0.4, -HALF_Z, max(xs) + 0.4, max(ys) + 0.4, HALF_Z)
    cyl = [CoordObject(0, ObjectKind.CYLINDER, (0.0, 0.0, 1.0, r), (0.0, 0.0, 0.0))
           for r in (R_OUT, R_IN)]
    return CoordFile(box=box, particles=tuple(parts), objects=tuple(cyl))


def _run_folder(tmp_path: Path, c: CoordFile, periodic: list[bool]) -> Path:
    """A _coord in a run's output folder, whose lammps/dp3d_case.json says the periodicity."""
    (tmp_path / "lammps").mkdir()
    (tmp_path / "lammps" / "dp3d_case.json").write_text(json.dumps({"periodic": periodic}))
    path = tmp_path / "_coord0002"
    path.write_text(format_coord(c))
    return path


def test_the_cell_of_a_walled_axis_is_its_container():
    c = _walled_packing()
    lo, hi = view_cell(c, (False, False, True))
    assert lo == pytest.approx([-R_OUT, -R_OUT, -HALF_Z]) and hi == pytest.approx(
        [R_OUT, R_OUT, HALF_Z])
    # two planes normal to x at x = -3 and x = 4 (n.x = r, n outward, guide 4.3)
    planes = (CoordObject(0, "plane", (-1.0, 0.0, 0.0, 3.0)),
              CoordObject(0, "plane", (1.0, 0.0, 0.0, 4.0)))
    boxed = CoordFile(box=c.box, particles=c.particles, objects=planes)
    lo, hi = view_cell(boxed, (False, True, True))
    assert (lo[0], hi[0]) == (-3.0, 4.0) and (lo[1], hi[1]) == (c.box[1], c.box[4])
    # an axis neither periodic nor walled: the particles' extent
    lo, hi = view_cell(boxed, (False, False, True))
    assert lo[1] == pytest.approx(min(p.y - p.radius for p in c.particles))


def test_objects_are_outlined_where_they_are():
    c = _walled_packing()
    lo, hi = view_cell(c, (False, False, True))
    lines = object_outlines(c, lo, hi)
    radii = sorted({round(float(np.hypot(*pt[:2])), 9) for line in lines for pt in line})
    assert radii == [R_IN, R_OUT]                      # every point on one of the cylinders
    assert {float(pt[2]) for line in lines for pt in line} == {-HALF_Z, HALF_Z}
    plane = CoordObject(0, "plane", (0.0, 0.0, -1.0, 1.5))     # z = -1.5
    (square,) = object_outlines(CoordFile(box=c.box, particles=c.particles,
                                          objects=(plane,)), lo, hi)
    assert set(square[:, 2]) == {-1.5} and len(square) == 5


def test_xyz_cell_and_pbc_follow_the_run(tmp_path):
    c = _walled_packing()
    path = _run_folder(tmp_path, c, [False, False, True])
    assert periodicity(path)[0] == (False, False, True)
    xyz, png = view(path, "z")
    head = xyz.read_text().splitlines()[1]
    assert 'pbc="F F T"' in head
    lattice = [float(v) for v in head.split('Lattice="')[1].split('"')[0].split()]
    assert lattice[0] == pytest.approx(2 * R_OUT) and lattice[8] == pytest.approx(2 * HALF_Z)
    origin = [float(v) for v in head.split('Origin="')[1].split('"')[0].split()]
    assert origin == pytest.approx([-R_OUT, -R_OUT, -HALF_Z])
    # the cylinders are drawn (matplotlib's tab:red, dashed), beyond the particles
    import matplotlib.image as mpimg

    img = mpimg.imread(png)[..., :3]
    red = (np.abs(img - np.array([0.839, 0.153, 0.157])).max(axis=2) < 0.12)
    assert red.sum() > 500, red.sum()


def test_a_case_without_run_metadata_is_assumed_periodic(tmp_path):
    path = tmp_path / "p"
    path.write_text(format_coord(_walled_packing()))
    flags, said = periodicity(path)
    assert flags == (True, True, True) and "assumed" in said


def test_colour_bars_carry_units():
    c = _walled_packing()
    assert colour_bar_label(c, "displacement_z") == "displacement z (mm)"
    assert colour_bar_label(c, "radius") == "radius (mm)"
    assert colour_bar_label(c, "max_normal_force") == "max normal force (N)"
    assert colour_bar_label(c, "sig_zz") == "sigma_zz (Pa)"
    assert colour_bar_label(c, "coordination") == "coordination (contacts)"


def test_disp_of_a_lone_coord_file_is_said_to_be_zero(tmp_path):
    c = _walled_packing()
    first = tmp_path / "_coord0001"
    first.write_text(format_coord(c))
    assert "every displacement is zero" in displacement_without_reference(first, "disp")
    assert displacement_without_reference(first, "z") is None
    later = tmp_path / "_coord0002"
    later.write_text(format_coord(c))
    assert displacement_without_reference(later, "dispx") is None
