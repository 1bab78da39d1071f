"""dp3d-lmp plot (ddp3D), info (cdp3D -info) on a real run."""

import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from dp3d_lmp.info import info_lines
from dp3d_lmp.packing import coordination
from dp3d_lmp.plot import curves, histogram, read_table
from dp3d_lmp.translators.coordfile import ObjectKind, read_coord
from dp3d_lmp.translators.errors import Dp3dInputError

ROOT = Path(__file__).resolve().parents[1]
BIN = Path(sys.executable).parent


@pytest.mark.scene
def test_plotted_data_are_the_file_columns(run_output):
    fig = curves(run_output, ["dens", "sigzz", "p"])
    tstress = read_table(run_output / "tstress")
    (ax,) = fig.axes
    sig, p = ax.lines
    assert np.array_equal(sig.get_xdata(), tstress["density"])
    assert np.allclose(sig.get_ydata(), tstress["sig_zz"] * 1e-6, rtol=1e-15, atol=0)  # MPa
    assert np.allclose(p.get_ydata(), tstress["pressure"] * 1e-6, rtol=1e-15, atol=0)
    assert ax.get_xlabel() == "relative density" and "MPa" in ax.get_ylabel()
    assert [t.get_text() for t in ax.get_legend().get_texts()] == ["sig_zz (MPa)",
                                                                   "pressure (MPa)"]


def test_columns_of_two_files_are_joined_on_the_time_step(run_output):
    fig = curves(run_output, ["epsz", "z"], xrange=(-0.3, 0.0), yrange=(0.0, 8.0))
    (line,) = fig.axes[0].lines
    tstress, zave = read_table(run_output / "tstress"), read_table(run_output / "zave")
    assert np.array_equal(line.get_xdata(), tstress["eps_zz"])
    assert np.array_equal(line.get_ydata(), zave["z_mean"])
    assert fig.axes[0].get_xlim() == (-0.3, 0.0)


def test_unknown_labels_list_the_valid_ones(run_output):
    with pytest.raises(Dp3dInputError, match="unknown label -sigww; valid labels: .*-sigzz"):
        curves(run_output, ["dens", "sigww"])
    with pytest.raises(Dp3dInputError, match="unknown x label -foo; valid x labels: -dens"):
        curves(run_output, ["foo", "sigzz"])


@pytest.mark.scene
def test_cli_lists_labels_and_writes_a_png(run_output, tmp_path):
    def ddp3d(*args):
        return subprocess.run([str(BIN / "ddp3d"), *args], capture_output=True, text=True,
                              cwd=run_output, timeout=120)

    out = ddp3d()
    assert out.returncode == 0 and out.stdout.startswith("valid x labels: -dens")
    out = ddp3d("-dens")
    assert "valid y labels for -dens:" in out.stdout and "-sigzz" in out.stdout
    png = tmp_path / "p.png"
    out = ddp3d("-dens", "-sigzz", "-sigxx", "-o", str(png))
    assert out.returncode == 0, out.stdout + out.stderr
    import matplotlib.image as mpimg

    img = mpimg.imread(png)
    assert img.shape[0] > 400 and img.shape[1] > 600 and img.std() > 0.01   # not blank
    out = ddp3d("-dens", "-sigzz", "-sigxx", "-o", str(png))      # our own PNG: replaced
    assert out.returncode == 0, out.stdout + out.stderr
    png.write_bytes(b"not ours")
    out = ddp3d("-dens", "-sigzz", "-sigxx", "-o", str(png))
    assert out.returncode == 1 and "refusing to overwrite" in out.stderr


def test_histogram_of_coordination(run_output):
    coord = sorted(run_output.glob("_coord*"))[-1]
    fig = histogram(coord, "z")
    heights = sum(p.get_height() for p in fig.axes[0].patches)
    assert heights == read_coord(coord).n_particles


def test_info_counts(run_output):
    lines = info_lines(ROOT / "examples" / "elastic_compaction" / "gas200")
    assert "Number of particles: 200" in lines
    assert "Number of objects: 0" in lines and "Number of bonds: 0" in lines
    assert "Relative density: 0.30000" in lines
    assert any(x.startswith("Mean particle radius (in microm): 50.01") for x in lines)
    assert "There are 2 tagged particles 1 2" in lines
    last = sorted(run_output.glob("_coord*"))[-1]
    z = coordination(read_coord(last)).mean()
    assert f"Mean coordination number: {z:.6f}" in info_lines(last)
    zave = read_table(run_output / "zave")
    assert z == pytest.approx(zave["z_mean"][-1], rel=1e-12)   # LAMMPS and the file agree


def test_info_of_fig29():
    lines = info_lines(ROOT / "tests" / "data" / "fig29_coord.txt")
    assert "Number of objects: 3" in lines and "Number of bonds: 8" in lines
    assert "There are 3 tagged particles 5 6 9" in lines
    assert "There are 2 spied particles 8 9" in lines


def _coordination_direct(coord):
    """O(N^2) count of overlapping pairs with periodic images, independent of the tool."""
    x = np.array([[p.x, p.y, p.z] for p in coord.particles])
    r = np.array([p.radius for p in coord.particles])
    size = np.array(coord.box[3:]) - np.array(coord.box[:3])
    d = x[:, None] - x[None]
    d -= size * np.round(d / size)
    touch = np.linalg.norm(d, axis=2) < r[:, None] + r[None]
    np.fill_diagonal(touch, False)
    return touch.sum(axis=1)


def test_view_file_has_the_property_column(run_output, tmp_path):
    from dp3d_lmp.view import view

    src = sorted(run_output.glob("_coord*"))[-1]
    xyz, png = view(src, "z", tmp_path)
    lines = xyz.read_text().splitlines()
    assert int(lines[0]) == 200
    assert "Properties=species:S:1:pos:R:3:radius:R:1:coordination:I:1" in lines[1]
    z = np.array([int(x.split()[-1]) for x in lines[2:]])
    assert np.array_equal(z, _coordination_direct(read_coord(src)))
    import matplotlib.image as mpimg

    img = mpimg.imread(png)
    assert img.shape[:2] == (800, 900)
    assert img[..., :3].std() > 0.05                      # a picture, not a blank page


def test_view_force_and_displacement(run_output, tmp_path):
    from dp3d_lmp.view import particle_property

    last = sorted(run_output.glob("_coord*"))[-1]
    force, _ = particle_property(last, "force")
    # independent reference: eq. (1) on every overlapping pair of the file
    c = read_coord(last)
    mm = 1e-3                                    # the _coord files are in mm
    x = np.array([[p.x, p.y, p.z] for p in c.particles]) * mm
    r = np.array([p.radius for p in c.particles]) * mm
    size = (np.array(c.box[3:]) - np.array(c.box[:3])) * mm
    d = x[:, None] - x[None]
    d -= size * np.round(d / size)
    delta = r[:, None] + r[None] - np.linalg.norm(d, axis=2)
    np.fill_diagonal(delta, 0.0)
    rstar = r[:, None] * r[None] / (r[:, None] + r[None])
    estar = 2.0e11 / (2 * (1 - 0.3 ** 2))
    hertz = np.where(delta > 0, 4 / 3 * estar * np.sqrt(rstar) * np.clip(delta, 0, None) ** 1.5,
                     0.0)
    assert force.max() > 0
    assert np.allclose(force, hertz.max(axis=1), rtol=1e-9, atol=0)
    disp, _ = particle_property(last, "disp")
    assert disp.max() > 0
    first, _ = particle_property(sorted(run_output.glob("_coord*"))[0], "disp")
    assert np.all(first == 0)                              # from the first _coord itself
    with pytest.raises(Dp3dInputError, match="not supported yet: -class"):
        particle_property(last, "class")
    with pytest.raises(Dp3dInputError, match="unknown property -foo; valid: -i -object -z"):
        particle_property(last, "foo")


@pytest.mark.scene
def test_view_anim_makes_a_gif(run_output, tmp_path):
    folder = tmp_path / "out"
    shutil.copytree(run_output, folder)
    out = subprocess.run([str(BIN / "vdp3d"), "-anim", "-z", str(folder)], capture_output=True,
                         text=True, timeout=600)
    assert out.returncode == 0, out.stdout + out.stderr
    from PIL import Image

    gif = Image.open(folder / "anim_z.gif")
    assert gif.n_frames == len(list(folder.glob("_coord[0-9]*[0-9]")))


@pytest.mark.parametrize("command", ["run", "translate", "coord", "gas", "plot", "view", "info",
                                     "tag", "spy", "mixture", "rmobj", "bc", "cut_cyl",
                                     "voronoi"])
def test_every_command_documents_itself(command):
    out = subprocess.run([str(BIN / "dp3d-lmp"), command, "--help"], capture_output=True,
                         text=True, timeout=60)
    assert out.returncode == 0 and "usage: dp3d-lmp" in out.stdout
    assert f"dp3d-lmp {command}" in out.stdout.split("example", 1)[1]   # its own example
    top = subprocess.run([str(BIN / "dp3d-lmp"), "--help"], capture_output=True, text=True,
                         timeout=60).stdout
    assert f"dp3d-lmp {command}" in top or command == "run"      # an example for each


@pytest.mark.scene
def test_tag_spy_and_mixture_editing(tmp_path):
    src = tmp_path / "p"
    shutil.copy(ROOT / "examples" / "elastic_compaction" / "gas200", src)
    before = src.read_bytes()

    def cli(*args):
        return subprocess.run([str(BIN / "dp3d-lmp"), *args], capture_output=True, text=True,
                              timeout=60)

    assert cli("tag", str(src), "5", "7").returncode == 0
    tagged = read_coord(tmp_path / "p_tag")
    assert [k + 1 for k, q in enumerate(tagged.particles) if q.tagged] == [1, 2, 5, 7]
    assert cli("spy", str(src), "3").returncode == 0
    assert [k + 1 for k, q in enumerate(read_coord(tmp_path / "p_spy").particles)
            if q.spied] == [3]
    out = cli("mixture", str(src), "--fraction", "0.2", "--material", "2", "--label", "ni")
    assert out.returncode == 0, out.stdout
    mixt = read_coord(tmp_path / "p_mixt")
    assert sum(q.material == 2 and q.label == "ni" for q in mixt.particles) == 40
    assert [(q.x, q.radius) for q in mixt.particles] == [
        (q.x, q.radius) for q in read_coord(src).particles]
    assert src.read_bytes() == before                       # the input is never written to
    out = cli("tag", str(src), "999")
    assert out.returncode == 1 and "particle numbers must be 1..200" in out.stderr
    out = cli("tag", str(src), "5")
    assert out.returncode == 1 and "refusing to overwrite" in out.stderr


@pytest.mark.scene
def test_tag_and_spy_plots(tmp_path):
    import dataclasses

    from dp3d_lmp.plot import tracked_curves
    from dp3d_lmp.translators.coordfile import format_coord

    case = tmp_path / "case"
    shutil.copytree(ROOT / "examples" / "elastic_compaction", case,
                    ignore=shutil.ignore_patterns("output", "lammps"))
    c = read_coord(case / "gas200")
    parts = tuple(dataclasses.replace(p, tagged=k < 40, spied=k == 2)
                  for k, p in enumerate(c.particles))
    (case / "gas200").write_text(format_coord(dataclasses.replace(c, particles=parts)))
    out = subprocess.run([str(BIN / "dp3d-lmp"), str(case)], capture_output=True, text=True,
                         timeout=600)
    assert out.returncode == 0, out.stdout + out.stderr
    o = case / "output"
    fig = tracked_curves(o, "tag", "indent", ["forceN"])
    tags = sorted(o.glob("_tag*"))
    assert len(fig.axes[0].lines) == len(tags) > 0
    t = read_table(tags[0])
    line = fig.axes[0].lines[0]
    assert np.array_equal(line.get_xdata(), t["indentation"])
    assert np.array_equal(line.get_ydata(), t["force_n"])
    fig = tracked_curves(o, "spy", "time_s", ["coordination"])
    assert np.array_equal(fig.axes[0].lines[0].get_ydata(),
                          read_table(o / "_spy0000003")["coordination"])
    with pytest.raises(Dp3dInputError, match="unknown label -foo for -tag; valid labels: "
                                             "-indent"):
        tracked_curves(o, "tag", "indent", ["foo"])


def test_particle_stresses_of_the_coord_files(run_output, tmp_path):
    """The particles' stress columns (eq. 61: V_p = 4/3 pi R^3 / rho): the particles'
    stresses, weighted by their volumes, add up to the packing's Love stress of the same
    step (eq. 63) -- the last _coord file and the last tstress row are both written at
    the stop -- to the precision of dp3D 3.6's columns (sigxx_MPa ..., 5 digits: each value
    within 5e-5 of itself); and view -sigzz shows that column."""
    last = sorted(p for p in run_output.glob("_coord*") if p.name[6:].isdigit())[-1]
    c = read_coord(last)
    assert "sigxx_MPa" in c.columns
    stresses = np.array(c.particle_stresses())
    tstress = read_table(run_output / "tstress")
    r3 = np.array([p.radius ** 3 for p in c.particles])
    for k, col in enumerate(("sig_xx", "sig_yy", "sig_zz", "sig_xy", "sig_xz", "sig_yz")):
        sig = stresses[:, k]
        written = 5e-5 * (np.abs(sig) * r3).sum() / r3.sum()      # the rounding's bound
        total = tstress[col][-1]
        assert abs((sig * r3).sum() / r3.sum() - total) <= written + 1e-9 * abs(total)
    shutil.copy(last, tmp_path / last.name)
    out = subprocess.run([str(BIN / "dp3d-lmp"), "view", "-sigzz", str(tmp_path / last.name)],
                         capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, out.stdout + out.stderr
    xyz = (tmp_path / f"{last.name}_sigzz.xyz").read_text().splitlines()
    assert "sig_zz:R:1" in xyz[1]
    values = [float(line.split()[-1]) for line in xyz[2:]]
    assert values == pytest.approx(list(stresses[:, 2]), rel=1e-12)


@pytest.mark.scene
def test_voronoi_densities_on_one_and_two_ranks(run_output, tmp_path):
    """dp3d-lmp voronoi under mpirun -np 2: the cells still tile the periodic box (the
    particles' volumes over their densities add up to it, to 3e-6 on 1 and on 2 ranks),
    and the densities are those of one rank to 1e-3 (LAMMPS's cells on the rank boundary
    differ by up to ~1e-4, docs/contact_laws.md)."""
    mpirun = BIN / "mpirun"
    if not mpirun.exists():
        pytest.skip("the mpich wheel's mpirun is missing")
    last = sorted(p for p in run_output.glob("_coord*") if p.name[6:].isdigit())[-1]
    c = read_coord(last)
    r = np.array([p.radius for p in c.particles])
    box = np.prod(np.array(c.box[3:]) - np.array(c.box[:3]))
    got = {}
    for ranks in (1, 2):
        folder = tmp_path / f"r{ranks}"
        folder.mkdir()
        shutil.copy(last, folder / "p")
        cmd = [str(BIN / "dp3d-lmp"), "voronoi", str(folder / "p")]
        out = subprocess.run(([str(mpirun), "-np", "2"] if ranks == 2 else []) + cmd,
                             capture_output=True, text=True, timeout=300)
        assert out.returncode == 0, out.stdout + out.stderr
        rows = (folder / "p_voronoi_dens").read_text().splitlines()
        got[ranks] = np.array([float(x.split()[1]) for x in rows])
        assert len(rows) == c.n_particles
        assert (4 / 3 * np.pi * r ** 3 / got[ranks]).sum() == pytest.approx(box, rel=3e-6)
    assert np.max(np.abs(got[2] / got[1] - 1.0)) < 1e-3


@pytest.mark.scene
def test_view_local_voronoi_density(run_output, tmp_path):
    """view -dens (vdp3D -dens, guide 3.1.10): each particle's volume over its radical
    Voronoi cell. The cells tile the periodic box (to 1e-6: LAMMPS's ghost cutoff is set
    large enough), so the particles' volumes over their densities add up to it, and the
    local densities scatter around the packing's."""
    from dp3d_lmp.packing import relative_density
    from dp3d_lmp.view import voronoi_density

    last = sorted(p for p in run_output.glob("_coord*") if p.name[6:].isdigit())[-1]
    c = read_coord(last)
    dens = voronoi_density(last, c)
    r = np.array([p.radius for p in c.particles])
    box = np.prod(np.array(c.box[3:]) - np.array(c.box[:3]))
    assert (4 / 3 * np.pi * r ** 3 / dens).sum() == pytest.approx(box, rel=1e-6)
    assert dens.min() < relative_density(c) < dens.max() < 1.0
    shutil.copy(last, tmp_path / last.name)
    out = subprocess.run([str(BIN / "dp3d-lmp"), "view", "-dens", str(tmp_path / last.name)],
                         capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, out.stdout + out.stderr
    xyz = (tmp_path / f"{last.name}_dens.xyz").read_text().splitlines()
    assert "voronoi_density:R:1" in xyz[1]
    # view -dens writes FILE_voronoi_dens too (vdp3D -dens, guide 3.1.10), and dp3d-lmp
    # voronoi the same densities
    for cmd in (None, ["voronoi", "--overwrite"]):
        if cmd:
            out = subprocess.run([str(BIN / "dp3d-lmp"), *cmd, str(tmp_path / last.name)],
                                 capture_output=True, text=True, timeout=300)
            assert out.returncode == 0, out.stdout + out.stderr
        rows = (tmp_path / f"{last.name}_voronoi_dens").read_text().splitlines()
        assert [int(r.split()[0]) for r in rows] == list(range(1, c.n_particles + 1))
        assert [float(r.split()[1]) for r in rows] == pytest.approx(list(dens), rel=1e-10)


@pytest.mark.scene
def test_plot_anim_follows_the_coord_files(run_output, tmp_path):
    """ddp3D's anim (guide 3.5): a GIF with one frame per _coord file, each with a point on
    the curve at the time step the log gives for that file."""
    from PIL import Image

    from dp3d_lmp.plot import coord_steps

    steps = coord_steps(run_output)
    coords = [p for p in run_output.glob("_coord*") if p.name[6:].isdigit()]
    assert [n for n, _ in steps] == sorted(p.name for p in coords)
    out = subprocess.run([str(BIN / "dp3d-lmp"), "plot", "--dir", str(run_output), "-o",
                          str(tmp_path / "anim.png"), "-dens", "-sigzz", "anim"],
                         capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, out.stdout + out.stderr
    gif = Image.open(tmp_path / "anim.gif")
    assert gif.n_frames == len(coords)


def test_cut_cyl_bc_and_rmobj(tmp_path):
    """cdp3D -cut_cyl, -bc, -rmobj (guide 3.3, 2.6): a hollow cylinder cut out of a packing
    keeps exactly the particles wholly between the two radii, with both cylinders as
    objects; -bc adds two planes tangent to the furthest particles; -rmobj removes the
    objects again. None touches its input."""
    import math

    src = ROOT / "examples" / "closedie_compact" / "p400p6365ur"
    f = tmp_path / "p400"
    shutil.copy(src, f)
    before = f.read_text()
    c = read_coord(f)
    half = 0.5 * (c.box[3] - c.box[0])
    run = [str(BIN / "dp3d-lmp")]
    out = subprocess.run([*run, "cut_cyl", str(f), "--radius", repr(0.9 * half), "--inner",
                          repr(0.3 * half)], capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    cut = read_coord(tmp_path / "p400_rm")
    centre = [0.5 * (c.box[j] + c.box[j + 3]) for j in range(3)]

    def rho(p):
        return math.hypot(p.x - centre[0], p.y - centre[1])

    expected = [p for p in c.particles
                if rho(p) + p.radius <= 0.9 * half and rho(p) - p.radius >= 0.3 * half]
    assert len(cut.particles) == len(expected) > 0
    assert [o.kind for o in cut.objects] == [ObjectKind.CYLINDER, ObjectKind.CYLINDER]
    assert cut.objects[0].params[3] == pytest.approx(0.9 * half)
    out = subprocess.run([*run, "bc", str(tmp_path / "p400_rm"), "--axis", "z"],
                         capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    walled = read_coord(tmp_path / "p400_rm_bc")
    assert len(walled.objects) == 4
    top = max(p.z + p.radius for p in cut.particles)
    assert walled.objects[2].params == pytest.approx((0.0, 0.0, 1.0, top))
    out = subprocess.run([*run, "rmobj", str(tmp_path / "p400_rm_bc")], capture_output=True,
                         text=True)
    assert out.returncode == 0, out.stderr
    assert read_coord(tmp_path / "p400_rm_bc_rm").objects == ()
    assert f.read_text() == before


def test_version_names_dp3d_lmp_and_the_lammps_wheel():
    from importlib.metadata import version

    out = subprocess.run([str(BIN / "dp3d-lmp"), "--version"], capture_output=True, text=True,
                         timeout=60)
    assert out.returncode == 0
    assert out.stdout.strip() == f"dp3d-lmp 0.1.0 (lammps {version('lammps')})"


@pytest.mark.parametrize("command", ["info", "plot"])
def test_commands_without_lammps_do_not_start_mpi(run_output, command):
    """info and plot never run LAMMPS: they must not initialise MPI (issue 15); a user
    error exits with 1, a usage error with argparse's 2 (docs/architecture.md)."""
    args = ([str(run_output / "_coord0001")] if command == "info"
            else ["dens", "p", "--dir", str(run_output), "-o", "fig.png", "--overwrite"])
    code = ("import sys; from dp3d_lmp.cli import main; rc = main(sys.argv[1:]); "
            "print('MPI started' if 'mpi4py.MPI' in sys.modules else 'MPI not started'); "
            "sys.exit(rc)")
    out = subprocess.run([sys.executable, "-c", code, command, *args], capture_output=True,
                         text=True, cwd=run_output.parent, timeout=120)
    assert out.returncode == 0, out.stdout + out.stderr
    assert out.stdout.strip().endswith("MPI not started"), out.stdout
    bad = subprocess.run([str(BIN / "dp3d-lmp"), "info", str(run_output / "no_such_file")],
                         capture_output=True, text=True, timeout=120)
    usage = subprocess.run([str(BIN / "dp3d-lmp"), "info", "--no-such-option"],
                           capture_output=True, text=True, timeout=120)
    assert usage.returncode == 2 and "usage" in usage.stderr
    assert bad.returncode == 1 and "coordinate file not found" in bad.stderr


def test_histo_a_is_the_hertz_contact_radius_over_the_mean_radius(run_output, tmp_path):
    """ddp3D -histo -a (guide 2.3, Fig. 5b): each contact's radius from the run's law, here
    Hertz's a = sqrt(R* delta) (guide eq. 2), independently recomputed from the overlaps."""
    from dp3d_lmp.plot import run as plot_run
    from dp3d_lmp.view import contact_rows

    last = sorted(p for p in run_output.glob("_coord*") if p.name[6:].isdigit())[-1]
    c = read_coord(last)
    rows = contact_rows(last, c, "-histo -a")
    mm = 1e-3
    x = np.array([[p.x, p.y, p.z] for p in c.particles]) * mm
    r = np.array([p.radius for p in c.particles]) * mm
    size = (np.array(c.box[3:]) - np.array(c.box[:3])) * mm
    i, j = rows[:, 0].astype(int) - 1, rows[:, 1].astype(int) - 1
    d = x[i] - x[j]
    d -= size * np.round(d / size)
    delta = r[i] + r[j] - np.linalg.norm(d, axis=1)
    rstar = r[i] * r[j] / (r[i] + r[j])
    assert len(rows) > 100 and np.all(delta > 0)
    assert np.allclose(rows[:, 3], np.sqrt(rstar * delta), rtol=1e-9, atol=0)
    shutil.copy(last, tmp_path / last.name)
    shutil.copytree(run_output / "lammps", tmp_path / "lammps")
    said = plot_run(["-histo", "-a", str(tmp_path / last.name)], tmp_path, None, False)
    assert said.startswith("wrote") and said.endswith(".png")


def test_replotting_replaces_our_own_picture_only(run_output, tmp_path):
    """ddp3D run twice writes its PNG again without --overwrite (the picture is ours: its
    PNG says so); a file of the same name that we did not write is still refused."""
    from dp3d_lmp.own_files import is_ours
    from dp3d_lmp.plot import run as plot_run

    folder = tmp_path / "out"
    shutil.copytree(run_output, folder)
    first = plot_run(["-dens", "-sig"], folder, None, False)
    target = folder / "plot_dens_sigxx_sigyy_sigzz.png"     # -sig is the three (dp3D's)
    assert first == f"wrote {target}" and is_ours(target)
    assert plot_run(["-dens", "-sig"], folder, None, False) == first
    target.write_bytes(b"someone's picture")
    with pytest.raises(Dp3dInputError, match="not written by dp3d-lmp"):
        plot_run(["-dens", "-sig"], folder, None, False)
    assert plot_run(["-dens", "-sig"], folder, None, True) == first


def test_every_argument_has_its_own_help():
    """--help describes each positional argument and option of every command, each with
    its own text (two options shared one paragraph)."""
    import argparse

    from dp3d_lmp.cli import _parser

    top = _parser()
    sub = next(a for a in top._actions if isinstance(a, argparse._SubParsersAction))
    assert set(sub.choices) >= {"run", "translate", "coord", "plot", "view", "signal"}
    for name, parser in sub.choices.items():
        helps = []
        for action in parser._actions:
            if isinstance(action, argparse._HelpAction):
                continue
            assert action.help, f"dp3d-lmp {name}: {action.dest} has no help"
            helps.append(action.help)
        assert len(helps) == len(set(helps)), f"dp3d-lmp {name}: a help text used twice"
