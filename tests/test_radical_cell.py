"""compute dp3d/radical_cell: the radical Voronoi cells of large_dens's local density
(guide 2.7, eq. 18) bounded by the objects as dp3D 3.6's voro++ cells are (a plane, or the
plane tangent to a cylinder or sphere at the point nearest the particle). Checked against
LAMMPS's own voro++ (compute voronoi/atom) on a periodic packing, and against cells known
in closed form in walled containers."""

import math
import subprocess
import sys
from pathlib import Path

from mpi4py import MPI  # noqa: F401

import lammps
import numpy as np
import pytest

from dp3d_lmp.translators.coordfile import CoordFile, CoordObject, ObjectKind, Particle, write_coord

BIN = Path(sys.executable).parent


def cells(positions, radii, box, boundary, container, cutoff, extra=()):
    """The per-particle volumes of compute dp3d/radical_cell (and of compute voronoi/atom)."""
    lmp = lammps.lammps(cmdargs=["-screen", "none", "-log", "none"])
    try:
        for c in ("units si", "atom_style sphere", "atom_modify map array sort 0 0",
                  f"boundary {boundary}", "region b block " + " ".join(
                      f"{box[k]:.17g} {box[k + 3]:.17g}" for k in range(3)),
                  "create_box 1 b", f"comm_modify cutoff {1.05 * cutoff:.17g}",
                  f"neighbor {0.1 * cutoff:.17g} bin"):
            lmp.command(c)
        for k, (p, r) in enumerate(zip(positions, radii, strict=True)):
            lmp.command(f"create_atoms 1 single {p[0]:.17g} {p[1]:.17g} {p[2]:.17g} units box")
            lmp.command(f"set atom {k + 1} diameter {2 * r:.17g}")
        for c in extra:
            lmp.command(c)
        lmp.command("variable r atom radius")
        lmp.command("compute voro all voronoi/atom radius v_r")
        lmp.command(f"compute cell all dp3d/radical_cell cutoff {cutoff:.17g} {container}")
        if not any(c.startswith("pair_style") for c in extra):
            lmp.command("pair_style zero 1e-30")
            lmp.command("pair_coeff * *")
        lmp.command("run 0 post no")
        ours = np.array(lmp.gather("c_cell", 1, 1))
        voro = np.array(lmp.gather("c_voro", 1, 2)).reshape(-1, 2)[:, 0]
    finally:
        lmp.close()
    return ours, voro


def test_periodic_cells_are_lammps_voro_plus_plus_cells():
    """150 spheres of radii 0.4-0.6 mm placed at random without overlap in a periodic cube
    (each cell then holds its sphere's centre): each cell equals voro++'s (compute
    voronoi/atom radius) to 1e-12, and they fill the box. (With overlaps allowed, a sphere
    deep inside a larger one has no power cell; voro++ then, on some runs, gives it a
    volume larger than the box: measured, 1 run in 4.)"""
    rng = np.random.default_rng(7)
    side = 6e-3
    x, r = np.empty((0, 3)), np.empty(0)
    while len(x) < 150:
        p, rad = rng.uniform(0.0, side, 3), rng.uniform(0.4e-3, 0.6e-3)
        d = np.linalg.norm((p - x + side / 2) % side - side / 2, axis=1)   # nearest image
        if np.all(d > rad + r):
            x, r = np.vstack([x, p]), np.append(r, rad)
    ours, voro = cells(x, r, [0, 0, 0, side, side, side], "p p p", "", 6 * r.max())
    np.testing.assert_allclose(ours, voro, rtol=1e-12)
    assert ours.sum() == pytest.approx(side ** 3, rel=1e-12)


def test_two_unequal_spheres_between_six_planes_meet_at_their_radical_plane():
    """Spheres of radii r1, r2 at x = -d/2, +d/2 in the cube |x|, |y|, |z| < L of six plane
    walls: the cells meet at the radical plane x = -d/2 + (d^2 + r1^2 - r2^2)/(2d)."""
    big, side, d, r1, r2 = 0.01, 2e-3, 1.5e-3, 0.6e-3, 0.4e-3
    walls = " ".join(f"plane {a} {b} {c} {side!r}" for a, b, c in
                     ((1, 0, 0), (-1, 0, 0), (0, 1, 0), (0, -1, 0), (0, 0, 1), (0, 0, -1)))
    ours, _ = cells([(-d / 2, 0, 0), (d / 2, 0, 0)], [r1, r2], [-big] * 3 + [big] * 3,
                    "f f f", f"extent none {walls}", 0.02)
    x_r = -d / 2 + (d * d + r1 * r1 - r2 * r2) / (2 * d)
    area = (2 * side) ** 2
    assert ours == pytest.approx([area * (x_r + side), area * (side - x_r)], rel=1e-12)


@pytest.mark.parametrize("apart", [0, 400, 600])
def test_cells_bounded_by_the_cutoff_meet_at_the_radical_plane_however_the_bins(apart):
    """Two pairs of spheres, APART cutoffs from each other along x, no walls: each cell is
    the cube of half-side the cutoff c about its centre cut by the pair's radical plane,
    (2c)^2 (c + x_r) and (2c)^2 (c + d - x_r). The far pair spreads the particles over so many
    bins of a third of the cutoff that the compute takes half (400) or whole (600) cutoffs
    for bins: the cells are the same."""
    c, d, r1, r2 = 2e-3, 1.5e-3, 0.6e-3, 0.4e-3
    x0 = apart * c
    pairs = [(0.0, 0.0, 0.0), (d, 0.0, 0.0)] + ([(x0, 0.0, 0.0), (x0 + d, 0.0, 0.0)]
                                               if apart else [])
    radii = [r1, r2] * (2 if apart else 1)
    ours, _ = cells(pairs, radii, [-0.01, -0.01, -0.01, x0 + 0.01, 0.01, 0.01], "f f f",
                    "extent none", c)
    x_r = (d * d + r1 * r1 - r2 * r2) / (2 * d)
    expected = [4 * c * c * (c + x_r), 4 * c * c * (c + d - x_r)] * (2 if apart else 1)
    assert ours == pytest.approx(expected, rel=1e-12)


def test_a_ring_in_a_cylinder_has_the_cells_of_its_tangent_planes():
    """Six equal spheres at radius rho < Rc, 60 degrees apart, in a cylinder of radius Rc
    along z between planes at z = -h, +h (boundary f, extent none): each cell is the wedge of
    60 degrees cut by the plane tangent to the cylinder, of volume Rc^2 tan(30 deg) 2h
    (voro++'s cylinder wall: 2 sqrt(3) Rc^2 2h in all, 10 % above pi Rc^2 2h)."""
    rc, h, rho, r = 3e-3, 1e-3, 2e-3, 0.5e-3
    x = [(rho * math.cos(k * math.pi / 3), rho * math.sin(k * math.pi / 3), 0.3e-3)
         for k in range(6)]
    ours, _ = cells(x, [r] * 6, [-0.01] * 3 + [0.01] * 3, "f f f",
                    f"extent none cylinder 0 0 0 0 0 1 {rc!r} inside plane 0 0 1 {h!r} "
                    f"plane 0 0 -1 {h!r}", 0.02)
    assert ours == pytest.approx([rc * rc * math.tan(math.pi / 6) * 2 * h] * 6, rel=1e-12)


def test_box_faces_bound_the_axes_they_are_asked_to():
    """One sphere, the box faces normal to x and y and two planes in z: the cell is the box
    section times the distance between the planes; with neither box nor extent it is the
    cutoff's cube."""
    half, cut = 2e-3, 0.01
    planes = "plane 0 0 1 1e-3 plane 0 0 -1 3e-3"
    ours, _ = cells([(0.5e-3, 0, 0)], [0.5e-3], [-half] * 3 + [half] * 3, "f f f",
                    f"extent none box xy {planes}", cut)
    assert ours[0] == pytest.approx((2 * half) ** 2 * 4e-3, rel=1e-12)
    ours, _ = cells([(0.5e-3, 0, 0)], [0.5e-3], [-half] * 3 + [half] * 3, "f f f",
                    f"extent none box none {planes}", cut)
    assert ours[0] == pytest.approx((2 * cut) ** 2 * 4e-3, rel=1e-12)


def test_the_particles_extent_bounds_the_cells_by_default():
    """dp3D 3.6's voro++ container (measured on its p4kpartp5_voronoi_dens): on each
    non-periodic axis the particles' extent, min(x - r) to max(x + r). Two spheres of
    radii r1 > r2 on the x axis, planes farther away in z: the cells meet at the radical
    plane and end at -d/2 - r1 and d/2 + r2 in x, at +-r1 in y and z; 'extent z' alone
    leaves x and y to the cutoff."""
    d, r1, r2, cut = 1.5e-3, 0.6e-3, 0.4e-3, 0.01
    walls = "plane 0 0 1 2e-3 plane 0 0 -1 2e-3"
    ours, _ = cells([(-d / 2, 0, 0), (d / 2, 0, 0)], [r1, r2], [-cut] * 3 + [cut] * 3,
                    "f f f", walls, cut)
    x_r = -d / 2 + (d * d + r1 * r1 - r2 * r2) / (2 * d)
    section = (2 * r1) ** 2          # y and z from -r1 to r1
    assert ours == pytest.approx([section * (x_r + d / 2 + r1), section * (d / 2 + r2 - x_r)],
                                 rel=1e-12)
    ours, _ = cells([(-d / 2, 0, 0), (d / 2, 0, 0)], [r1, r2], [-cut] * 3 + [cut] * 3,
                    "f f f", f"extent z {walls}", cut)
    section = 2 * cut * 2 * r1
    assert ours == pytest.approx([section * (x_r + d / 2 + cut), section * (d / 2 + cut - x_r)],
                                 rel=1e-12)


def test_an_object_bounds_the_cells_where_it_is_now():
    """A fix dp3d/object plane (normal +z, R(t) = R0 exp(VR t), eq. 66) above one particle
    that it never touches: after 500 steps the cell reaches R(t), not R0."""
    r0, vr, dt, half = 4e-3, -0.2, 1e-3, 2e-3
    ours, _ = cells([(0, 0, 0)], [0.5e-3], [-half] * 3 + [half] * 3, "f f f",
                    "extent none box xy plane 0 0 -1 1e-3 object top", 0.01,
                    extra=("pair_style dp3d", "pair_coeff * * hertz 1e11", "set atom 1 mass 1",
                           f"fix top all dp3d/object plane 0 0 1 {r0!r} 1 rate 0 0 0 {vr!r}",
                           f"timestep {dt!r}", "run 500 post no"))
    area = (2 * half) ** 2
    assert ours[0] == pytest.approx(area * (1e-3 + r0 * math.exp(vr * 500 * dt)), rel=1e-9)


def test_dp3d_lmp_voronoi_bounds_the_cells_by_the_files_objects(tmp_path):
    """'dp3d-lmp voronoi' on a dp3D file holding a ring of four spheres, its cylinder and two
    pistons (mm, no input_dp3D beside it: the objects make x, y, z non-periodic), written
    as dp3D 3.6 writes the file (no header, 'n 0.xxxxxxxxxxxxE+00'). The cells are bounded
    as dp3D's: by the objects and by the particles' extent. Each cell is the wedge of 90
    degrees cut at the extent rho + r (inside the cylinder's tangent plane at Rc), area
    (rho + r)^2, and in z the extent 2r (inside the pistons at -h, h)."""
    rc, h, rho, r = 3.0, 1.0, 2.0, 0.5
    particles = tuple(Particle(1, "cu", rho * math.cos(k * math.pi / 2),
                               rho * math.sin(k * math.pi / 2), 0.3, r) for k in range(4))
    objects = (CoordObject(0, ObjectKind.CYLINDER, (0.0, 0.0, 1.0, rc), axis_point=(0.0, 0.0, 0.0)),
               CoordObject(0, "plane", (0.0, 0.0, 1.0, h)),
               CoordObject(0, "plane", (0.0, 0.0, -1.0, h)))
    write_coord(CoordFile((-rc, -rc, -h, rc, rc, h), particles, objects), tmp_path / "ring")
    subprocess.run([str(BIN / "dp3d-lmp"), "voronoi", str(tmp_path / "ring")], check=True,
                   capture_output=True)
    lines = (tmp_path / "ring_voronoi_dens").read_text().splitlines()
    expected = 4 / 3 * math.pi * r ** 3 / ((rho + r) ** 2 * 2 * r)
    assert expected == pytest.approx(0.0837758, rel=1e-6)     # 0.08..., E-01 as dp3D writes it
    assert lines == [f"{k:8d}  0.{round(expected * 1e13):012d}E-01" for k in range(1, 5)]
