"""compute dp3d/solid: the packing's particles as LAMMPS holds them (their number, solid
volume, mean radius and the standard deviation of their radii), which the density of eq.
(63)'s volume and dp3D's C30rp, C18Npart, C21rp_mic and C22sigma_rp read. Measured at each
neighbor-list build, with sums that do not depend on the order of the terms."""

import math
import random

from mpi4py import MPI  # noqa: F401  (before lammps)

import pytest
from lammps import LMP_STYLE_GLOBAL, LMP_TYPE_VECTOR

from dp3d_lmp.translators.plugin_columns import SOLID_VECTOR

from scenes import sphere_scene

RADII = (1.0e-3, 1.3e-3, 0.7e-3, 1.1e-3, 0.95e-3)
SPACING = 3.0e-3          # apart: no contact


def measures(lmp) -> dict[str, float]:
    vector = lmp.numpy.extract_compute("solid", LMP_STYLE_GLOBAL, LMP_TYPE_VECTOR)
    return {name: float(vector[k]) for k, name in enumerate(SOLID_VECTOR)}


def scene(radii, after=(), **kwargs):
    spheres = [(1, -6e-3 + SPACING * k, 0.0, 0.0, 2.0 * r) for k, r in enumerate(radii)]
    return sphere_scene(spheres, ["pair_coeff 1 1 hertz 1e9"],
                        after=["compute solid all dp3d/solid", "thermo_style custom step "
                               "c_solid[1] c_solid[2] c_solid[3] c_solid[4]",
                               "timestep 1e-9", *after], **kwargs)


def expected(radii) -> dict[str, float]:
    n = len(radii)
    mean = sum(radii) / n
    return {"particles": n, "solid_volume": sum(4.0 / 3.0 * math.pi * r ** 3 for r in radii),
            "mean_radius": mean,
            "radius_deviation": math.sqrt(sum((r - mean) ** 2 for r in radii) / n)}


def test_the_measures_follow_their_definitions():
    """Solid volume sum 4/3 pi r^3, mean radius, deviation over the particles (dp3D's
    C22sigma_rp, as the translation computed it from the coordinate file): to 1e-15."""
    lmp = scene(RADII)
    got, want = measures(lmp), expected(RADII)
    lmp.close()
    assert got["particles"] == 5
    for name in ("solid_volume", "mean_radius", "radius_deviation"):
        assert got[name] == pytest.approx(want[name], rel=1e-14), name


def test_equal_radii_have_no_deviation():
    lmp = scene([1.0e-3] * 4)
    got = measures(lmp)
    lmp.close()
    assert got["radius_deviation"] == 0.0
    assert got["mean_radius"] == 1.0e-3
    assert got["solid_volume"] == pytest.approx(4 * 4.0 / 3.0 * math.pi * 1e-9, rel=1e-15)


def test_they_follow_radii_set_and_particles_deleted_between_runs():
    lmp = scene(RADII)
    lmp.command("set atom 2 diameter 2.0e-3")        # 1.3 mm -> 1.0 mm
    lmp.command("run 0")
    radii = list(RADII)
    radii[1] = 1.0e-3
    got = measures(lmp)
    assert got["solid_volume"] == pytest.approx(expected(radii)["solid_volume"], rel=1e-14)
    lmp.command("group gone id 1 3")
    lmp.command("delete_atoms group gone")
    lmp.command("run 0")
    left = [radii[1], radii[3], radii[4]]
    got = measures(lmp)
    lmp.close()
    assert got["particles"] == 3
    for name in ("solid_volume", "mean_radius", "radius_deviation"):
        assert got[name] == pytest.approx(expected(left)[name], rel=1e-13), name


def test_during_a_run_they_are_refreshed_at_each_neighbor_build():
    """Radii shrinking during a run (fix adapt, every particle to one diameter): measured
    anew at the builds, so with a build every step the measures at the end are those of the
    radii at the end; with no build during the run they keep those of its start."""
    shrink = ["variable d equal 2.0e-3*(1.0-1.0e-3*step)",
              "fix shrink all adapt 1 atom diameter v_d reset no"]
    for check, fresh in (("every 1 delay 0 check no", True),
                         ("every 1000 delay 0 check no", False)):
        lmp = scene([1.0e-3] * 4, dynamic_radius=True, after=[f"neigh_modify {check}"])
        start = measures(lmp)
        for c in shrink:
            lmp.command(c)
        lmp.command("run 10")
        now = [float(r) for r in lmp.numpy.extract_atom("radius")[:4]]
        got = measures(lmp)
        lmp.close()
        assert max(now) < 1.0e-3 * (1 - 5e-3)
        if fresh:
            assert got["solid_volume"] == pytest.approx(expected(now)["solid_volume"],
                                                        rel=1e-14)
            assert got["mean_radius"] == pytest.approx(now[0], rel=1e-15)
        else:
            assert got == start


MEASURE_INPUT = """units si
atom_style sphere
atom_modify map array
boundary p p p
region b block -0.01 0.01 -0.01 0.01 -0.01 0.01
create_box 1 b
{atoms}
pair_style dp3d
pair_coeff 1 1 hertz 1e9
compute solid all dp3d/solid
thermo_style custom step c_solid[1] c_solid[2] c_solid[3] c_solid[4]
thermo_modify format float %.17g
timestep 1e-12
run 0
print "measures $(c_solid[1]:%.17g) $(c_solid[2]:%.17g) $(c_solid[3]:%.17g) $(c_solid[4]:%.17g)"
"""


@pytest.mark.scene
def test_they_are_the_same_bits_on_one_rank_and_on_two(tmp_path):
    """500 radii spread over two decades, on one rank and split between two (lmp -in): the
    same four numbers to the last bit, which summing the ranks' doubles would not give."""
    import shutil
    import subprocess
    import sys
    from pathlib import Path

    bin_dir = Path(sys.executable).parent
    mpirun = bin_dir / "mpirun"
    if not mpirun.exists() or shutil.which(str(bin_dir / "lmp")) is None:
        pytest.skip("the mpich wheel's mpirun or the lammps wheel's lmp is missing")
    rng = random.Random(7)
    atoms = []
    for k in range(1, 501):   # on a lattice of 2 mm, radii 10 to 900 microm: no overlap
        x, y, z = (-9e-3 + 2e-3 * ((k - 1) // m % 10) for m in (1, 10, 100))
        r = 10e-6 * 90 ** rng.random()
        atoms += [f"create_atoms 1 single {x!r} {y!r} {z!r}", f"set atom {k} diameter {2 * r!r}"]
    script = tmp_path / "in.measures"
    script.write_text(MEASURE_INPUT.format(atoms="\n".join(atoms)))
    printed = []
    for ranks in (1, 2):
        cmd = [str(bin_dir / "lmp"), "-in", str(script), "-log", "none"]
        if ranks == 2:
            cmd = [str(mpirun), "-np", "2", *cmd]
        out = subprocess.run(cmd, capture_output=True, text=True, timeout=300, cwd=tmp_path)
        assert out.returncode == 0, out.stdout + out.stderr
        printed.append([line for line in out.stdout.splitlines()
                        if line.startswith("measures")][0])
    assert printed[0] == printed[1]
    assert float(printed[0].split()[1]) == 500
