"""Coordinate files (guide section 4, Fig. 29): round trips and clear errors."""

from pathlib import Path

import pytest

from dp3d_lmp.translators.coordfile import (
    CoordObject,
    ObjectKind,
    format_coord,
    parse_coord_text,
    read_coord,
)
from dp3d_lmp.translators.errors import Dp3dInputError

FIG29 = Path(__file__).parent / "data" / "fig29_coord.txt"


def test_fig29_content():
    c = read_coord(FIG29)
    assert (c.n_particles, len(c.objects), len(c.bonds)) == (10, 3, 8)
    assert c.mean_radius == pytest.approx(0.499682833026e-04)
    assert [p.tagged for p in c.particles].count(True) == 3
    assert c.particles[8].tagged and c.particles[8].spied      # 'cu^*'
    assert c.particles[7].spied and not c.particles[7].tagged  # 'cu^'
    plane, plane2, cyl = c.objects
    assert plane.kind == ObjectKind.PLANE and plane.params == (0.0, 0.0, 1.0, 0.167772889903e-03)
    assert plane2.params[2] == -1.0
    assert cyl.kind == ObjectKind.CYLINDER and cyl.axis_point == (0.0, 0.0, 0.0)
    assert (5, 12) in c.bonds               # particle 5 bonded to object 12
    assert c.bond_type == "Coble"


def test_round_trip_same_content_then_same_bytes():
    c = read_coord(FIG29)
    text = format_coord(c)
    again = parse_coord_text(text)
    assert again == c
    assert format_coord(again) == text


def test_motion_lines_extra_columns_and_flags_round_trip():
    text = """particles: 2 objects: 2 bonded contacts: 1 mean radius: 0.1E-02
-0.1E-01 -0.1E-01 -0.1E-01 0.1E-01 0.1E-01 0.1E-01
1 cu+ 0.1E-02 0. 0. 0.1E-02 7 0.25E+00
2 ni^ -0.1E-02 0. 0. 0.1E-02 5 0.50E+00
list of objects:
*****
0 plane 0.0E+00 0.0E+00 1.0E+00 0.5E-02
. srate 0.0E+00 0.0E+00 0.0E+00 -0.1E-04
. irate 0.0E+00 1.0E-05 0.0E+00 0.0E+00
. stress_ref
*****
0 sphere 0.1E-02 0.1E-02 0.1E-02 0.2E-02
. slave 3
*****
bonded contacts (i,j): 1 geom
  1 4
"""
    c = parse_coord_text(text)
    assert c.particles[0].marked and c.particles[0].extra == ("7", "0.25E+00")
    plane, sphere = c.objects
    assert [m.kind for m in plane.motions] == ["srate", "irate"]
    assert plane.stress_ref and sphere.kind == ObjectKind.SPHERE and sphere.slave_of == 3
    assert c.bond_type == "geom"
    out = format_coord(c)
    assert parse_coord_text(out) == c and format_coord(parse_coord_text(out)) == out


HEAD = "particles: {n} objects: {m} bonded contacts: {b} mean radius: 0.1E-02\n" \
       "-0.1E-01 -0.1E-01 -0.1E-01 0.1E-01 0.1E-01 0.1E-01\n"
P1 = "1 cu 0.1E-02 0. 0. 0.1E-02\n"


@pytest.mark.parametrize("text,message", [
    (HEAD.format(n=2, m=0, b=0) + P1, "announces 2 particles but 1 particle lines follow"),
    (HEAD.format(n=1, m=0, b=0) + "1 qq 0. 0. 0. 0.1E-02\n", "unknown label 'qq'"),
    (HEAD.format(n=1, m=0, b=0) + "1 cu NaN 0. 0. 0.1E-02\n", "expected a finite real number"),
    (HEAD.format(n=1, m=0, b=0) + "1 cu 0. 0. 0. -0.1E-02\n", "radius must be > 0"),
    (HEAD.format(n=1, m=0, b=0) + "1 cu 0. 0. 0. 0.\n", "radius must be > 0"),
    (HEAD.format(n=1, m=1, b=0) + P1 + "list of objects:\n*****\n0 cube 0. 0. 1. 0.1\n*****\n",
     "unknown object label 'cube'"),
    (HEAD.format(n=1, m=0, b=1) + P1 + "bonded contacts (i,j): 1 Coble\n 1 3\n",
     "bond 1-3 names 3, but there are only 1 particles and 0 objects"),
    (HEAD.format(n=1, m=2, b=0) + P1 + "list of objects:\n*****\n0 plane 0. 0. 1. 0.1\n*****\n",
     "announces 2 objects but 1 are listed"),
    (HEAD.format(n=1, m=1, b=0) + P1 + "list of objects:\n*****\n0 plane 0. 0. 2. 0.1\n*****\n",
     "is not a unit vector"),
    (HEAD.format(n=1, m=1, b=0) + P1 + "list of objects:\n*****\n0 cylin 0. 0. 1. 0.1\n*****\n",
     "missing its 'C_cyl x y z' line"),
])
def test_broken_coordinate_files(text, message):
    with pytest.raises(Dp3dInputError) as err:
        parse_coord_text(text, "coords")
    assert message in str(err.value)
    assert str(err.value).startswith("coords:")


def test_bond_pairs_past_the_announced_count_are_ignored_as_dp3d_does():
    """dp3D 3.6 reads as many bond pairs as 'bonded contacts (i,j): B' announces and ignores
    the lines after them (measured 2026-12-15: the release's toughness example announces
    32522 and lists 32893 distinct pairs; dp3D_seq's _coord0000 of it lists 32522 and its
    log counts 'bonds 32522'). We read the same, count the rest and say so."""
    text = (HEAD.format(n=3, m=0, b=1) + P1 * 3
            + "bonded contacts (i,j): 1 Coble\n 1 2\n 2 3\n 1 3\n")
    c = parse_coord_text(text, "coords")
    assert c.bonds == ((1, 2),) and c.ignored_bond_lines == 2
    assert format_coord(c).splitlines()[-2:] == ["bonded contacts (i,j):      1 Coble",
                                                 "     1      2"]
    # a shorter list than announced is still an error
    with pytest.raises(Dp3dInputError, match="announces 3 bonds but 2 follow"):
        parse_coord_text(HEAD.format(n=3, m=0, b=3) + P1 * 3
                         + "bonded contacts (i,j): 3 Coble\n 1 2\n 2 3\n", "coords")


def test_an_object_made_in_the_files_words_is_of_the_one_vocabulary():
    """Scripts build objects as the coordinate file spells them (examples/*/make_coord.py):
    CoordObject takes 'cylin' and 'spher' and holds ObjectKind, which the writers spell back
    as the file does."""
    cyl = CoordObject(0, "cylin", (0.0, 0.0, 1.0, 0.3), axis_point=(0.0, 0.0, 0.0))
    assert cyl.kind is ObjectKind.CYLINDER and cyl == CoordObject(
        0, ObjectKind.CYLINDER, (0.0, 0.0, 1.0, 0.3), axis_point=(0.0, 0.0, 0.0))
    assert CoordObject(0, "sphere", (0.0, 0.0, 0.0, 1.0)).kind is ObjectKind.SPHERE
    with pytest.raises(ValueError, match="object kind 'cube'"):
        CoordObject(0, "cube", (0.0, 0.0, 0.0, 1.0))
