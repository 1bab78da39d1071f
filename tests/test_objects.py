"""Objects of the coordinate file (guide 4.3-4.4): a particle against a plane through the
particle laws of pair dp3d, with R* = R (the plane's radius is infinite), and the exact
motion of a plane."""

import math

from mpi4py import MPI  # noqa: F401

import pytest

from dp3d_lmp.translators.coordfile import ObjectKind
from dp3d_lmp.translators.numerics import effective_modulus

from scenes import sphere_scene

R = 1.0e-4
E1, NU1, E0, NU0 = 1.2e11, 0.34, 2.1e11, 0.3       # particle (type 2) and plane (type 1)
ESTAR = effective_modulus(E1, NU1, E0, NU0)
MM = 1e-3    # the examples' coordinate files are in mm; LAMMPS and the object file in m


def sphere_and_plane(law: str = "", plane_r: float = 0.0, extra: str = ""):
    # z = plane_r, normal +z: the particle lies below it
    return sphere_scene([(2, 0.0, 0.0, -3 * R, 2 * R)], [f"pair_coeff * * hertz {ESTAR!r}{law}"],
                        types=2, after=[f"fix wall all dp3d/object plane 0 0 1 {plane_r!r} "
                                        f"1{extra}", "timestep 1e-9"])


def force_at(lmp, delta):
    lmp.command(f"set atom 1 z {float(delta - R):.17g}")      # below the plane z = 0
    lmp.command("run 1")
    return -lmp.numpy.extract_atom("f")[0][2]     # the plane pushes the particle down


def test_hertz_against_a_plane():
    lmp = sphere_and_plane()
    try:
        for delta in (1e-7, 1e-6, 3e-6):
            n = 4.0 / 3.0 * ESTAR * math.sqrt(R) * delta ** 1.5      # eq. (1), R* = R
            assert force_at(lmp, delta) == pytest.approx(n, rel=1e-10)
            # the plane feels the opposite force, and its stress is -F.n / A
            assert lmp.extract_fix("wall", 0, 1, 2) == pytest.approx(n, rel=1e-10)
            assert lmp.extract_fix("wall", 0, 1, 5) == 1.0
        lmp.command(f"set atom 1 z {-2 * R!r}")
        lmp.command("run 1")
        assert lmp.numpy.extract_atom("f")[0][2] == 0.0
    finally:
        lmp.close()


def test_the_plane_contact_enters_loves_stress_at_the_planes_surface():
    """Love's sum of eq. (63) takes an object contact with the branch vector from the
    particle's centre to the contact point on the object's surface, (R - delta) n, as dp3D
    3.6 does (measured on the release's large_dens run restarted from its own files: with
    (R - delta/2) n the particles against its pistons carried 35 % more sigma_zz than
    dp3D's, docs/contact_laws.md): the virial's zz term is N (R - delta), to 1e-12."""
    lmp = sphere_and_plane()
    try:
        lmp.command("compute vir all pressure NULL virial")
        lmp.command("variable w_zz equal c_vir[3]*vol")      # the virial's zz sum (N m)
        for delta in (1e-6, 5e-6):
            n = force_at(lmp, delta)
            w_zz = lmp.extract_variable("w_zz")
            assert abs(w_zz) == pytest.approx(n * (R - delta), rel=1e-12), delta
            assert abs(w_zz) != pytest.approx(n * (R - delta / 2), rel=1e-4)
    finally:
        lmp.close()


@pytest.mark.parametrize("object_slip", ["particle", "affine"])
def test_a_particle_sliding_along_a_plane_with_or_without_its_own_velocity(object_slip):
    """Mindlin against a plane, the particle moving along it at v (no integrator: only the
    contact history evolves). fix dp3d/object slip particle (default): the slip is
    v dt per step, T = 8 G* a v dt n. slip affine (dp3D 3.6, measured: two spheres
    that slid 1.1e-3 mm along a plane left its _histc's delta_t at 3.5e-7 mm) leaves the
    particle's own velocity out: no slip, T = 0 (the plane moves along its normal only)."""
    gs, mu, delta, v, dt, n = 3.0e10, 0.3, 1e-6, 1e-3, 1e-9, 7
    lmp = sphere_scene([(2, 0.0, 0.0, delta - R, 2 * R)],
                       [f"pair_coeff * * hertz {ESTAR!r} mindlin {gs!r} {mu!r}"],
                       types=2,
                       after=[f"fix wall all dp3d/object plane 0 0 1 0.0 1 slip {object_slip}",
                              f"timestep {dt!r}", "velocity all set 0 0 0",
                              f"set atom 1 vx {v!r}"])
    try:
        lmp.command(f"run {n}")
        t = -lmp.numpy.extract_atom("f")[0][0]
        expected = 8.0 * gs * math.sqrt(R * delta) * v * dt * n if object_slip == "particle" \
            else 0.0
        assert t == pytest.approx(expected, rel=1e-9, abs=1e-30)
    finally:
        lmp.close()


def test_plastic_contact_against_a_plane():
    """Storakers, eq. (7) with R* = R and sigma* of the particle-object pair; elastic
    unloading, eq. (10), from the history the fix keeps for the particle."""
    sig = 2.0e8
    lmp = sphere_and_plane(f" plastic {sig!r} 0.0", extra="")
    try:
        c2 = 1.43
        d = 2.0e-6
        n = 6.0 * math.pi * sig * c2 * R * d                  # eq. (7), perfectly plastic
        assert force_at(lmp, d) == pytest.approx(n, rel=1e-10)
        a0 = math.sqrt(2 * c2 * R * d)
        p0 = n / (math.pi * a0 * a0)
        du = 0.5 * 2 * p0 * a0 / ESTAR                           # half the elastic recovery
        s = ESTAR * du / (2 * p0 * a0)
        x = math.sqrt(1 - s * s)
        mj = 2 * p0 * a0 * a0 * (math.asin(x) - x * math.sqrt(1 - x * x))
        assert force_at(lmp, d - du) == pytest.approx(mj, rel=1e-10)
    finally:
        lmp.close()


def test_plane_motion_is_exact():
    """rate 0 0 0 VR: R(t) = R0 exp(VR t) (eq. 66), exactly, whatever the step count."""
    r0, vr, dt = 3.0e-3, -2.0e-2, 1.0e-3
    lmp = sphere_and_plane(plane_r=r0, extra=f" rate 0 0 0 {vr!r}")
    try:
        lmp.command(f"timestep {dt!r}")
        lmp.command("fix nve all nve/sphere")
        lmp.command("run 1234")
        t = 1234 * dt
        assert lmp.extract_fix("wall", 0, 1, 3) == pytest.approx(r0 * math.exp(vr * t),
                                                                  rel=1e-14)
    finally:
        lmp.close()


def _walled_case(tmp_path):
    """examples/elastic_compaction's gas between two planes normal to z, just clear of the
    particles, compacted along z only (periodic x and y). TOP and BOTTOM: the planes' R (m)."""
    import dataclasses
    import shutil

    from conftest import EXAMPLES

    from dp3d_lmp.translators.coordfile import CoordObject, read_coord, write_coord

    case = tmp_path / "walls"
    shutil.copytree(EXAMPLES / "elastic_compaction", case,
                    ignore=shutil.ignore_patterns("output", "lammps"))
    c = read_coord(case / "gas200")
    top = max(p.z + p.radius for p in c.particles) * 1.001
    bottom = -min(p.z - p.radius for p in c.particles) * 1.001
    planes = (CoordObject(0, "plane", (0.0, 0.0, 1.0, top)),
              CoordObject(0, "plane", (0.0, 0.0, -1.0, bottom)))
    write_coord(dataclasses.replace(c, objects=planes), case / "gas200", overwrite=True)
    p = case / "input_dp3D"
    text = p.read_text()
    for a, b in (("density>=0.6700E+00", "density>=0.6000E+00"),
                 ("epsxdot=-0.1000E-03", "epsxdot=0."), ("epsydot=-0.1000E-03", "epsydot=0."),
                 ("0x0y0z\n1x1y1z\n\n# loading", "0x0y0z\n1x1y0z\n\n# loading"),
                 ("E(1)=0.2000E+12", "E(0)=0.2000E+12\nE(1)=0.2000E+12"),
                 ("poisson(1)=0.3000E+00", "poisson(0)=0.3000E+00\npoisson(1)=0.3000E+00")):
        assert a in text, a
        text = text.replace(a, b)
    p.write_text(text)
    return case, top * MM, bottom * MM


@pytest.mark.scene
def test_compaction_between_two_planes(tmp_path):
    """Uniaxial compaction between walls (guide 4.3-4.4): the planes move at the axis's
    strain rate (eq. 66), exactly; the forces on the two planes balance; the stress on the
    planes, -F.n/A, is the Love stress sigma_zz of the packing between them (eq. 63, the
    wall contacts included with their branch vector: the average-stress theorem makes the
    two equal in equilibrium; without the wall term Love's sum is 2R/L = 29 % lower here),
    within 10 % (so close to jamming the end state changes with the rounding of the
    packing: measured 2 % and 8 % for the same packing written in m and in mm, the final
    stress itself changing by 2.5x); the _coord files carry the moved planes."""
    import subprocess

    from conftest import BIN, assert_halted_at, read_rows

    from dp3d_lmp.translators.coordfile import read_coord

    case, top, bottom = _walled_case(tmp_path)
    out = subprocess.run([str(BIN / "dp3d-lmp"), str(case)], capture_output=True, text=True,
                         timeout=600)
    assert out.returncode == 0, out.stdout + out.stderr
    o = case / "output"
    lmp_in = (o / "lammps" / "case.lmp").read_text()
    assert "dp3d/object plane 0.0 0.0 1.0" in lmp_in and "boundary p p s" in lmp_in
    rows = read_rows(o / "tstress")
    objs = read_rows(o / "object")
    last, wall = rows[-1], objs[-1]
    assert_halted_at(rows, 0.60)
    n = 200   # particles: the planes are objects 201 and 202
    t = wall["time"]
    assert wall["r_201"] == pytest.approx(top * math.exp(-1e-4 * t), rel=1e-12)
    assert wall["r_202"] == pytest.approx(bottom * math.exp(-1e-4 * t), rel=1e-12)
    # density over the volume between the planes
    coord = read_coord(sorted(p for p in o.glob("_coord*") if p.name[6:].isdigit())[-1])
    assert len(coord.objects) == 2 and coord.n_particles == n
    assert coord.objects[0].params[3] * MM == pytest.approx(wall["r_201"], rel=1e-9)
    # the walls carry the load: balanced forces, and their stress is Love's sigma_zz
    assert wall["fz_201"] > 0 and wall["fz_202"] < 0
    # (at 0.60, just past jamming, they differ by up to 10 % as the packing rearranges)
    assert wall["fz_201"] == pytest.approx(-wall["fz_202"], rel=0.15)
    assert wall["sig_201"] < 0 and wall["sig_201"] == pytest.approx(last["sig_zz"], rel=0.10)
    assert last["sig_zz"] < last["sig_xx"] < 0
    # the _coord particle stresses hold their contacts with the planes, as dp3D 3.6's do
    # (docs/outputs.md): their mean weighted by volume is Love's stress with the wall
    # contacts, to their 4 printed digits (without them it is 29 % lower)
    stresses = coord.particle_stresses()
    weights = [q.radius ** 3 for q in coord.particles]
    for k, name in ((0, "sig_xx"), (2, "sig_zz")):
        mean = sum(w * st[k] for w, st in zip(weights, stresses, strict=True)) / sum(weights)
        assert mean == pytest.approx(last[name], rel=1e-3), name
    # ddp3d -dens -sig201: the object file's columns are plot labels too
    from dp3d_lmp.plot import curves

    (ax,) = curves(o, ["dens", "sig201", "sigzz"]).axes
    assert ax.lines[0].get_ydata()[-1] == pytest.approx(wall["sig_201"] * 1e-6, rel=1e-12)


@pytest.mark.scene
def test_planes_on_two_mpi_ranks(tmp_path):
    """The walled compaction on 2 ranks: particles and their wall histories migrate
    between ranks; the planes follow the same exact motion and carry the same load level
    as Love's stress; the final stress itself differs from the one-rank run (just above
    jamming, rounding differences change it by tens of %), so the wall-Love agreement is
    checked at 5 %: at these low stresses the run is a little less quasi-static."""
    import subprocess

    from conftest import BIN, assert_halted_at, read_rows

    if not (BIN / "mpirun").exists():
        pytest.skip("the mpich wheel's mpirun is missing")
    case, top, _ = _walled_case(tmp_path)
    out = subprocess.run([str(BIN / "mpirun"), "-np", "2", str(BIN / "dp3d-lmp"), str(case)],
                         capture_output=True, text=True, timeout=600)
    assert out.returncode == 0, out.stdout + out.stderr
    wall = read_rows(case / "output" / "object")[-1]
    last = read_rows(case / "output" / "tstress")[-1]
    assert "MPI ranks: 2" in (case / "output" / "log").read_text()
    assert wall["r_201"] == pytest.approx(top * math.exp(-1e-4 * wall["time"]), rel=1e-12)
    assert wall["sig_201"] == pytest.approx(last["sig_zz"], rel=0.05)
    assert_halted_at(read_rows(case / "output" / "tstress"), 0.60)


def _one_particle_and(fix: str, x: float, y: float = 0.0, z: float = 0.0):
    return sphere_scene([(2, x, y, z, 2 * R)], [f"pair_coeff * * hertz {ESTAR!r}"], types=2,
                        after=[f"fix obj all {fix}", "timestep 1e-9"])


def test_hertz_against_a_sphere_object():
    """spher (guide 4.3): a particle outside a sphere of radius RS, R* = R RS / (R + RS)."""
    rs, delta = 3.0e-4, 2.0e-6
    lmp = _one_particle_and(f"dp3d/object sphere 0 0 0 {rs!r} 1", rs + R - delta)
    try:
        lmp.command("run 1")
        rstar = R * rs / (R + rs)
        n = 4.0 / 3.0 * ESTAR * math.sqrt(rstar) * delta ** 1.5
        assert lmp.numpy.extract_atom("f")[0][0] == pytest.approx(n, rel=1e-10)
        assert lmp.extract_fix("obj", 0, 1, 0) == pytest.approx(-n, rel=1e-10)
    finally:
        lmp.close()


@pytest.mark.parametrize("inside", [True, False])
def test_hertz_against_a_cylinder_from_inside_and_outside(inside):
    """cylin along z (guide 4.3, 2.6's concentric cylinders): a particle inside is pushed
    towards the axis, one outside away from it; Hertz with R* = (1/R -+ 1/RC)^-1, the
    cylinder taken as a sphere of its radius, as dp3D 3.6 does (docs/contact_laws.md)."""
    rc, delta = 1.0e-3, 2.0e-6
    x = rc - R + delta if inside else rc + R - delta
    side = "inside" if inside else "outside"
    lmp = _one_particle_and(f"dp3d/object cylinder 0 0 1 {rc!r} 0 0 0 1 {side}", x)
    try:
        lmp.command("run 1")
        r2 = 1.0 / (1.0 / R + (-1.0 if inside else 1.0) / rc)
        n = 4.0 / 3.0 * ESTAR * math.sqrt(r2) * delta ** 1.5
        fx = lmp.numpy.extract_atom("f")[0][0]
        assert fx == pytest.approx(-n if inside else n, rel=1e-10)
    finally:
        lmp.close()


@pytest.mark.parametrize("fix, x, normal, rstar", [
    ("dp3d/object plane 1 0 0 2e-4 1", 2e-4 - R + 2e-6, (1.0, 0.0, 0.0), R),
    ("dp3d/object sphere 0 0 0 3e-4 1", 3e-4 + R - 2e-6, (-1.0, 0.0, 0.0), R * 3e-4 / (R + 3e-4)),
    ("dp3d/object cylinder 0 0 1 1e-3 0 0 0 1 inside", 1e-3 - R + 2e-6, (1.0, 0.0, 0.0),
     1.0 / (1.0 / R - 1.0 / 1e-3)),
    ("dp3d/object cylinder 0 0 1 1e-3 0 0 0 1 outside", 1e-3 + R - 2e-6, (-1.0, 0.0, 0.0),
     1.0 / (1.0 / R + 1.0 / 1e-3))])
def test_an_object_contacts_row_gives_its_normal_and_rstar(fix, x, normal, rstar):
    """fix dp3d/object's row of a contact holds what dp3D 3.6's _histc writes of a wall
    contact (measured on the release's large_dens run: C10-C12 from the particle towards
    the wall, (0, 0, 1) on the upper piston, radial outwards on the holding cylinder; C40
    the particle's R against a plane, (1/R - 1/RC)^-1 against the cylinder): the unit
    normal from the particle towards the object, and the contact's R*."""
    from dp3d_lmp.translators.plugin_columns import OBJECT_CONTACT_COLUMNS as cols

    lmp = _one_particle_and(fix, x)
    try:
        lmp.command("run 1")
        (row,) = lmp.numpy.extract_fix("obj", 2, 2)
        got = [row[cols.index(f"normal_{k}")] for k in "xyz"]
        assert got == pytest.approx(normal, abs=1e-12)
        assert row[cols.index("rstar")] == pytest.approx(rstar, rel=1e-12)
        # the force on the particle points against that normal
        assert lmp.numpy.extract_atom("f")[0][0] * normal[0] < 0
    finally:
        lmp.close()


def test_sphere_object_motion_is_exact():
    """irate of a sphere (eq. 68): dC/dt = V C per coordinate, C(t) = C0 exp(V t)."""
    c0, v, dt = 2.0e-3, -3.0e-2, 1.0e-3
    lmp = _one_particle_and(f"dp3d/object sphere 0 {c0!r} 0 1e-4 1 rate 0 {v!r} 0 0", -5e-3)
    try:
        lmp.command(f"timestep {dt!r}")
        # a particle held still (no integrator) where the moving sphere will touch it after
        # 500 steps
        t = 500 * dt
        cy = c0 * math.exp(v * t)
        lmp.command(f"set atom 1 x 0 y {cy + 1e-4 + R - 1e-6:.17g} z 0")
        lmp.command("velocity all set 0 0 0")
        lmp.command("run 500")
        rstar = R * 1e-4 / (R + 1e-4)
        n = 4.0 / 3.0 * ESTAR * math.sqrt(rstar) * 1e-6 ** 1.5
        assert lmp.extract_fix("obj", 0, 1, 5) == 1.0
        assert lmp.numpy.extract_atom("f")[0][1] == pytest.approx(n, rel=1e-6)
    finally:
        lmp.close()


def _cylinder_case(tmp_path, stress_ref: bool = False, edits=()):
    """examples/elastic_compaction's gas inside a cylinder along z just clear of the
    particles (periodic z, material 0), run for 3000 steps with the radius at the strain
    rate of x and y; edits apply to input_dp3D after these. Returns the case and RC (mm)."""
    import dataclasses
    import shutil

    from conftest import EXAMPLES

    from dp3d_lmp.translators.coordfile import CoordObject, read_coord, write_coord

    case = tmp_path / "cyl"
    shutil.copytree(EXAMPLES / "elastic_compaction", case,
                    ignore=shutil.ignore_patterns("output", "lammps"))
    c = read_coord(case / "gas200")
    rc = max(math.hypot(p.x, p.y) + p.radius for p in c.particles) * 1.001
    cyl = CoordObject(0, ObjectKind.CYLINDER, (0.0, 0.0, 1.0, rc), axis_point=(0.0, 0.0, 0.0),
                      stress_ref=stress_ref)
    write_coord(dataclasses.replace(c, objects=(cyl,)), case / "gas200", overwrite=True)
    p = case / "input_dp3D"
    text = p.read_text()
    for a, b in (("density>=0.6700E+00", "timestep>=3000"), ("epszdot=-0.1000E-03", "epszdot=0."),
                 ("0x0y0z\n1x1y1z\n\n# loading", "0x0y0z\n0x0y1z\n\n# loading"),
                 ("E(1)=0.2000E+12", "E(0)=0.2000E+12\nE(1)=0.2000E+12"),
                 ("poisson(1)=0.3000E+00", "poisson(0)=0.3000E+00\npoisson(1)=0.3000E+00"),
                 *edits):
        assert a in text, a
        text = text.replace(a, b)
    p.write_text(text)
    return case, rc


def test_particles_inside_a_shrinking_cylinder(tmp_path):
    """The gas inside a cylinder along z (periodic z), whose radius follows the common
    strain rate of x and y (eq. 66 for a cylinder): the translation loads x and y through
    the cylinder, measures the volume as pi RC^2 Lz, and runs."""
    import subprocess

    from conftest import BIN, EXAMPLES, read_rows

    from dp3d_lmp.translators.coordfile import read_coord

    case, rc = _cylinder_case(tmp_path)
    c = read_coord(EXAMPLES / "elastic_compaction" / "gas200")
    out = subprocess.run([str(BIN / "dp3d-lmp"), str(case)], capture_output=True, text=True,
                         timeout=600)
    assert out.returncode == 0, out.stdout + out.stderr
    lmp_in = (case / "output" / "lammps" / "case.lmp").read_text()
    assert "dp3d/object cylinder 0.0 0.0 1.0" in lmp_in and " inside rate 0 0 0 -1.0" in lmp_in
    # the smaller of RC and the particles' radial extent (dp3D 3.6, docs/outputs.md)
    # (the extent: fix dp3d/object's particles_reach, its 21st element)
    assert ("variable dp3d_volume equal (PI*ternary(f_dp3d_obj201[4]<f_dp3d_obj201[21],"
            "f_dp3d_obj201[4],f_dp3d_obj201[21])^2)*lz") in lmp_in
    assert "fix dp3d_box" not in lmp_in            # x and y are the cylinder's
    rows = read_rows(case / "output" / "tstress")
    vsolid = sum(4 / 3 * math.pi * q.radius ** 3 for q in c.particles)
    lz = c.box[5] - c.box[2]
    extent = rc / 1.001                            # the gas is still: its extent stays
    assert rows[0]["density"] == pytest.approx(vsolid / (math.pi * extent ** 2 * lz), rel=1e-9)
    # the radius shrinks towards the still gas: dp3D prints the cylinder's strain as epsx
    last = rows[-1]
    assert last["C2epsx"] == pytest.approx(-1e-4 * last["time"], rel=5e-4)
    assert last["C3epsy"] == last["C2epsx"] and last["C4epsz"] == 0.0
    obj = read_rows(case / "output" / "object")[-1]
    assert obj["r_201"] == pytest.approx(rc * MM * math.exp(-1e-4 * obj["time"]), rel=1e-12)


@pytest.mark.scene
def test_a_tagged_particle_against_the_cylinder_takes_its_rstar(tmp_path):
    """dp3D 3.6's _tag of a particle against the holding cylinder gives C25tworpeq/Rmean =
    2 R*/R_mean with R* = (1/R - 1/RC)^-1, the cylinder's curvature counted (measured on
    the release's large_dens case, particle 23 tagged: 2.113, where 2R/R_mean is 1.96), as
    its _histc's C40 does: the gas in a cylinder that touches its outermost particle."""
    import dataclasses
    import subprocess

    from conftest import BIN, read_rows

    from dp3d_lmp.translators.coordfile import read_coord, write_coord

    case, rc = _cylinder_case(tmp_path, edits=(
        ("timestep>=3000", "timestep>=20"),
        ("timestep= none end\ndensity=0.2000E-02", "timestep= none end\ntimestep=1")))
    c = read_coord(case / "gas200")
    rc = rc / 1.001 * 0.9998                   # the outermost particle overlaps the wall
    outer = max(range(len(c.particles)),
                key=lambda k: math.hypot(c.particles[k].x, c.particles[k].y)
                + c.particles[k].radius)
    parts = tuple(dataclasses.replace(p, tagged=k == outer) for k, p in enumerate(c.particles))
    cyl = dataclasses.replace(c.objects[0], params=(0.0, 0.0, 1.0, rc))
    write_coord(dataclasses.replace(c, particles=parts, objects=(cyl,)), case / "gas200",
                overwrite=True)
    out = subprocess.run([str(BIN / "dp3d-lmp"), str(case)], capture_output=True, text=True,
                         timeout=600)
    assert out.returncode == 0, out.stdout + out.stderr
    rows = read_rows(case / "output" / f"_tag{outer + 1:07d}_0000201")
    r = c.particles[outer].radius
    rstar = 1.0 / (1.0 / r - 1.0 / rc)
    assert rows and rstar > 1.1 * r              # R* = R would fail
    for row in rows:
        assert row["C25tworpeq/Rmean"] == pytest.approx(2 * rstar / c.computed_mean_radius(),
                                                        rel=5e-4)


def test_a_slave_sphere_follows_its_master():
    """slave (eq. 69): the slave's centre moves at the master's velocity V C_m exp(V t),
    so C_s(t) = C_s + C_m (exp(V t) - 1), here checked through the contact it makes with a
    particle held where the slave arrives after 400 steps."""
    cm, v, dt, rs = 2.0e-3, -3.0e-2, 1.0e-3, 1.0e-4
    cs = 4.0e-3                                 # the slave starts 2 mm beyond the master
    fix = f"dp3d/object sphere 0 {cs!r} 0 {rs!r} 1 follow 0 {cm * v!r} 0 0 {v!r} 0"
    lmp = _one_particle_and(fix, -5e-3)
    try:
        lmp.command(f"timestep {dt!r}")
        t = 400 * dt
        y = cs + cm * (math.exp(v * t) - 1.0)
        lmp.command(f"set atom 1 x 0 y {y + rs + R - 1e-6:.17g} z 0")
        lmp.command("run 400")
        rstar = R * rs / (R + rs)
        n = 4.0 / 3.0 * ESTAR * math.sqrt(rstar) * 1e-6 ** 1.5
        assert lmp.numpy.extract_atom("f")[0][1] == pytest.approx(n, rel=1e-6)
    finally:
        lmp.close()


def test_a_slave_plane_follows_its_master_plane():
    """slave (eq. 69) of a plane: the slave, normal -z at z = -Rs, moves with the master
    plane (normal +z, R(t) = Rm exp(VR t)) by the master's displacement Rm (exp(VR t) - 1)
    along +z, so that its own R is Rs - Rm (exp(VR t) - 1); checked through the Hertz force
    on a particle placed 1 micrometre into the slave where it arrives after 400 steps."""
    rm, vr, dt, rs = 3.0e-3, -5.0e-2, 1.0e-3, 2.0e-3
    fixes = (f"dp3d/object plane 0 0 1 {rm!r} 1 rate 0 0 0 {vr!r}",
             f"dp3d/object plane 0 0 -1 {rs!r} 1 follow 0 0 {rm * vr!r} {vr!r} {vr!r} {vr!r}")
    lmp = _one_particle_and(fixes[0], 0.0)
    try:
        lmp.command(f"fix slave all {fixes[1]}")
        lmp.command(f"timestep {dt!r}")
        t = 400 * dt
        z_slave = -rs + rm * (math.exp(vr * t) - 1.0)      # the slave plane's position
        lmp.command(f"set atom 1 x 0 y 0 z {z_slave + R - 1e-6:.17g}")
        lmp.command("run 400")
        n = 4.0 / 3.0 * ESTAR * math.sqrt(R) * 1e-6 ** 1.5
        assert lmp.numpy.extract_atom("f")[0][2] == pytest.approx(n, rel=1e-6)
        assert lmp.extract_fix("slave", 0, 1, 3) == pytest.approx(-z_slave, rel=1e-12)
    finally:
        lmp.close()


def test_a_slave_sphere_of_a_sliding_plane_translates_with_its_surface():
    """slave (eq. 69) of a sliding plane (eq. 67, normal +z, V_y = irate(y) R): the slave
    moves at the plane's surface velocity, here constant (VR = 0), so by V_y t after t;
    checked through the Hertz force on a particle held where it arrives after 400 steps,
    and the force vanishes on a particle left where the slave started."""
    rm, vy, dt, rs = 2.0e-3, 2.5e-1, 1.0e-3, 1.0e-4
    fix = f"dp3d/object sphere 0 0 0 {rs!r} 1 follow 0 {vy * rm!r} 0 0 0 0"
    lmp = _one_particle_and(fix, 0.0, -5e-3)
    try:
        lmp.command(f"timestep {dt!r}")
        y = vy * rm * 400 * dt                          # 2e-4 m: twice the slave's radius
        lmp.command(f"set atom 1 x 0 y {y + rs + R - 1e-6:.17g} z 0")
        lmp.command("run 400")
        rstar = R * rs / (R + rs)
        n = 4.0 / 3.0 * ESTAR * math.sqrt(rstar) * 1e-6 ** 1.5
        assert lmp.numpy.extract_atom("f")[0][1] == pytest.approx(n, rel=1e-6)
        lmp.command(f"set atom 1 x 0 y {-(rs + R - 1e-6):.17g} z 0")   # touched it at t = 0
        lmp.command("run 1")
        assert lmp.numpy.extract_atom("f")[0][1] == 0.0
    finally:
        lmp.close()


def test_a_slave_of_a_sliding_plane_translates(tmp_path):
    """A sphere slaved to a plane that slides and moves (irate 0 VY 0 VR, eqs. 66-67) gets
    the plane's velocity: R (VR n + (0, VY, 0)) exp(VR t)."""
    import dataclasses
    import shutil
    import subprocess

    from conftest import BIN, EXAMPLES

    from dp3d_lmp.translators.coordfile import CoordObject, Motion, read_coord, write_coord

    case = tmp_path / "sliding"
    shutil.copytree(EXAMPLES / "elastic_compaction", case,
                    ignore=shutil.ignore_patterns("output", "lammps"))
    p = case / "input_dp3D"
    p.write_text(p.read_text().replace("E(1)=0.2000E+12", "E(0)=0.2000E+12\nE(1)=0.2000E+12")
                 .replace("poisson(1)=0.3000E+00", "poisson(0)=0.3000E+00\npoisson(1)=0.3000E+00")
                 .replace("0x0y1z 0x0y0z\n1x1y1z", "0x0y1z 0x0y0z\n1x1y0z"))
    c = read_coord(case / "gas200")
    rm = c.box[5] + 0.1                                   # mm
    objs = (CoordObject(0, ObjectKind.SPHERE, (0.0, 0.0, 0.0, 0.05), slave_of=202),
            CoordObject(0, "plane", (0.0, 0.0, 1.0, rm),
                        motions=(Motion("irate", (0.0, 3e-5, 0.0, -1e-5)),)),
            CoordObject(0, "plane", (0.0, 0.0, -1.0, -c.box[2] + 0.1)))
    write_coord(dataclasses.replace(c, objects=objs), case / "gas200", overwrite=True)
    out = subprocess.run([str(BIN / "dp3d-lmp"), "translate", str(case), "-o",
                          str(tmp_path / "t")], capture_output=True, text=True)
    assert out.returncode == 0, out.stdout + out.stderr
    lmp = (tmp_path / "t" / "case.lmp").read_text()
    follow = lmp.split("dp3d_obj201")[1].split("follow ")[1].split("\n")[0].split()
    v, w = list(map(float, follow[:3])), list(map(float, follow[3:]))
    assert v == pytest.approx([0.0, 3e-5 * rm * MM, -1e-5 * rm * MM], rel=1e-12)
    assert w == [-1e-5] * 3


GSTAR = 1.0 / (2.0 * (2.0 - NU1) * (1.0 + NU1) / E1 + 2.0 * (2.0 - NU0) * (1.0 + NU0) / E0)


def _tangential_force_after_one_step(fix: str, xyz, dt: float = 1e-6, box_fix: str = ""):
    """The force on a particle at rest at xyz against an object with Hertz-Mindlin friction
    (mu = 1, so the first step sticks), after one step of dt: 8 G* a |v_obj| dt; and the
    particle's position. box_fix: a fix dp3d/box along a periodic z (affine slip)."""
    lmp = sphere_scene([(2, *map(float, xyz), 2 * R)],
                       [f"pair_coeff * * hertz {ESTAR!r} mindlin {GSTAR!r} 1.0"], types=2,
                       boundary=f"f f {'p' if box_fix else 'f'}",
                       pair_style="dp3d" + (" affine yes" if box_fix else ""),
                       after=[*([f"fix box all {box_fix}"] if box_fix else []),
                              f"fix obj all {fix}", f"timestep {dt!r}"])
    try:
        lmp.command("run 1")
        return lmp.numpy.extract_atom("f")[0].copy(), lmp.numpy.extract_atom("x")[0].copy()
    finally:
        lmp.close()


def test_a_spinning_cylinder_drags_the_particles_at_its_surface_velocity():
    """irota (eq. 70): the wall of a cylinder spinning at w about z moves at V = w Rc; a
    particle at rest touching it from inside feels the stuck Mindlin force 8 G* a V dt along
    the wall's motion, a from the particle-cylinder R* (docs/contact_laws.md)."""
    rc, w, delta, dt = 2.0e-3, 50.0, 1.0e-6, 1.0e-6
    f, _ = _tangential_force_after_one_step(
        f"dp3d/object cylinder 0 0 1 {rc!r} 0 0 0 1 inside rate 0 0 0 0 spin 0 0 {w!r}",
        (rc - R + delta, 0.0, 0.0), dt)
    rstar = 1.0 / (1.0 / R - 1.0 / rc)       # the cylinder as a sphere of radius Rc (dp3D)
    a = math.sqrt(rstar * delta)
    assert f[1] == pytest.approx(8.0 * GSTAR * a * w * rc * dt, rel=1e-9)
    assert f[2] == 0.0


def test_wall_friction_sees_the_affine_motion_of_the_particles():
    """Along a periodic axis compacted by fix dp3d/box (guide 2.6: z inside two cylinders),
    the particles move with the box's affine field epsdot (z - z_mid), which the box
    applies to positions, not velocities; a fixed wall must see that slip. A particle at
    rest at z0 against a fixed cylinder: after one step the stuck Mindlin force is
    8 G* a |epsdot z0| dt, against the particle's affine motion."""
    rc, rate, z0, delta, dt = 2.0e-3, -2.0, 3.0e-3, 1.0e-6, 1.0e-6
    f, x = _tangential_force_after_one_step(
        f"dp3d/object cylinder 0 0 1 {rc!r} 0 0 0 1 inside", (rc - R + delta, 0.0, z0), dt,
        box_fix=f"dp3d/box z rate {rate!r} affine 0 0 1")
    z = x[2]
    rstar = 1.0 / (1.0 / R - 1.0 / rc)
    a = math.sqrt(rstar * delta)
    # z moved by epsdot dt during the step: 1e-5
    assert f[2] == pytest.approx(-8.0 * GSTAR * a * rate * z * dt, rel=1e-5)
    assert f[2] > 0.0              # the particle moves down (towards z_mid): pushed up


def test_a_plane_slave_turns_with_its_spinning_cylinder():
    """A plane normal to the spin of its master cylinder (eqs. 69-70, a Couette rheometer's
    floor) keeps its place and moves at W x (x - P): the drag on a particle doubles with
    its distance from the axis, and points along the rotation."""
    w, delta, dt = 50.0, 1.0e-6, 1.0e-6
    fix = f"dp3d/object plane 0 0 1 0 1 rate 0 0 0 0 orbit 0 0 0 0 0 {w!r}"
    a = math.sqrt(R * delta)
    for r in (1.0e-3, 2.0e-3):
        f, _ = _tangential_force_after_one_step(fix, (r, 0.0, -R + delta), dt)
        assert f[1] == pytest.approx(8.0 * GSTAR * a * w * r * dt, rel=1e-9)
        assert f[2] == pytest.approx(-4.0 / 3.0 * ESTAR * math.sqrt(R) * delta ** 1.5,
                                     rel=1e-9)


def test_a_sphere_slave_orbits_with_its_spinning_cylinder():
    """A sphere slaved to a cylinder spinning at w about z (eqs. 69-70) turns about the
    axis: after t its centre is at angle w t; a particle placed 1 micrometre into it there
    feels the Hertz force along the line of centres."""
    c, rs, w, dt = 2.0e-3, 1.0e-4, 2.0e3, 1.0e-6
    lmp = _one_particle_and(f"dp3d/object sphere {c!r} 0 0 {rs!r} 1 orbit 0 0 0 0 0 {w!r}",
                            -5e-3)
    try:
        lmp.command(f"timestep {dt!r}")
        theta = w * 400 * dt                            # 0.8 rad
        u = (math.cos(theta), math.sin(theta))
        d = rs + R - 1e-6
        lmp.command(f"set atom 1 x {(c + d) * u[0]:.17g} y {(c + d) * u[1]:.17g} z 0")
        lmp.command("run 400")
        n = 4.0 / 3.0 * ESTAR * math.sqrt(R * rs / (R + rs)) * 1e-6 ** 1.5
        f = lmp.numpy.extract_atom("f")[0]
        assert f[0] == pytest.approx(n * u[0], rel=1e-6)
        assert f[1] == pytest.approx(n * u[1], rel=1e-6)
    finally:
        lmp.close()


def test_slaves_of_a_spinning_cylinder_translate(tmp_path):
    """examples/cylinder with its inner cylinder spinning (irota 0 0 w): a sphere slaved to
    it gets 'orbit P W' (P its axis point, W its spin); a cylinder slave across the spin
    is refused with the reason."""
    import dataclasses
    import shutil
    import subprocess

    from conftest import BIN, EXAMPLES

    from dp3d_lmp.translators.coordfile import CoordObject, Motion, read_coord, write_coord

    case = tmp_path / "couette"
    shutil.copytree(EXAMPLES / "cylinder", case, ignore=shutil.ignore_patterns("output", "lammps"))
    c = read_coord(case / "cyl_p51")
    outer, inner = c.objects
    spinning = dataclasses.replace(inner, motions=(Motion("irota", (0.0, 0.0, 3.0, 0.0)),))

    def translate_with(slave):
        write_coord(dataclasses.replace(c, objects=(outer, spinning, slave)), case / "cyl_p51",
                    overwrite=True)
        return subprocess.run([str(BIN / "dp3d-lmp"), "translate", str(case), "-o",
                               str(tmp_path / "t")], capture_output=True, text=True)

    n = c.n_particles
    out = translate_with(CoordObject(0, ObjectKind.SPHERE, (3.0e-3, 0.0, 0.0, 2e-4),
                                     slave_of=n + 2))
    assert out.returncode == 0, out.stdout + out.stderr
    lmp = (tmp_path / "t" / "case.lmp").read_text()
    orbit = lmp.split(f"dp3d_obj{n + 3}")[1].split(" orbit ")[1].split("\n")[0].split()
    assert list(map(float, orbit)) == [0.0, 0.0, 0.0, 0.0, 0.0, 3.0]
    out = translate_with(CoordObject(0, ObjectKind.CYLINDER, (1.0, 0.0, 0.0, 1e-3), slave_of=n + 2,
                                     axis_point=(0.0, 0.0, 0.0)))
    assert out.returncode == 1 and "whose axis is not along the spin" in out.stderr


def test_coord_files_carry_moving_spheres_and_bonds(tmp_path):
    """The _coord files put a moving sphere where eq. (68) has it, C_y(t) = C_y exp(V t),
    and carry the coordinate file's bonds (particle-particle and particle-object) as they
    are; with 'bonds' under '# bond key words:' the case is refused as not supported yet."""
    import dataclasses
    import shutil
    import subprocess

    from conftest import BIN, EXAMPLES

    from dp3d_lmp.case_io import translate_case
    from dp3d_lmp.translators.coordfile import CoordObject, Motion, read_coord, write_coord
    from dp3d_lmp.translators.errors import NotSupportedYet

    case = tmp_path / "moving"
    shutil.copytree(EXAMPLES / "elastic_compaction", case,
                    ignore=shutil.ignore_patterns("output", "lammps"))
    p = case / "input_dp3D"
    text = (p.read_text().replace("E(1)=0.2000E+12", "E(0)=0.2000E+12\nE(1)=0.2000E+12")
            .replace("poisson(1)=0.3000E+00", "poisson(0)=0.3000E+00\npoisson(1)=0.3000E+00")
            .replace("density>=0.6700E+00", "timestep>=2000"))
    p.write_text(text)
    c = read_coord(case / "gas200")
    dt = translate_case(case).meta["timestep"]
    v, y0 = 0.05 / (2000 * dt), 1.0e-4
    objs = (CoordObject(0, ObjectKind.SPHERE, (0.0, y0, 0.0, 2e-5),
                        motions=(Motion("irate", (0.0, v, 0.0, 0.0)),)),)
    bonds = ((1, 2), (3, 201))
    write_coord(dataclasses.replace(c, objects=objs, bonds=bonds), case / "gas200",
                overwrite=True)
    out = subprocess.run([str(BIN / "dp3d-lmp"), str(case)], capture_output=True, text=True,
                         timeout=600)
    assert out.returncode == 0, out.stdout + out.stderr
    last = read_coord(sorted((case / "output").glob("_coord[0-9]*"))[-1])
    t = 2000 * dt
    assert last.objects[0].params[1] == pytest.approx(y0 * math.exp(v * t), rel=1e-10)
    assert last.objects[0].params[0] == 0.0 and last.objects[0].params[3] == 2e-5
    assert last.bonds == bonds
    warnings = (case / "output" / "warnings").read_text()
    assert "2 bonded contacts carry no force without 'bonds'" in warnings
    p.write_text(text.replace("# none bonds no_elasticity linear_elasticity\nnone",
                              "# none bonds no_elasticity linear_elasticity\nbonds"))
    with pytest.raises(NotSupportedYet, match="bonds"):
        translate_case(case)


def test_slave_and_master_spheres_translate(tmp_path):
    """Guide 4.4's master/slave spheres in a coordinate file become two fixes, the slave
    following the master's centre at the master's rates; a slave naming no sphere is a
    clear error that names the file and line."""
    import dataclasses
    import shutil
    import subprocess

    from conftest import BIN, EXAMPLES

    from dp3d_lmp.translators.coordfile import CoordObject, Motion, read_coord, write_coord

    case = tmp_path / "spheres"
    shutil.copytree(EXAMPLES / "elastic_compaction", case,
                    ignore=shutil.ignore_patterns("output", "lammps"))
    p = case / "input_dp3D"
    p.write_text(p.read_text().replace("E(1)=0.2000E+12", "E(0)=0.2000E+12\nE(1)=0.2000E+12")
                 .replace("poisson(1)=0.3000E+00", "poisson(0)=0.3000E+00\npoisson(1)=0.3000E+00"))
    c = read_coord(case / "gas200")

    def with_objects(slave_of):
        objs = (CoordObject(0, ObjectKind.SPHERE, (0.0, 1.0, 0.0, 0.05), slave_of=slave_of),   # mm
                CoordObject(0, ObjectKind.SPHERE, (0.0, 2.0, 0.0, 0.05),
                            motions=(Motion("irate", (0.0, -1e-5, 0.0, 0.0)),)))
        write_coord(dataclasses.replace(c, objects=objs), case / "gas200", overwrite=True)
        return subprocess.run([str(BIN / "dp3d-lmp"), "translate", str(case), "-o",
                               str(tmp_path / f"t{slave_of}")], capture_output=True, text=True)

    out = with_objects(202)
    assert out.returncode == 0, out.stdout + out.stderr
    lmp = (tmp_path / "t202" / "case.lmp").read_text()
    assert "fix dp3d_obj201 all dp3d/object sphere" in lmp and "follow 0.0000000000000000e+00 " \
        "-2.0000000000000000e-08 0.0000000000000000e+00 0.0000000000e+00 -1.0000000000e-05 " \
        "0.0000000000e+00" in lmp
    # the slave's own rates are zero: it moves by the master's displacement only
    assert "rate 0.0000000000e+00 0.0000000000e+00 0.0000000000e+00 0.0000000000e+00 follow" \
        in lmp.split("dp3d_obj201")[1]
    out = with_objects(5)
    assert out.returncode == 1 and "is slave of 5, which is not an object" in out.stderr


@pytest.mark.scene
def test_tagged_particles_against_the_walls_have_tag_files(tmp_path):
    """_tagNNNNNNN_MMMMMMM for a tagged particle touching an object (guide 5.12: objects are
    all tagged), M the object's number: the walled compaction's tagged particles that reach
    a plane get one, with the force of eq. (1) for their indentation (R* = R)."""
    import subprocess

    from conftest import BIN, read_rows

    from dp3d_lmp.translators.coordfile import read_coord

    case, _, _ = _walled_case(tmp_path)
    text = (case / "gas200").read_text().replace(" cu ", " cu*")    # tag every particle
    (case / "gas200").write_text(text)
    out = subprocess.run([str(BIN / "dp3d-lmp"), str(case)], capture_output=True, text=True,
                         timeout=600)
    assert out.returncode == 0, out.stdout + out.stderr
    walls = sorted(p for p in (case / "output").glob("_tag*_000020[12]"))  # objects 201, 202
    assert walls, "no _tag file of a particle against a plane"
    c = read_coord(case / "gas200")
    estar = effective_modulus(2e11, 0.3, 2e11, 0.3)
    for f in walls[:5]:
        pid = int(f.name[4:].split("_")[0])
        r = c.particles[pid - 1].radius * MM
        for row in read_rows(f):
            if row["status"] == 0 and row["indentation"] > 0:
                n = 4 / 3 * estar * math.sqrt(r) * (row["indentation"] * MM) ** 1.5
                assert row["force_n"] == pytest.approx(n, rel=1e-9)


@pytest.mark.scene
def test_restart_keeps_the_contact_history_with_the_walls(tmp_path):
    """A walled compaction of plastic particles, then a restart from its last _coord and
    _histc (guide 2.5): the _histc carries the particle-wall contacts too (j = the object's
    number), so the restart starts from the wall forces the compaction ended with; without
    the _histc the plastified wall contacts start afresh and the force differs."""
    import shutil
    import subprocess

    from conftest import BIN, read_histc_rows, read_rows

    from dp3d_lmp.translators.coordfile import read_coord

    case, _, _ = _walled_case(tmp_path)
    p = case / "input_dp3D"
    text = p.read_text()
    for a, b in (("\njamming\n", "\nelasto_plasticity\n"),
                 ("timestep= none end\nnone", "timestep= none end\nend"),
                 ("# friction parameters:", "# plastic parameters (Pa for stress):\n"
                  "sigy(1)=0.4000E+09\nMstrain=0.\n\n# friction parameters:")):
        assert a in text, a
        text = text.replace(a, b)
    p.write_text(text)
    out = subprocess.run([str(BIN / "dp3d-lmp"), str(case)], capture_output=True, text=True,
                         timeout=600)
    assert out.returncode == 0, out.stdout + out.stderr
    o = case / "output"
    end = read_rows(o / "object")[-1]
    last = sorted(q for q in o.glob("_coord*") if q.name[6:].isdigit())[-1]
    histc = o / f"_{last.name[6:]}_histc"
    rows = read_histc_rows(histc)
    assert any(int(r["C2_jdpt"]) in (201, 202) for r in rows)  # wall contacts are there
    # as dp3D 3.6 writes them: the normal from the particle towards the wall (the planes'
    # own normals here) and R* = R against a plane; with them dp3D's tstress C28ferror is
    # the mean over the particles of |sum of (Ncon n + Tcon)| / the largest |Ncon n + Tcon|
    # (its release's large_dens run: to the printed digit at seven densities), so ours is
    radius = {i + 1: q.radius for i, q in enumerate(read_coord(last).particles)}
    net: dict[int, list[float]] = {i: [0.0, 0.0, 0.0] for i in radius}
    largest = dict.fromkeys(radius, 0.0)
    for r in rows:
        i, j = int(r["C1_idpt"]), int(r["C2_jdpt"])
        n = [r[f"C{10 + k}_cxold_{x}"] for k, x in enumerate("xyz")]
        if j > 200:
            assert n == [0.0, 0.0, 1.0 if j == 201 else -1.0]
            assert r["C40rpeq"] == pytest.approx(radius[i], rel=1e-11)
        force = [r["C21_Ncon"] * n[k] + r[f"C{22 + k}_Tcon{x}"] for k, x in enumerate("xyz")]
        size = math.sqrt(sum(c * c for c in force))
        for p, sign in ((i, 1.0), (j, -1.0)) if j <= 200 else ((i, 1.0),):
            net[p] = [a + sign * b for a, b in zip(net[p], force, strict=True)]
            largest[p] = max(largest[p], size)
    ferror = sum(math.sqrt(sum(c * c for c in net[p])) / largest[p] if largest[p] else 0.0
                 for p in radius) / len(radius)
    assert ferror > 0.0
    assert read_rows(o / "tstress")[-1]["C28ferror"] == pytest.approx(ferror, rel=1e-3)

    def restart(name, with_history):
        d = tmp_path / name
        d.mkdir()
        shutil.copy(last, d / "gas200")
        if with_history:
            shutil.copy(histc, d / "gas200_histc")
        (d / "input_dp3D").write_text(text.replace("density>=0.6000E+00", "timestep>=100"))
        r = subprocess.run([str(BIN / "dp3d-lmp"), str(d)], capture_output=True, text=True,
                           timeout=600)
        assert r.returncode == 0, r.stdout + r.stderr
        assert "contact history:" in (d / "output" / "log").read_text() or not with_history
        return read_rows(d / "output" / "object")[0]

    first = restart("with", True)
    for k in ("fz_201", "fz_202"):
        assert first[k] == pytest.approx(end[k], rel=1e-8)
    blind = restart("without", False)
    assert abs(blind["fz_201"] - end["fz_201"]) > 1e-3 * abs(end["fz_201"])


@pytest.mark.scene
def test_the_volume_between_planes_is_the_smaller_of_their_gap_and_the_particles_extent(
        tmp_path):
    """dp3D 3.6 divides by the smaller of two planes' gap and the particles' extent between
    them, max(x + R) - min(x - R): the release's crushing (400 particles between planes
    tangent to them in x, planes 13.68 um apart in y around 8.68 um of particles, z
    periodic) starts at C1rou 0.477359, solid / (gap_x extent_y L_z) = 0.4773594 (the gaps
    give 0.3029, the extents in z 0.4096); its buckling bar's stresses follow its lateral
    extent (sigma_zz within 0.2 % of dp3D's, docs/dp3d_comparison.md). Two spheres of
    R = 0.1 mm side by side in x, touching each other and the planes normal to x, which
    close at epsxdot = -1e-3, between planes normal to y 2 mm apart: the first density is
    the two spheres over gap_x (2 R)(L_z); C3epsy stays 0 (the planes normal to y do not
    move: the particles' extent) while C2epsx is the closing planes' strain."""
    import subprocess
    import sys
    from pathlib import Path

    sys.path.insert(0, str(Path(__file__).parent))
    from conftest import BIN, read_rows
    from dp3d_cases import write_case

    from dp3d_lmp.translators.coordfile import CoordFile, CoordObject, Particle

    r = 0.1
    coord = CoordFile(box=(-2 * r, -1.0, -0.15, 2 * r, 1.0, 0.15),
                      particles=(Particle(1, "cu", -r, 0.0, 0.0, r),
                                 Particle(1, "cu", r, 0.0, 0.0, r)),
                      objects=(CoordObject(0, "plane", (1.0, 0.0, 0.0, 2 * r)),
                               CoordObject(0, "plane", (-1.0, 0.0, 0.0, 2 * r)),
                               CoordObject(0, "plane", (0.0, 1.0, 0.0, 1.0)),
                               CoordObject(0, "plane", (0.0, -1.0, 0.0, 1.0))))
    case = write_case(tmp_path / "pair", coord, {
        "# periodic conditions:": "0x0y1z",
        "# general key words:": "no_rotation",
        "# simulation termination:": "epsilon>=0.2000E-02",
        "# writing output files:": "epsilon=0.5000E-03",
        "# loading conditions (Pa for stress):":
            "epsxdot=-0.1000E-02\nepsydot=0.0000E+00\nepszdot=0.0000E+00"})
    out = subprocess.run([str(BIN / "dp3d-lmp"), str(case)], capture_output=True, text=True,
                         timeout=600)
    assert out.returncode == 0, out.stdout + out.stderr
    rows = read_rows(case / "output" / "tstress")
    solid = 2 * 4.0 / 3.0 * math.pi * r ** 3
    assert rows[0]["C1rou"] == pytest.approx(solid / (4 * r * 2 * r * 0.3), abs=5e-7)
    assert len(rows) >= 4
    for row in rows[1:]:
        assert row["C3epsy"] == 0.0
        assert row["C2epsx"] == pytest.approx(-1e-3 * row["time"], rel=1e-3)
