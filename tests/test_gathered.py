"""dp3d_lmp/gathered.py: the particles LAMMPS holds now, by id, whatever their order in
LAMMPS's arrays and whether or not some have left the run."""

from mpi4py import MPI

import numpy as np
import pytest

from dp3d_lmp.gathered import gather_particles

from scenes import sphere_scene

R = 1e-3


def test_particles_by_id_after_sorting_and_a_deletion():
    # ids 1..5 placed from +x to -x, so that LAMMPS's spatial sort reorders them
    spheres = [(1, 4e-3 - 2e-3 * k, 0.0, 0.0, 2 * R * (1 + 0.1 * k)) for k in range(5)]
    lmp = sphere_scene(spheres, ["pair_coeff 1 1 hertz 1e9"],
                       after=["atom_modify sort 1 0.0", "timestep 1e-9"])
    lmp.command("group gone id 2 4")
    lmp.command("delete_atoms group gone compress no")    # ids kept
    lmp.command("run 1")
    now = gather_particles(lmp, MPI.COMM_WORLD, ("x", "radius"))
    lmp.close()
    assert now.ids.tolist() == [1, 3, 5]
    assert now["x"][:, 0] == pytest.approx([4e-3, 0.0, -4e-3])
    assert now["radius"] == pytest.approx([R, 1.2 * R, 1.4 * R])
    assert now.row(5) == 2
    with pytest.raises(KeyError, match=r"particles \[2\] are not in the run"):
        now.rows([1, 2])
    assert np.array_equal(now.rows([[5, 1]]), [[2, 0]])
