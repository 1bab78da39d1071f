"""stress_ref (guide 4.5): the stress on an object marked '. stress_ref' is the reference
stress of its axis, and drives the strain rate of that object under sigzz= control."""

import dataclasses
import math
import shutil
import subprocess

import pytest
from conftest import BIN, read_rows

from dp3d_lmp.translators.coordfile import read_coord, write_coord

MM = 1e-3    # the coordinate files are in mm; the object file in m


def _run(case):
    out = subprocess.run([str(BIN / "dp3d-lmp"), str(case)], capture_output=True, text=True,
                         timeout=600)
    assert out.returncode == 0, out.stdout + out.stderr
    return out


@pytest.fixture(scope="module")
def dense_walled(tmp_path_factory):
    """The walled compaction of test_objects (200 frictionless spheres between two planes
    normal to z, periodic x and y) run to a relative density of 0.66, where the planes
    carry -350 to -470 MPa (so close to jamming, rounding changes it by tens of %): its
    last _coord file is the start of the cases below."""
    from test_objects import _walled_case

    tmp = tmp_path_factory.mktemp("stress_ref")
    case, _, _ = _walled_case(tmp)
    p = case / "input_dp3D"
    p.write_text(p.read_text().replace("density>=0.6000E+00", "density>=0.6600E+00"))
    _run(case)
    last = sorted(q for q in (case / "output").glob("_coord*") if q.name[6:].isdigit())[-1]
    return case, last


def _restart(dense_walled, tmp_path, edits, mark=(0,)):
    """A copy of the dense walled case that starts from its last _coord, with the planes
    of `mark` (0: the top one, object 201) marked '. stress_ref' and input_dp3D edited."""
    case, last = dense_walled
    new = tmp_path / "restart"
    shutil.copytree(case, new, ignore=shutil.ignore_patterns("output"))
    c = read_coord(last)
    objects = tuple(dataclasses.replace(o, stress_ref=k in mark)
                    for k, o in enumerate(c.objects))
    write_coord(dataclasses.replace(c, objects=objects), new / "gas200", overwrite=True)
    p = new / "input_dp3D"
    text = p.read_text()
    for a, b in edits:
        assert a in text, a
        text = text.replace(a, b)
    p.write_text(text)
    return new


GENERAL = ("# constant_velocity gravity thermal\nnone", "# constant_velocity gravity thermal\n"
           "stress_ref")


@pytest.mark.scene
def test_a_stress_controlled_plane_reaches_and_holds_its_target(dense_walled, tmp_path):
    """sigzz=-300 MPa with the top plane as stress_ref, from -350 MPa or more: the controller
    (law of the box controller, P_fact=4) moves the top plane back, the bottom plane with
    it (the same R(t)/R(0)); the plane's stress comes within 0.5 % of the target in about
    ten time constants and holds it over the last third of the run; tstress's sig_zz is
    the plane's stress (guide 4.5), and Love's stress of the packing, the box pressure
    tensor, agrees with it to 3 % in this quasi-static state (the average-stress theorem)."""
    target = -3.0e8
    case = _restart(dense_walled, tmp_path, (
        GENERAL, ("density>=0.6600E+00", "time>=0.6000E+03"),
        ("epszdot=-0.1000E-03", "epszdot=-0.1000E-03\nsigzz=-0.3000E+09"),
        ("damping=0.5000E-01", "damping=0.5000E-01\nP_fact=0.4000E+01"),
        ("\ndensity=0.2000E-02", "\ntime=0.2000E+02")))
    _run(case)
    o = case / "output"
    lmp_in = (o / "lammps" / "case.lmp").read_text()
    assert "control -3.0000000000e+08" in lmp_in and "scale_with dp3d_obj201" in lmp_in
    assert "fix dp3d_box" not in lmp_in        # the box does not move: the walls load z
    rows, objs = read_rows(o / "tstress"), read_rows(o / "object")
    assert objs[0]["sig_201"] < 1.1 * target          # it starts beyond the target
    late = objs[2 * len(objs) // 3:]
    assert all(r["sig_201"] == pytest.approx(target, rel=5e-3) for r in late)
    assert rows[-1]["sig_zz"] == pytest.approx(objs[-1]["sig_201"], rel=1e-12)
    # the planes moved apart (unloading), the bottom one by the same factor
    start = read_coord(case / "gas200").objects
    g_top = objs[-1]["r_201"] / (start[0].params[3] * MM)
    g_bottom = objs[-1]["r_202"] / (start[1].params[3] * MM)
    assert g_top > 1.0 and g_bottom == pytest.approx(g_top, rel=1e-12)
    assert objs[-1]["sig_202"] == pytest.approx(target, rel=0.02)
    assert rows[-1]["density"] < rows[0]["density"]


@pytest.mark.scene
def test_a_stress_ref_plane_sets_the_stop_condition(dense_walled, tmp_path):
    """Without stress control, stress_ref only makes the plane's stress the reference:
    tstress's sig_zz is the plane's, and sigzz<= stops the compaction when the plane
    reaches it (guide 2.7), while the box's Love stress is free to differ."""
    case = _restart(dense_walled, tmp_path, (
        GENERAL, ("density>=0.6600E+00", "sigzz<=-0.6000E+09"),
        ("\ndensity=0.2000E-02", "\ntime=0.2000E+02")))
    _run(case)
    o = case / "output"
    rows, objs = read_rows(o / "tstress"), read_rows(o / "object")
    assert rows[-1]["sig_zz"] == pytest.approx(objs[-1]["sig_201"], rel=1e-12)
    assert rows[-1]["sig_zz"] <= -6.0e8 and rows[-2]["sig_zz"] > -6.0e8
    # dp3D's columns hold Love's stress of the packing, the planes' contacts included
    # (docs/outputs.md, measured on dp3D 3.6): between two planes at rest, it is the
    # mean of the planes' stresses (branch vectors adding up to the planes' distance),
    # to the compaction's dynamics; the log's ref line holds the reference stress
    love = [r["C13sigzz"] * 1e6 for r in rows[1:]]
    walls = [0.5 * (b["sig_201"] + b["sig_202"]) for b in objs[1:]]
    # (the planes' contacts enter with their contact points on the planes, so the
    # average-stress theorem holds to the compaction's dynamics: 2e-4 measured)
    assert love[-1] == pytest.approx(walls[-1], rel=0.01)
    log = (o / "log").read_text(encoding="latin-1").splitlines()
    ref = [ln for ln in log if ln.endswith("MPa ref")][-1]
    assert float(ref.split("refsigzz")[1].split()[0]) == pytest.approx(
        rows[-1]["sig_zz"] * 1e-6, rel=1e-3)
    # R follows eq. (66) at the axis's strain rate: no controller
    t = objs[-1]["time"]
    r0 = read_coord(case / "gas200").objects[0].params[3] * MM
    assert objs[-1]["r_201"] == pytest.approx(r0 * math.exp(-1e-4 * t), rel=1e-12)


@pytest.mark.parametrize("edit, marked, message", [
    # the general key word without a marked object
    ((GENERAL,), (), "needs an object marked '. stress_ref'"),
    # a marked object without the general key word
    ((), (0,), "lacks 'stress_ref'"),
    # stress control of a walled axis without a stress_ref object
    (((  "epszdot=-0.1000E-03", "epszdot=-0.1000E-03\nsigzz=-0.3000E+09"),), (),
     "mark the object to control with '. stress_ref'"),
])
def test_stress_ref_mistakes_get_clear_errors(dense_walled, tmp_path, edit, marked, message):
    case = _restart(dense_walled, tmp_path, edit, mark=marked)
    out = subprocess.run([str(BIN / "dp3d-lmp"), str(case)], capture_output=True, text=True,
                         timeout=120)
    assert out.returncode != 0
    assert message in out.stderr + out.stdout
    assert "Traceback" not in out.stderr


def test_two_stress_ref_pistons_give_the_axis_their_mean_stress(dense_walled, tmp_path):
    """Both pistons marked '. stress_ref', as the release's large_dens packing has them
    (dp3D 3.6 runs it): sigma_zz is the mean of their stresses, as dp3D's log's refsigzz
    is (docs/outputs.md); the log says so."""
    case = _restart(dense_walled, tmp_path, (GENERAL,), mark=(0, 1))
    out = subprocess.run([str(BIN / "dp3d-lmp"), "translate", str(case)], capture_output=True,
                         text=True, timeout=120)
    assert out.returncode == 0, out.stdout + out.stderr
    assert "are all '. stress_ref' for axis z: its reference stress (guide 4.5) is their " \
        "mean" in out.stdout
    lmp = (case / "lammps" / "case.lmp").read_text()
    assert "variable dp3d_sig_zz equal (f_dp3d_obj201[5]+f_dp3d_obj202[5])/2" in lmp


def test_a_stress_ref_cylinder_controls_its_radius(tmp_path):
    """A cylinder along z marked '. stress_ref' with sigxx=sigyy=-100 MPa: its radial
    stress is sig_xx and sig_yy of tstress, and its controller drives the radius. The gas
    inside carries no stress yet, so the controller asks for the largest rate, the axes'
    -1e-4: R(t) = R0 exp(-1e-4 t), and the volume is pi R^2 Lz."""
    from test_objects import _cylinder_case

    case, rc = _cylinder_case(tmp_path, stress_ref=True, edits=(
        GENERAL, ("epszdot=0.", "epszdot=0.\nsigxx=-0.1000E+09\nsigyy=-0.1000E+09")))
    _run(case)
    lmp_in = (case / "output" / "lammps" / "case.lmp").read_text()
    assert "variable dp3d_area_201 equal 2.0*PI*f_dp3d_obj201[4]*lz" in lmp_in
    assert " inside rate 0 0 0 -1.0" in lmp_in and "control -1.0000000000e+08" in lmp_in
    assert "variable dp3d_sig_xx equal f_dp3d_obj201[5]" in lmp_in
    assert "variable dp3d_sig_yy equal f_dp3d_obj201[5]" in lmp_in
    rows, objs = read_rows(case / "output" / "tstress"), read_rows(case / "output" / "object")
    assert rows[-1]["sig_xx"] == objs[-1]["sig_201"] == rows[-1]["sig_yy"]
    assert objs[-1]["r_201"] == pytest.approx(rc * MM * math.exp(-1e-4 * objs[-1]["time"]),
                                              rel=1e-12)


@pytest.mark.scene
def test_a_reference_sphere_between_planes_with_a_stress_ref_plane(dense_walled, tmp_path):
    """A reference sphere (FILE_ref) in the walled packing, with the top plane marked
    '. stress_ref': sig_zz is the plane's stress (guide 4.5); the density and sig_xx,
    sig_yy are the sphere's, which deforms with the packing the planes bound (centre
    half-way between them, scaled with their distance and the periodic box lengths),
    recomputed from the last _coord (its particle stresses times their volumes, eq. 61)
    to the 5 digits of its columns."""
    case = _restart(dense_walled, tmp_path, (
        GENERAL, ("density>=0.6600E+00", "sigzz<=-0.6000E+09"),
        ("\ndensity=0.2000E-02", "\ntime=0.2000E+02")))
    start = read_coord(case / "gas200")
    lo, hi = list(start.box[:3]), list(start.box[3:])
    top, bottom = start.objects[0].params[3], start.objects[1].params[3]
    lo[2], hi[2] = -bottom, top                          # the packing between the planes
    mid0 = [0.5 * (lo[k] + hi[k]) for k in range(3)]
    len0 = [hi[k] - lo[k] for k in range(3)]
    r0 = 0.45 * min(len0)
    (case / "gas200_ref").write_text("sphere " + " ".join(f"{v!r}" for v in (*mid0, r0)) + "\n")
    _run(case)
    o = case / "output"
    rows, objs = read_rows(o / "tstress"), read_rows(o / "object")
    last = rows[-1]
    assert last["sig_zz"] == pytest.approx(objs[-1]["sig_201"], rel=1e-12)
    final = read_coord(sorted(q for q in o.glob("_coord*") if q.name[6:].isdigit())[-1])
    flo, fhi = final.box[:3], final.box[3:]              # z: the planes where they are
    assert fhi[2] * MM == pytest.approx(objs[-1]["r_201"], rel=1e-12)
    length = [fhi[k] - flo[k] for k in range(3)]
    centre = [0.5 * (flo[k] + fhi[k]) for k in range(3)]   # mid0 moved with the packing
    r = r0 * (math.prod(length) / math.prod(len0)) ** (1 / 3)
    stresses = final.particle_stresses()
    inside = [k for k, p in enumerate(final.particles)
              if math.dist((p.x, p.y, p.z), centre) < r]
    assert 10 < len(inside) < 150, len(inside)
    v_ref = 4 / 3 * math.pi * r ** 3
    solid = sum(4 / 3 * math.pi * final.particles[k].radius ** 3 for k in inside)
    assert last["density"] == pytest.approx(solid / v_ref, rel=1e-9)
    scale = abs(last["sig_zz"])
    for k, name in enumerate(("sig_xx", "sig_yy")):
        total = sum(stresses[q][k] * (4 / 3 * math.pi * final.particles[q].radius ** 3
                                      / last["density"]) for q in inside)
        written = 5e-5 * sum(abs(stresses[q][k]) * final.particles[q].radius ** 3
                             for q in inside) / sum(final.particles[q].radius ** 3 for q in inside)
        assert abs(last[name] - total / v_ref) <= written + 1e-9 * scale, name   # 5 digits
    assert last["sig_xx"] < 0.0
