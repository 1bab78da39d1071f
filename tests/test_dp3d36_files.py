"""dp3D 3.6's own file layouts, on files this test writes in that layout (the release's
files are not copied: it has no licence). What the layouts look like was read off the
release's examples and off the files dp3D_seq 3.6 writes (docs/outputs.md)."""

from pathlib import Path

import pytest

from dp3d_lmp.case_io import translate_case
from dp3d_lmp.translators.coordfile import (
    CoordFile,
    CoordObject,
    ObjectKind,
    Particle,
    format_coord,
    in_millimetres,
    parse_coord_text,
)
from dp3d_lmp.translators.errors import Dp3dInputError, NotSupportedYet
from dp3d_lmp.translators.input_dp3d import parse_input_dp3d
from dp3d_lmp.translators.strength import sigma_star

SEP = "_" * 70
BANNER = "#" * 70


def input_36(termination: str = "density>=0.6400E+00", general: str = "none",
             mode: str = "elasto_plasticity", extra_numerics: str = "") -> str:
    """An input_dp3D in dp3D 3.6's layout: banners, separators, comment lines listing more
    keywords, dp3D's own class spelling, Fortran numbers, a Latin-1 byte in a comment."""
    return f"""{BANNER}
#                   simulation conditions                            #
{BANNER}
# coordinate file:
pack36
{SEP}
# mode key word:
# jamming elasto_plasticity viscoplasticity sintering
{mode}
{SEP}
# general key words:
# none stress_ref large_dens no_rotation rot_aoR= constant_velocity
# gravity PID_controller thermal use_init_velocities oriented
{general}
{SEP}
{BANNER}
#                           models                                   #
{BANNER}
# elasto_plasticiy and jamming key words:
# none bonds no_elasticity
none
{SEP}
# friction model:
# Hertz_Mindlin Coulomb shear
Hertz_Mindlin
{SEP}
# adhesion model:
# DMT JKR
JKR
{SEP}
# simulation termination:
# density<= density>= epsilon>= pressure<= pressure>= epsvdot<= aoR>=
{termination}
{SEP}
# writing coordinate files:
# density= epsilon= pressure= aoR= time= timestep= sigxx= sigyy=
none
{SEP}
# writing output files:
# sigzz= Temp= none end (>= or <=)
timestep=1.E+02
{SEP}
# writing contact history files:
none
{SEP}
# periodic conditions:
# 1x1y1z 1x1y0z 1x0y0z 1x0y1z 0x1y1z 0x1y0z 0x0y1z 0x0y0z
1x1y1z
{SEP}
# loading conditions (Pa for stress):
# epsxdot= epsydot= epszdot= sigxx= sigyy= sigzz= equal_stress=
epsxdot=-0.
epsydot=0.
epszdot=-0.1000E-05
{SEP}
{BANNER}
#                         materials (from 0,1,2, ... to 9)           #
{BANNER}
# elastic parameters (Pa for stress):
# E(1)= poisson(1)= delta_c(1)= fact_mult(1)=
E(1)=100.E+09  # a comment after the value, as dp3D's thermal_dilatation example has
poisson(1)=.3
{SEP}
# plastic parameters (Pa for stress):
# sigy(1)= Mstrain= Nvisco= beta2=
sigy(1)=0.4000E+09
Mstrain=0.
Nvisco=0.0000E+00
{SEP}
# friction parameters:
frict(1,1)=.3
{SEP}
# work of adhesion parameters (J.m-2):
adhes(1,1)=0.
{SEP}
# density (g.mm-3):
# ro(1)= correct_fact(1)=
ro(1)=0.8706E-02
correct_fact(1)=1.
{SEP}
# affine motion conditions:
# rigid_motion=
1x1y1z
{SEP}
# control of strain-rates for quasi-static conditions:
none
{SEP}
# numerical parameters (particle sizes in \xb5m):
# upscale(1)= safe_dt= damping= fixed_dt= max_dt= random_seed=
safe_dt=0.1000E+00
upscale(1)=0.1000E+01
damping=0.5000E-01
random_seed=3.
{extra_numerics}{SEP}
"""


def packing_36(radius_mm: float = 0.1, n: int = 8) -> CoordFile:
    """A simple cubic packing of touching spheres, written the way dp3D 3.6 writes one."""
    side = 2 * radius_mm * 0.999
    parts = []
    for k in range(n):
        i, j, m = k % 2, (k // 2) % 2, k // 4
        parts.append(Particle(1, "cu", (i - 0.5) * side, (j - 0.5) * side, (m - 0.5) * side,
                              radius_mm))
    c = CoordFile(box=(-side, -side, -side, side, side, side), particles=tuple(parts))
    return in_millimetres(c, "mm")


def write_case(tmp_path: Path, text: str, coord: CoordFile | None = None) -> Path:
    (tmp_path / "input_dp3D").write_bytes(text.encode("latin-1"))
    (tmp_path / "pack36").write_text(format_coord(coord or packing_36()))
    return tmp_path


def test_input_in_the_36_layout_is_read(tmp_path):
    case = parse_input_dp3d(write_case(tmp_path, input_36(general="large_dens\nno_rotation"))
                            / "input_dp3D")
    assert case.coordinate_file == "pack36"
    assert case.value("general key words", "large_dens") == 1.0     # bare: d1 = 1
    assert "no_rotation" in case.flags("general key words")
    assert case.flags("elasto_plasticity and jamming key words") == ("none",)
    assert case.material_values("elastic parameters", "E") == {1: 100e9}
    assert case.material_values("elastic parameters", "poisson") == {1: 0.3}
    assert case.strain_rates == (0.0, 0.0, -1e-6)
    assert case.value("numerical parameters", "random_seed") == 3
    assert case.schedule("writing output files") == ("timestep", 100)


def test_an_empty_class_is_dp3ds_error_too(tmp_path):
    with pytest.raises(Dp3dInputError, match="simulation termination:' is given no keyword "
                       r"\(dp3D 3.6 stops on such a file too\)"):
        parse_input_dp3d(write_case(tmp_path, input_36(termination="# sig_T(1,1)="))
                         / "input_dp3D")


def test_a_misspelt_class_is_still_an_error(tmp_path):
    text = input_36().replace("# friction model:", "# frictoin model:")
    with pytest.raises(Dp3dInputError, match="unknown keyword class '# frictoin model:'"):
        parse_input_dp3d(write_case(tmp_path, text) / "input_dp3D")


def test_keywords_of_the_36_comment_lines_are_refused_with_their_reason(tmp_path):
    from dp3d_lmp.translators.support import check_supported

    case = parse_input_dp3d(write_case(tmp_path, input_36(extra_numerics="max_dt=1.E-03\n"))
                            / "input_dp3D")
    with pytest.raises(NotSupportedYet, match="max_dt.*not defined by the guide"):
        check_supported(case)
    # Temp>= is the sintering mode's temperature: refused in the others, with its reason
    from dp3d_lmp.translators.sintering import outside_sintering

    case = parse_input_dp3d(write_case(tmp_path, input_36(termination="Temp>=500."))
                            / "input_dp3D")
    check_supported(case)
    with pytest.raises(NotSupportedYet, match=f"Temp in the {case.mode} mode"):
        outside_sintering(case)


def test_coordinate_file_36_round_trips_byte_for_byte():
    c = in_millimetres(CoordFile(
        box=(-1e-3, -1e-3, -2e-3, 1e-3, 1e-3, 2e-3),
        particles=(Particle(1, "cu", 1e-4, 0.0, 0.0, 1e-4, tagged=True, spied=True),
                   Particle(1, "cu", -1e-4, 0.0, 0.0, 1e-4)),
        objects=(CoordObject(0, ObjectKind.CYLINDER, (0.0, 0.0, 1.0, 1e-3), (0.0, 0.0, 0.0),
                             stress_ref=True),
                 CoordObject(0, "plane", (0.0, 0.0, 1.0, 2e-3))),
        bonds=((1, 2),), bond_type="geom"), "m")
    text = format_coord(c)
    lines = text.splitlines()
    assert lines[0].startswith("particles:        2 objects:        2 bonded_contacts:")
    assert lines[2].split()[:6] == ["mat", "type", "xcenter_mm", "ycenter_mm", "zcenter_mm",
                                    "radius_mm"]
    assert "   stress_ref" in lines and "** *****" in text
    again = parse_coord_text(text)
    assert format_coord(again) == text and parse_coord_text(format_coord(again)) == again
    assert again.particles == c.particles and again.objects == c.objects
    assert again.length_unit == "mm"
    assert again.particles[0].radius == pytest.approx(0.1)          # 1e-4 m is 0.1 mm
    assert again.objects[0].params[3] == pytest.approx(1.0) and again.objects[0].stress_ref


def test_the_older_header_with_dotted_options_is_still_read():
    text = ("particles: 1 objects: 1 bonded contacts: 0 mean radius: 0.1\n"
            "-1. -1. -1. 1. 1. 1.\n1 cu* 0. 0. 0. 0.1\nlist of objects:\n*****\n"
            "0 plane 0. 0. 1. 0.5\n. irate 0. 0. 0. -0.1E-04\n*****\n")
    c = parse_coord_text(text)
    assert c.length_unit is None and c.objects[0].motions[0].kind == "irate"


def test_length_unit_from_the_header_millimetres_without_one(tmp_path):
    case_dir = write_case(tmp_path, input_36())
    tr = translate_case(case_dir)
    assert tr.length_unit == "mm"
    assert any("the column header" in n for n in tr.notes)
    first_atom = tr.data.split("Atoms # sphere")[1].split()[0:3]
    assert float(first_atom[2]) == pytest.approx(2e-4)            # diameter 0.2 mm in m
    headerless = "\n".join(ln for k, ln in enumerate(format_coord(packing_36()).splitlines())
                           if k != 2)
    headerless = headerless.replace("bonded_contacts:", "bonded contacts:").replace(
        "mean_radius:", "mean radius:")
    (tmp_path / "pack36").write_text(headerless)
    tr = translate_case(case_dir)
    # without a header: mm too, as guide section 4 says and dp3D reads it (docs/units.md)
    assert tr.length_unit == "mm" and any("no column header" in n for n in tr.notes)
    assert float(tr.data.split("Atoms # sphere")[1].split()[2]) == pytest.approx(2e-4)
    assert not any("below 1 microm" in n for n in tr.notes)
    tr = translate_case(case_dir, "m")      # an older dp3d-lmp file, in metres
    assert float(tr.data.split("Atoms # sphere")[1].split()[2]) == pytest.approx(0.2)
    # a metre file read in mm, dp3D's unit: every radius below 1 microm is warned of
    metres = "\n".join(ln for k, ln in enumerate(format_coord(packing_36(1e-4)).splitlines())
                       if k != 2)
    (tmp_path / "pack36").write_text(metres)
    notes = translate_case(case_dir).notes
    assert any("below 1 microm" in n and "--length-unit m" in n for n in notes)


def test_a_length_unit_against_the_header_is_an_error(tmp_path):
    with pytest.raises(Dp3dInputError, match="--length-unit m contradicts the column header"):
        translate_case(write_case(tmp_path, input_36()), "m")


def test_use_init_velocities_takes_the_ux_uy_uz_columns(tmp_path):
    c = packing_36()
    parts = list(c.particles)
    parts[0] = Particle(1, "cu", parts[0].x, parts[0].y, parts[0].z, parts[0].radius,
                        extra=("0.0000E+00", "0.1500E+02", "-0.2000E+01", "0.0000E+00"))
    c = CoordFile(box=c.box, particles=tuple(parts), column_header=c.column_header)
    tr = translate_case(write_case(tmp_path, input_36(general="use_init_velocities"), c))
    first = tr.data.split("Velocities")[1].split("\n")[2].split()
    assert first[0] == "1"
    assert [float(v) for v in first[1:4]] == pytest.approx([15e-3, -2e-3, 0.0], rel=1e-15)


def test_eq6_as_dp3d_computes_it(tmp_path):
    """dp3D 3.6 computes eq. (6) with 2^(1-M/2) and sigma* = (s1^-m + s2^-m)^(-1/m)
    (measured on a 4-sphere chain: docs/contact_laws.md); the options give it."""
    tr = translate_case(write_case(tmp_path, input_36()), None,
                        {"prefactor": "storakers", "sigma_mixing": "storakers"})
    assert " prefactor storakers" in tr.case_lmp
    assert any("storakers prefactor" in n and "mixing storakers" in n for n in tr.notes)
    assert sigma_star(4e8, 4e8, 0.0, "storakers") == 4e8          # min at M = 0
    assert sigma_star(4e8, 4e8, 0.0, "printed") == 2e8


def test_a_dp3d_histc_is_read_for_a_restart(tmp_path):
    """dp3D 3.6's own _histc (its layout, written here with made-up values): the touching
    contacts come back with delta_t from C7-C9_deltax, delta_max from C5_h1, the flag from
    cstatus and C3_snap, and N1 from C31_N1 (uN, compression negative); neighbours that do
    not touch (C4_indent = 0) are left out. Measured with dp3D_seq on a chain of four
    spheres: dp3d-lmp restarted from dp3D's last _coord and _histc starts at 0.99998 of
    dp3D's last sigma_xx under large_dens, 0.554 without the _histc
    (benchmarks/restart_from_dp3d.py)."""
    from dp3d_lmp.translators.histc import read_histc, si_history_text, tangential_unit

    names = ("C1_idpt C2_jdpt C3_snap C4_indent C5_h1 C6_hsnap C7_deltax_x C8_deltax_y "
             "C9_deltax_z C21_Ncon C31_N1 C41cstatus")
    rows = ["1 2 0 0.1907E-01 0.1907E-01 0.3307E-03 0.2E-03 0.0000E+00 -0.1E-03 "
            "-0.2588E+07 -0.2588E+07 plastic_ld",
            "1 3 0 0.1000E-01 0.1500E-01 0.1000E-03 0.0E+00 0.0000E+00 0.0E+00 "
            "-0.1000E+07 -0.2000E+07 unload_ld",
            "2 3 2 0.0000E+00 0.1000E-01 0.0000E+00 0.0E+00 0.0000E+00 0.0E+00 "
            "0.0000E+00 0.0000E+00 unknown",
            "2 4 0 0.5000E-02 0.0000E+00 0.0000E+00 0.3E-04 0.1000E-04 0.0E+00 "
            "-0.5000E+05 0.0000E+00 hertzian"]
    p = tmp_path / "pack_histc"
    p.write_text("           4           0           0 3.2 \n" + names + "\n"
                 + "\n".join(rows) + "\n")
    got = read_histc(p, 4, 0, "mm")
    assert [(r.i, r.j) for r in got] == [(1, 2), (1, 3), (2, 4)]
    assert got[0].h == (0.2e-3, 0.0, -0.1e-3) and got[0].delta_max == 0.1907e-1
    assert [r.plastic for r in got] == [1, 1, 0]
    assert got[0].n1 == pytest.approx(2.588) and got[1].n1 == pytest.approx(2.0)
    assert got[0].delta == 0.1907e-1
    assert tangential_unit(p) == "dp3D"
    si = si_history_text(got, 1e-3, True).splitlines()[1].split()
    assert [float(v) for v in si[2:]] == pytest.approx([2e-7, 0.0, -1e-7, 1.907e-5, 1, 2.588])


def test_an_older_dp3d_histc_is_read_by_h1(tmp_path):
    """The release's unl_rel example restarts from a dp3D 1.22 _histc: 31 columns (C13-C15
    Tcon, C28_N1, C31cstatus), every status 'unknown'. dp3D knows a yielded contact by its
    C5_h1 > 0, not by the word: so do we (a contact below its h1 unloads along eq. 10, not
    Hertz). Measured 2026-12-15 on a copy of unl_rel: dp3d-lmp's first pressure 404.6 MPa,
    dp3D's 404.6 (1510 when the word decided)."""
    from dp3d_lmp.translators.histc import read_histc

    names = ("C1_idpt C2_jdpt C3_snap C4_indent C5_h1 C6_hsnap C7_deltax_x C8_deltax_y "
             "C9_deltax_z C10_cxold_x C11_cxold_y C12_cxold_z C13_Tconx C14_Tcony C15_Tconz "
             "C16_clust C17_f C18_f C19_hinit C20_deltathetaN C21_Ncon C22_deltathetaT_x "
             "C23_deltathetaT_y C24_deltathetaT_z C25_transmitf C26_sigrbond(1) "
             "C27_sigrbond(2) C28_N1 C29mati C30matj C31cstatus")
    rest = (" 0.1E+01 0.0E+00 0.0E+00 0.0E+00 0.0E+00 0.0E+00 0 0 0 0.0E+00 0.0E+00 "
            "-0.13E+08 0.0E+00 0.0E+00 0.0E+00 T 0.0E+00 0.0E+00 0.0E+00 1 1 unknown")
    rows = ["1 2 0 0.1650E-01 0.1650E-01 0.0E+00 -0.1E-03 0.0E+00 0.3E-03" + rest,
            "1 3 0 0.1200E-01 0.1500E-01 0.0E+00 0.0E+00 0.0E+00 0.0E+00" + rest,
            "2 3 0 0.1000E-02 0.0000E+00 0.0E+00 0.0E+00 0.0E+00 0.0E+00" + rest]
    p = tmp_path / "pack_histc"
    p.write_text("        3           0           0 1.22\n" + names + "\n"
                 + "\n".join(rows) + "\n")
    got = read_histc(p, 3, 0, "mm")
    assert [r.plastic for r in got] == [1, 1, 0]
    assert [r.delta_max for r in got] == [0.0165, 0.015, 0.0]
    assert got[0].h == (-0.1e-3, 0.0, 0.3e-3)


# Where each of the first 40 cells of a row of dp3D 3.6's own _histc ends (the character
# count from the line's start), and where its status word (C41) starts, measured on the
# _0045_histc that dp3D_seq wrote for the lattice of benchmarks/compare_dp3d_mindlin.py
# (2026-12-15). dp3D reads its _histc back with a fixed format: a row of the same values
# with other widths stops it ('input conversion error, unit 99'), so ours must end each
# cell where dp3D's do.
DP3D_HISTC_CELL_ENDS = (
    8, 16, 24, 39, 54, 69, 84, 99, 114, 129, 144, 159, 174, 189, 199, 214, 220, 226, 246,
    261, 276, 291, 306, 321, 336, 351, 366, 376, 400, 415, 430, 435, 444, 471, 491, 511,
    531, 551, 571, 591)
DP3D_HISTC_STATUS_START = 598


def _written_contacts():
    from dp3d_lmp.translators.histc import ContactHistory, WrittenContact

    return [
        WrittenContact(ContactHistory(1, 2, (1.25e-4, 0.0, -3.5e-5), 2.1e-2, 2, 1.9e-2,
                                      5.2e-2), 2.56, (-0.7, 0.0, 0.2), (1.0, 0.0, 0.0),
                       (1, 2), 0.05, "plast_unl"),
        WrittenContact(ContactHistory(1, 3, (0.0, 0.0, 0.0), 1.1e-3, 0, 1.1e-3, 7.4e-3),
                       0.83, (0.0, 0.0, 0.0), (0.0, 0.6, 0.8), (1, 1), 0.05, "hertzian"),
        WrittenContact(ContactHistory(2, 5, (0.0, 2.0e-6, 0.0), 4.0e-3, 1, 4.0e-3, 1.4e-2),
                       1.5, (0.0, -0.1, 0.0), (0.0, 0.0, 0.0), (2, 3), 0.1, "plastic")]


def test_our_histc_has_dp3d_columns_where_dp3d_reads_them(tmp_path):
    """Our _histc in dp3D 3.6's layout: the count line, dp3D's 41 names, each cell ending
    where dp3D's own end (measured, above), dp3D's units (uN, compression negative) and
    conventions (C5_h1 = 0 on a contact that never yielded, C3_snap = 2 once snapped), and
    our named columns after them. With it, dp3D_seq restarts where dp3d-lmp stopped: a
    plastic chain unloaded below its largest overlap, 1.000000 of our sigma_xx (large_dens
    0.99963; sticking Hertz_Mindlin lattice 1.000000 on sigma_xx and sigma_zz), where
    dp3D's own 4-digit _histc gives 1.0044, 1.015 and 1.13 (benchmarks/restart_in_dp3d.py,
    docs/outputs.md)."""
    from dp3d_lmp.translators.histc import DP3D_HISTC_FIELDS, dp3d_histc_text

    text = dp3d_histc_text(_written_contacts(), "mm", large_dens=False)
    lines = text.splitlines()
    assert lines[0] == "           3           0           0 3.2 "
    names = lines[1].split()
    assert names[:41] == [n for n, _, _ in DP3D_HISTC_FIELDS]
    assert names[3] == "C4_indent" and names[30] == "C31_N1" and names[40] == "C41cstatus"
    for line in lines[2:]:
        starts, pos = [], 0
        for word in line.split():
            starts.append(line.index(word, pos))
            pos = starts[-1] + len(word)
        ends = [b + len(w) for b, w in zip(starts, line.split(), strict=True)]
        assert tuple(ends[:40]) == DP3D_HISTC_CELL_ENDS
        assert starts[40] == DP3D_HISTC_STATUS_START     # left-aligned, as dp3D's A12
        assert len(line.split()) == 41 + 8
    first = lines[2].split()
    assert first[2] == "2" and float(first[3]) == 1.9e-2 and float(first[4]) == 2.1e-2
    assert float(first[20]) == -2.56e6 and float(first[21]) == -0.7e6   # N, T on i (uN)
    assert first[40] == "plast_unl"
    assert float(lines[3].split()[4]) == 0.0           # a hertzian contact: h1 = 0


def test_our_dp3d_layout_histc_round_trips(tmp_path):
    """What we write is what we read: our own columns at full precision; a _histc without
    them (dp3D's columns alone, 7 digits) gives the same contacts to 1e-6."""
    from dp3d_lmp.translators.histc import dp3d_histc_text, read_histc, tangential_unit

    written = _written_contacts()
    p = tmp_path / "pack_histc"
    p.write_text(dp3d_histc_text(written, "mm", large_dens=False))
    assert read_histc(p, 4, 1, "mm") == [c.history for c in written]
    assert tangential_unit(p) == "dp3D"
    with pytest.raises(Dp3dInputError, match="lengths are in mm"):
        read_histc(p, 4, 1, "m")
    lines = p.read_text().splitlines()
    dp3d_only = tmp_path / "dp3d_histc"
    dp3d_only.write_text("\n".join([lines[0]] + [" ".join(x.split()[:41]) for x in lines[1:]]))
    for ours, theirs in zip(read_histc(p, 4, 1), read_histc(dp3d_only, 4, 1), strict=True):
        assert (theirs.i, theirs.j, theirs.plastic) == (ours.i, ours.j, ours.plastic)
        assert theirs.h == pytest.approx(ours.h, rel=1e-6)
        assert theirs.delta == pytest.approx(ours.delta, rel=1e-6)
        assert theirs.delta_max == (pytest.approx(ours.delta_max, rel=1e-6) if ours.plastic
                                    else 0.0)


def test_our_large_dens_histc_carries_n1(tmp_path):
    """Under large_dens C5_h1 is delta_1 on every contact, C31_N1 is -N1 in uN (as dp3D
    writes them) and our N1(N) comes last; both read back to N1."""
    from dataclasses import replace

    from dp3d_lmp.translators.histc import dp3d_histc_text, read_histc

    written = [replace(c, history=replace(c.history, n1=1.25)) for c in _written_contacts()]
    p = tmp_path / "pack_histc"
    p.write_text(dp3d_histc_text(written, "mm", large_dens=True))
    lines = p.read_text().splitlines()
    assert lines[1].split()[-1] == "N1(N)"
    row = lines[3].split()
    assert float(row[4]) == 1.1e-3 and float(row[30]) == -1.25e6
    assert [r.n1 for r in read_histc(p, 4, 1, "mm")] == [1.25] * 3


def test_dmt_with_plasticity_translates(tmp_path):
    """DMT adhesion in elasto_plasticity runs in dp3D 3.6 (docs/contact_laws.md): it is no
    longer refused; the pair gets both laws (tests/test_plastic.py checks the forces)."""
    text = input_36().replace("\nJKR\n", "\nDMT\n").replace("adhes(1,1)=0.", "adhes(1,1)=0.1")
    tr = translate_case(write_case(tmp_path, text), None, {})
    coeffs = [ln for ln in tr.case_lmp.splitlines() if ln.startswith("pair_coeff")]
    assert coeffs and all(" plastic " in c and " dmt 1.0000000000e-01" in c for c in coeffs)


def test_bond_lines_past_the_announced_count_are_said(tmp_path):
    """A coordinate file listing more bond pairs than it announces (the release's
    toughness) translates, as dp3D reads it, with a warning naming how many were left out."""
    import dataclasses

    coord = dataclasses.replace(packing_36(), bonds=((1, 2),))
    case = write_case(tmp_path, input_36(), coord)
    pack = case / "pack36"
    pack.write_text(pack.read_text() + "     3      4\n     5      6\n")
    tr = translate_case(case, None, {})
    assert any("2 lines after the 1 bond pairs that 'bonded contacts (i,j):' announces are "
               "ignored, as dp3D 3.6 ignores them" in n for n in tr.notes), tr.notes
