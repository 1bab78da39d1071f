"""Reference volumes (guide 3.1.27-28, 4.5): the density, and with stress_ref the stress,
of the particles whose centre lies inside a sphere or a slice that deforms with the box."""

import math
import shutil
import subprocess

import pytest
from conftest import BIN, EXAMPLES, read_rows

from dp3d_lmp.translators.coordfile import read_coord


def _case(tmp_path, ref_text: str | None, general: str = "stress_ref",
          extra: tuple[tuple[str, str], ...] = ()):
    case = tmp_path / "case"
    shutil.copytree(EXAMPLES / "elastic_compaction", case,
                    ignore=shutil.ignore_patterns("output", "lammps"))
    p = case / "input_dp3D"
    text = p.read_text()
    for a, b in (("# constant_velocity gravity thermal\nnone",
                  f"# constant_velocity gravity thermal\n{general}"),
                 ("density>=0.6700E+00", "density>=0.6600E+00"), *extra):
        assert a in text, a
        text = text.replace(a, b)
    p.write_text(text)
    if ref_text is not None:
        (case / "gas200_ref").write_text(ref_text)
    return case


def _half_unit_mpa(stress_pa: float) -> float:
    """Half a unit of the last digit of a stress written as 0.dddd E+ee MPa, in Pa."""
    mpa = abs(stress_pa) * 1e-6
    if mpa == 0.0:
        return 0.0
    return 0.5e-4 * 10.0 ** (math.floor(math.log10(mpa)) + 1) * 1e6


@pytest.mark.scene
def test_reference_sphere_density_and_stress(tmp_path):
    """A sphere of 0.3 box lengths at the box centre (written by dp3d-lmp ref_sphere's
    format): at the end of the compaction, tstress's density and stress are those of the
    particles whose centre lies in the sphere, moved and scaled with the box, recomputed
    here from the last _coord file (its per-particle stresses, eq. 61, times their
    volumes), to the rounding of its columns (4 digits); the density inside is within 5 %
    of the box's (a homogeneous compaction)."""
    c = read_coord(EXAMPLES / "elastic_compaction" / "gas200")
    lo, hi = c.box[:3], c.box[3:]
    mid0 = [0.5 * (lo[k] + hi[k]) for k in range(3)]
    len0 = [hi[k] - lo[k] for k in range(3)]
    r0 = 0.3 * min(len0)
    case = _case(tmp_path, "# test\nsphere " + " ".join(f"{v!r}" for v in (*mid0, r0)) + "\n")
    out = subprocess.run([str(BIN / "dp3d-lmp"), str(case)], capture_output=True, text=True,
                         timeout=600)
    assert out.returncode == 0, out.stdout + out.stderr
    o = case / "output"
    assert "reference volume: the sphere" in (o / "log").read_text()
    last = read_rows(o / "tstress")[-1]
    final = read_coord(sorted(q for q in o.glob("_coord*") if q.name[6:].isdigit())[-1])
    flo, fhi = final.box[:3], final.box[3:]
    length = [fhi[k] - flo[k] for k in range(3)]
    centre = [0.5 * (flo[k] + fhi[k]) for k in range(3)]     # mid0 moved affinely
    r = r0 * (math.prod(length) / math.prod(len0)) ** (1 / 3)
    stresses = final.particle_stresses()
    inside = [k for k, p in enumerate(final.particles)
              if math.dist((p.x, p.y, p.z), centre) < r]
    assert 10 < len(inside) < 150
    r3 = {k: final.particles[k].radius ** 3 for k in inside}
    v_ref = 4 / 3 * math.pi * r ** 3
    solid = sum(4 / 3 * math.pi * r3[k] for k in inside)
    assert last["density"] == pytest.approx(solid / v_ref, rel=1e-9)
    box_density = sum(4 / 3 * math.pi * p.radius ** 3 for p in final.particles) / math.prod(
        length)
    assert last["density"] == pytest.approx(box_density, rel=0.05)
    # the stress of the sphere: sum of the particles' sigma_i V_i over V_ref, with
    # V_i = (4/3) pi R^3 / rho the volume of eq. (61) the _coord columns use
    for k, name in enumerate(("sig_xx", "sig_yy", "sig_zz", "sig_xy", "sig_xz", "sig_yz")):
        total = sum(stresses[q][k] * (4 / 3 * math.pi * r3[q] / last["density"])
                    for q in inside)
        # the columns' rounding: half a unit of the 4th digit of each 0.dddd E+ee (MPa)
        written = sum(_half_unit_mpa(stresses[q][k]) * 4 / 3 * math.pi * r3[q]
                      / last["density"] for q in inside) / v_ref
        scale = max(abs(last[n]) for n in ("sig_xx", "sig_yy", "sig_zz"))
        assert abs(last[name] - total / v_ref) <= written + 1e-9 * scale, name
    assert last["sig_zz"] < 0 and last["pressure"] > 0


def test_reference_slice_gives_the_density_only_without_stress_ref(tmp_path):
    """A slice (block between two corners) without the general key word stress_ref: the
    density is that of the slice, the stress stays Love's over the box."""
    c = read_coord(EXAMPLES / "elastic_compaction" / "gas200")
    lo, hi = c.box[:3], c.box[3:]
    a = [lo[k] + 0.2 * (hi[k] - lo[k]) for k in range(3)]
    b = [lo[k] + 0.8 * (hi[k] - lo[k]) for k in range(3)]
    case = _case(tmp_path, "slice " + " ".join(f"{v!r}" for v in (*a, *b, 0.0, 0.0, 1.0))
                 + "\n", general="none")
    out = subprocess.run([str(BIN / "dp3d-lmp"), "translate", str(case), "-o",
                          str(tmp_path / "t")], capture_output=True, text=True)
    assert out.returncode == 0, out.stdout + out.stderr
    lmp = (tmp_path / "t" / "case.lmp").read_text()
    assert "region dp3d_ref block v_dp3d_ref_x1" in lmp
    assert "variable dp3d_density equal c_dp3d_ref_solid/v_dp3d_ref_volume" in lmp
    assert "variable dp3d_sig_zz equal -c_dp3d_stress[3]" in lmp
    assert "dp3d_ref_w" not in lmp      # the particle virial serves the _coord files only


@pytest.mark.scene
def test_pressure_control_from_a_reference_slice(tmp_path):
    """pressure=1 MPa with stress_ref and a reference slice (the middle 90 % of the box
    along each axis, some 150 particles): the box controller reads the slice's stress
    (fix dp3d/box stress_variables), and tstress's pressure, the slice's, reaches 1 MPa
    and holds it over the last quarter of the run (from t = 3000 s) to 1 % (measured:
    1e-4, the packing at rest); the box's own Love pressure,
    from the last _coord file's particle stresses, is close to it (a homogeneous
    packing)."""
    c = read_coord(EXAMPLES / "elastic_compaction" / "gas200")
    lo, hi = c.box[:3], c.box[3:]
    a = [lo[k] + 0.05 * (hi[k] - lo[k]) for k in range(3)]
    b = [lo[k] + 0.95 * (hi[k] - lo[k]) for k in range(3)]
    case = _case(tmp_path, "slice " + " ".join(f"{v!r}" for v in (*a, *b, 0.0, 0.0, 1.0))
                 + "\n", extra=(("density>=0.6600E+00", "time>=0.4000E+04"),
                                ("\ndensity=0.2000E-02", "\ntime=0.1000E+03"),
                                ("epszdot=-0.1000E-03",
                                 "epszdot=-0.1000E-03\npressure=0.1000E+07")))
    out = subprocess.run([str(BIN / "dp3d-lmp"), str(case)], capture_output=True, text=True,
                         timeout=600)
    assert out.returncode == 0, out.stdout + out.stderr
    lmp = (case / "output" / "lammps" / "case.lmp").read_text()
    assert "stress_variables dp3d_sig_xx dp3d_sig_yy dp3d_sig_zz" in lmp
    rows = read_rows(case / "output" / "tstress")
    tail = [r for r in rows if r["time"] >= 3000.0]      # a row every 100 s
    assert len(tail) >= 9
    assert all(r["pressure"] == pytest.approx(1.0e6, rel=0.01) for r in tail)
    final = read_coord(sorted(q for q in (case / "output").glob("_coord*")
                              if q.name[6:].isdigit())[-1])
    length = [final.box[k + 3] - final.box[k] for k in range(3)]
    # sum of sigma_i V_i over the box volume: Love's pressure of the whole packing
    vol_i = [4 / 3 * math.pi * p.radius ** 3 / rows[-1]["density"] for p in final.particles]
    love = -sum(sum(sig[:3]) / 3 * v for sig, v in
                zip(final.particle_stresses(), vol_i, strict=True)) / math.prod(length)
    assert love == pytest.approx(1.0e6, rel=0.25)


@pytest.mark.scene
def test_ref_tools_write_the_file(tmp_path):
    """dp3d-lmp ref_sphere FILE I J: centre particle I, radius the distance to J; ref_rect:
    the corners at I and J with the given normal; neither overwrites."""
    src = tmp_path / "p"
    shutil.copy(EXAMPLES / "elastic_compaction" / "gas200", src)
    out = subprocess.run([str(BIN / "dp3d-lmp"), "ref_sphere", str(src), "3", "7"],
                         capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    from dp3d_lmp.translators.reference_volume import read_reference

    c = read_coord(src)
    ref = read_reference(tmp_path / "p_ref")
    p3, p7 = c.particles[2], c.particles[6]
    assert ref.kind == "sphere" and ref.values[:3] == pytest.approx((p3.x, p3.y, p3.z))
    assert ref.values[3] == pytest.approx(math.dist((p3.x, p3.y, p3.z), (p7.x, p7.y, p7.z)))
    again = subprocess.run([str(BIN / "dp3d-lmp"), "ref_rect", str(src), "3", "7", "--normal",
                            "z"], capture_output=True, text=True)
    assert again.returncode != 0 and "refusing to overwrite" in again.stderr + again.stdout
    ok = subprocess.run([str(BIN / "dp3d-lmp"), "ref_rect", str(src), "3", "7", "--normal",
                         "z", "--overwrite"], capture_output=True, text=True)
    assert ok.returncode == 0, ok.stderr
    assert read_reference(tmp_path / "p_ref").kind == "slice"


@pytest.mark.parametrize("ref_text, general, extra, message", [
    ("sphere 0 0 0\n", "stress_ref", (), "expected 'sphere CX CY CZ R'"),
    ("slice 0 0 0 1e-4 1e-4 1e-4 1 1 0\n", "stress_ref", (), "expected one along x, y or z"),
    ("sphere 0 0 0 1.0\n", "stress_ref", (), "leaves the box"),
])
def test_reference_volume_mistakes(tmp_path, ref_text, general, extra, message):
    case = _case(tmp_path, ref_text, general, extra)
    out = subprocess.run([str(BIN / "dp3d-lmp"), "translate", str(case), "-o",
                          str(tmp_path / "t")], capture_output=True, text=True)
    assert out.returncode != 0
    assert message in out.stderr + out.stdout and "Traceback" not in out.stderr


# --- dp3D 3.6's reference sphere marked on two particles (reference_volume.MARKED_*) ---

def _lens_by_grid(centre, big, sphere, r, n=60) -> float:
    """The volume of a particle (centre `sphere`, radius r) inside the sphere (centre, big),
    by counting the points of an n^3 grid over the particle's cube (independent of the
    closed form the run uses)."""
    h = 2.0 * r / n
    inside = 0
    for i in range(n):
        x = sphere[0] - r + (i + 0.5) * h
        for j in range(n):
            y = sphere[1] - r + (j + 0.5) * h
            for k in range(n):
                z = sphere[2] - r + (k + 0.5) * h
                if ((x - sphere[0]) ** 2 + (y - sphere[1]) ** 2 + (z - sphere[2]) ** 2 <= r * r
                        and (x - centre[0]) ** 2 + (y - centre[1]) ** 2
                        + (z - centre[2]) ** 2 <= big * big):
                    inside += 1
    return inside * h ** 3


def _marked_case(folder, labels, periodic="0x0y0z", general="no_rotation"):
    """Five spheres (R = 0.1 mm) between two planes normal to z, none touching: a centre
    one, one fully inside the marked sphere, one across its surface, one outside, and the
    one on its surface that marks its radius; labels: the five particles' labels."""
    from dp3d_cases import write_case

    from dp3d_lmp.translators.coordfile import CoordFile, CoordObject, Particle

    spots = ((0.0, 0.0, 0.0), (0.25, 0.0, 0.0), (0.0, 0.52, 0.0), (0.0, -1.2, 0.0),
             (0.0, 0.0, 0.6))
    coord = CoordFile(box=(-1.5, -1.5, -0.8, 1.5, 1.5, 0.8),
                      particles=tuple(Particle(1, lab, *xyz, 0.1)
                                      for lab, xyz in zip(labels, spots, strict=True)),
                      objects=(CoordObject(0, "plane", (0.0, 0.0, 1.0, 0.8)),
                               CoordObject(0, "plane", (0.0, 0.0, -1.0, 0.8))))
    return write_case(folder, coord, {"# periodic conditions:": periodic,
                                      "# general key words:": general,
                                      "# simulation termination:": "timestep>=10",
                                      "# writing output files:": "timestep=5"}), spots


@pytest.mark.scene
def test_marked_reference_sphere_counts_each_particles_lens(tmp_path):
    """Particles labelled cu1 (the centre) and cu2 (on the surface) mark the sphere dp3D 3.6
    measures the density in (the release's buckling bar: its first density 0.752831 is the
    sphere centred on cu1 through cu2's centre, each particle counted by its lens with the
    sphere, 0.7528313). On five spheres, R = 0.1 mm, the sphere of radius 0.6 mm: the first
    density is the lenses' volume over the sphere's, the lenses summed by counting grid
    points (1e-3 relative at 60^3 points a particle); the log says where it comes from."""
    case, spots = _marked_case(tmp_path / "m", ("cu1", "cu", "cu", "cu", "cu2"))
    out = subprocess.run([str(BIN / "dp3d-lmp"), str(case)], capture_output=True, text=True,
                         timeout=600)
    assert out.returncode == 0, out.stdout + out.stderr
    big = 0.6
    lenses = sum(_lens_by_grid(spots[0], big, s, 0.1) for s in spots)
    expected = lenses / (4.0 / 3.0 * math.pi * big ** 3)
    first = read_rows(case / "output" / "tstress")[0]
    assert first["C1rou"] == pytest.approx(expected, rel=2e-3)
    assert first["density"] == pytest.approx(first["C1rou"], abs=5e-7)
    # centres inside would count three whole spheres and the surface one: a larger density
    assert first["density"] < 4 * (0.1 / big) ** 3 * 0.99
    log = (case / "output" / "log").read_text()
    assert "sphere centred on particle 1 through particle 5" in log


@pytest.mark.parametrize("labels, periodic, general, message", [
    (("cu1", "cu", "cu", "cu", "cu1"), "0x0y0z", "no_rotation", "found '1' on particle(s) 1 5"),
    (("cu1", "cu", "cu3", "cu", "cu2"), "0x0y0z", "no_rotation", "'3' on particle(s) 3"),
    (("cu1", "cu", "cu", "cu", "cu2"), "1x1y0z", "no_rotation", "periodic"),
    (("cu1", "cu", "cu", "cu", "cu2"), "0x0y0z", "no_rotation\nstress_ref", "stress_ref"),
])
def test_marked_reference_sphere_mistakes(tmp_path, labels, periodic, general, message):
    from dp3d_lmp.case_io import translate_case
    from dp3d_lmp.translators.errors import Dp3dInputError

    case, _ = _marked_case(tmp_path / "m", labels, periodic, general)
    with pytest.raises(Dp3dInputError) as err:
        translate_case(case)
    assert message in str(err.value) and "pack" in str(err.value)
