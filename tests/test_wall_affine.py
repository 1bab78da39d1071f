"""Affine motion between two planes (guide 6, '# affine motion conditions:'), as dp3D 3.6
does it: measured with dp3D_seq on the scene below (two spheres of R = 0.1 mm at z = +-1.5 R,
not touching, between planes at z = +-4 R closing at epszdot = -1e-3, affine 1x1y1z), whose
_coord files put the spheres at 0.375 times the planes' position at every output
(0.148504502711 with the planes at 0.396012007228): the particles follow the planes'
strain, about their mid-plane, without touching anything."""

from __future__ import annotations

import math
import subprocess

import pytest
from conftest import BIN, read_rows
from dp3d_cases import write_case

from dp3d_lmp.translators.coordfile import CoordFile, CoordObject, ObjectKind, Particle, read_coord

R = 0.1     # mm


def two_free_spheres(folder, affine: str = "1x1y1z"):
    coord = CoordFile(box=(-0.15, -0.15, -4 * R, 0.15, 0.15, 4 * R),
                      particles=(Particle(1, "cu", 0.0, 0.0, -1.5 * R, R),
                                 Particle(1, "cu", 0.0, 0.0, 1.5 * R, R)),
                      objects=(CoordObject(0, "plane", (0.0, 0.0, 1.0, 4 * R), stress_ref=True),
                               CoordObject(0, "plane", (0.0, 0.0, -1.0, 4 * R))))
    write_case(folder, coord, {"# periodic conditions:": "1x1y0z",
                               "# simulation termination:": "epsilon>=0.2000E-01",
                               "# writing coordinate files:": "epsilon=0.5000E-02",
                               "# affine motion conditions:": affine})


def _run(case, *options):
    out = subprocess.run([str(BIN / "dp3d-lmp"), str(case), *options], capture_output=True,
                         text=True, timeout=600)
    assert out.returncode == 0, out.stdout + out.stderr
    return sorted((case / "output").glob("_coord[0-9]*"))


@pytest.mark.scene
def test_free_spheres_follow_the_closing_planes_as_dp3d_moves_them(tmp_path):
    two_free_spheres(tmp_path / "pair")
    coords = _run(tmp_path / "pair", "--wall-affine", "yes")
    assert len(coords) >= 4
    lmp_in = (tmp_path / "pair" / "output" / "lammps" / "case.lmp").read_text()
    assert "fix dp3d_wall_affine_z all dp3d/wall_affine dp3d_obj3 dp3d_obj4 z" in lmp_in
    for path in coords[1:]:
        c = read_coord(path)
        top = c.box[5]                        # the planes are the box of a walled axis
        assert top < 4 * R                    # they have closed in
        for p, z0 in zip(c.particles, (-1.5 * R, 1.5 * R), strict=True):
            assert p.z == pytest.approx(z0 / (4 * R) * top, rel=1e-9)   # 0.375 of the plane's
    # their kinetic energy as dp3D counts it, C26kin_mJ, is the affine field's, (epszdot z)^2
    # about the mid-plane, though LAMMPS's velocities are 0: it goes with z^2, the planes'
    rows = read_rows(tmp_path / "pair" / "output" / "tstress")[1:]
    assert all(r["kin_energy"] == 0.0 and r["C26kin_mJ"] > 0.0 for r in rows)
    # the rates as dp3D writes them: the planes' (objects.walled_strain_rates), not the box's
    for r in rows:
        assert (r["C20epsxdot"], r["C21epsydot"]) == (0.0, 0.0)
        assert r["C22epszdot"] == r["C23epsvdot"] == pytest.approx(-1e-3, rel=1e-3)
        assert r["C24Ddot"] == pytest.approx(1e-3 * r["C1rou"], rel=1e-3)
    first = rows[0]
    for r in rows[1:]:
        assert r["C26kin_mJ"] / first["C26kin_mJ"] == pytest.approx(
            math.exp(2.0 * (r["C4epsz"] - first["C4epsz"])), rel=1.5e-3)    # 4 digits
    # the volume: the spheres' extent in z, 2 (1.5 R exp(eps) + R), not the planes' gap,
    # whose strain C4epsz is (dp3D_seq on this scene, 2026-12-25: C1rou 0.186168, the
    # extent's, at the start and 0.186392 at C4epsz -2.001E-03, where the gap gives 0.1164)
    rows = read_rows(tmp_path / "pair" / "output" / "tstress")
    assert rows[0]["C1rou"] == pytest.approx(0.186168, abs=5e-7)
    solid = 2 * 4.0 / 3.0 * math.pi * R ** 3
    for r in rows:
        extent = 2 * (1.5 * R * math.exp(r["C4epsz"]) + R)
        assert r["C1rou"] == pytest.approx(solid / (0.3 * 0.3 * extent), abs=1e-6)


@pytest.mark.scene
def test_without_affine_motion_on_z_or_by_default_they_stay(tmp_path):
    for name, affine, options in (("no_z", "1x1y0z", ("--wall-affine", "yes")),
                                  ("default", "1x1y1z", ())):
        two_free_spheres(tmp_path / name, affine)
        last = read_coord(_run(tmp_path / name, *options)[-1])
        assert last.box[5] < 4 * R
        assert [p.z for p in last.particles] == pytest.approx([-1.5 * R, 1.5 * R], rel=1e-12)



def test_object_slip_words_go_to_the_objects_it_names(tmp_path):
    """--object-slip affine: 'slip affine' on every object's fix; affine-planes: on the
    planes only (the cylinder keeps the particle's velocity); with friction only."""
    from dp3d_lmp.translators.coordfile import read_coord as read
    from dp3d_lmp.translators.input_dp3d import parse_input_dp3d
    from dp3d_lmp.translators.lammps_input import translate

    coord = CoordFile(box=(-0.3, -0.3, -0.18, 0.3, 0.3, 0.18),
                      particles=(Particle(1, "cu", 0.0, 0.0, -0.08, R),
                                 Particle(1, "cu", 0.0, 0.0, 0.08, R)),
                      objects=(CoordObject(0, "plane", (0.0, 0.0, 1.0, 0.18), stress_ref=True),
                               CoordObject(0, "plane", (0.0, 0.0, -1.0, 0.18)),
                               CoordObject(0, ObjectKind.CYLINDER, (0.0, 0.0, 1.0, 0.3),
                                           axis_point=(0.0, 0.0, 0.0))))
    for mu, slip, expected in (("0.3", "affine", 3), ("0.3", "affine-planes", 2),
                               ("0.3", "particle", 0), ("0.", "affine", 0)):
        case = write_case(tmp_path / f"{slip}_{mu}", coord, {
            "# friction parameters:": f"frict(1,1)={mu}\nfrict(0,1)={mu}"}, name="pair")
        tr = translate(parse_input_dp3d(case / "input_dp3D"), read(case / "pair"), case,
                       plastic_options={"object_slip": slip})
        fixes = [ln for ln in tr.case_lmp.splitlines() if "dp3d/object" in ln]
        assert sum(ln.endswith(" slip affine") or " slip affine " in ln
                   for ln in fixes) == expected, (slip, mu)
