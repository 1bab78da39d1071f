"""Laws per type pair (issue 15, item 1): in one scene, each pair of materials follows its
own normal and tangential law, as on its own; a contact's phase chooses its law (a snapped
adhesive plastic contact is gone, eqs. 11-12).

Three pairs of spheres far apart: A of types 1 1 (JKR + Mindlin), B of types 2 2 (plastic,
no friction), C of types 1 2 (Hertz with its own E*, Coulomb)."""
import math

from mpi4py import MPI  # noqa: F401

import numpy as np
import pytest

from dp3d_lmp.translators.numerics import effective_modulus

from scenes import sphere_scene

E, NU, R = 1.0e9, 0.3, 1.0e-3
ESTAR = effective_modulus(E, NU, E, NU)
ESTAR_C = 2.0 * ESTAR
GSTAR = E / (4.0 * (2.0 - NU) * (1.0 + NU))
W, SIGMA_STAR, MU = 0.5, 1.0e6, 0.3
DELTA = 10e-6
RSTAR = R / 2
LAWS = {
    "A": (1, 1, f"hertz {ESTAR!r} jkr {W!r} mindlin {GSTAR!r} {MU!r}"),
    "B": (2, 2, f"hertz {ESTAR!r} plastic {SIGMA_STAR!r} 0.0"),
    "C": (1, 2, f"hertz {ESTAR_C!r} coulomb {MU!r}"),
}
# each pair along x, 4 mm apart along y
OFFSET = {"A": 0.0, "B": 4e-3, "C": -4e-3}


def spheres(names):
    out = []
    for name in names:
        ti, tj, _ = LAWS[name]
        y = OFFSET[name]
        out += [(ti, 0.0, y, 0.0, 2 * R), (tj, 2 * R - DELTA, y, 0.0, 2 * R)]
    return out


def scene(names, coeffs, log, style="dp3d", history=None):
    """The pairs names; their spheres moving, sliding and spinning; coeffs: pair_coeff lines."""
    n = 2 * len(names)
    motion = []
    for k in range(1, n + 1, 2):
        motion += [f"set atom {k} vx 0.3", f"set atom {k} vy 0.2", f"set atom {k + 1} omega 0 0 50"]
    if history is not None:
        style += f" history_file {history}"
    return sphere_scene(spheres(names), coeffs, pair_style=style, types=2,
                        after=[f"log {log}", "set group all density 7800",
                               "velocity all set 0 0 0", *motion,
                               "fix move all nve/sphere", "timestep 1e-8"])


def by_tag(lmp, name):
    """Per-atom values name in tag order (LAMMPS sorts its atoms in space)."""
    n = lmp.get_natoms()
    order = np.argsort(lmp.numpy.extract_atom("id")[:n])
    return lmp.numpy.extract_atom(name)[:n][order].copy()


def mixed_coeffs():
    return [f"pair_coeff {ti} {tj} {law}" for ti, tj, law in LAWS.values()]


def alone_coeffs(name):
    """Every type pair with the law of pair name: the scene of that law alone."""
    law = LAWS[name][2]
    return [f"pair_coeff {ti} {tj} {law}" for ti, tj in ((1, 1), (2, 2), (1, 2))]


def test_each_type_pair_follows_its_own_normal_law(tmp_path):
    log = tmp_path / "log"
    lmp = scene(["A", "B", "C"], mixed_coeffs(), log)
    f = by_tag(lmp, "f")[:, 0]
    lmp.close()
    a = math.sqrt(RSTAR * DELTA)                                           # eq. (3)
    hertz = 4.0 / 3.0 * ESTAR * a * DELTA                                  # eq. (1)
    jkr = hertz - 2.0 * math.sqrt(2.0 * math.pi * W * ESTAR) * a ** 1.5   # eq. (3)
    # eq. (6) with M = 0, the printed prefactor 2^(1-M), c^2 = 1.43 (docs/references.md 1)
    storakers = 2.0 * 3.0 * math.pi * SIGMA_STAR * 1.43 * RSTAR * DELTA
    assert storakers < hertz    # yielded: eq. (9)
    assert f[1] == pytest.approx(jkr, rel=1e-12)
    assert f[3] == pytest.approx(storakers, rel=1e-12)
    assert f[5] == pytest.approx(2.0 * hertz, rel=1e-12)
    assert "pair dp3d: the generic kernel" in log.read_text()


def test_a_mixed_scene_moves_each_pair_as_its_law_alone_bit_for_bit(tmp_path):
    """200 steps of sliding, rolling and loading: each pair's positions, forces and torques in
    the mixed scene are those of a scene where every type pair has its law."""
    lmp = scene(["A", "B", "C"], mixed_coeffs(), tmp_path / "log")
    lmp.command("run 200")
    mixed = [by_tag(lmp, q) for q in ("x", "f", "torque")]
    lmp.close()
    for k, name in enumerate(("A", "B", "C")):
        alone = scene([name], alone_coeffs(name), tmp_path / f"log.{name}")
        alone.command("run 200")
        got = [by_tag(alone, q) for q in ("x", "f", "torque")]
        alone.close()
        for q, (m, g) in enumerate(zip(mixed, got, strict=True)):
            assert np.array_equal(m[2 * k:2 * k + 2], g), (name, ("x", "f", "torque")[q])
    # friction acted on A and C (torques), none on B
    assert np.abs(mixed[2][[0, 1, 4, 5]]).max() > 0.0
    assert np.abs(mixed[2][[2, 3]]).max() == 0.0


def test_a_snapped_adhesive_plastic_pair_is_gone_beside_pairs_of_other_laws(tmp_path):
    """Pair B's contact restarts snapped off (flag 2, its broken phase): N = 0 while its
    spheres overlap, the pairs of other laws unchanged."""
    laws = dict(LAWS)
    LAWS["B"] = (2, 2, f"hertz {ESTAR!r} jkr {W!r} plastic {SIGMA_STAR!r} 0.0")
    try:
        history = tmp_path / "history.si"
        # tag_i tag_j h_x h_y h_z delta_max flag (SI)
        history.write_text(f"3 4 0 0 0 {2 * DELTA!r} 2\n")
        forces = []
        for hist in (history, None):
            lmp = scene(["A", "B", "C"], mixed_coeffs(), tmp_path / "log", history=hist)
            forces.append(by_tag(lmp, "f")[:, 0])
            lmp.close()
    finally:
        LAWS.update(laws)
    snapped, fresh = forces
    assert snapped[2] == 0.0 and snapped[3] == 0.0
    assert fresh[3] > 0.0
    assert np.array_equal(snapped[[0, 1, 4, 5]], fresh[[0, 1, 4, 5]])


@pytest.mark.parametrize("words, said", [
    ("hertz 0.0", "hertz E\\* must be > 0, found 0"),
    (f"hertz {ESTAR!r} plastic -1e6 0.0", "plastic sigma\\* must be > 0, found -1e\\+06"),
    (f"hertz {ESTAR!r} plastic 1e6 -0.5", "plastic hardening M must be >= 0, found -0.5"),
    (f"hertz {ESTAR!r} jkr -0.1", "work of adhesion must be >= 0"),
    (f"hertz {ESTAR!r} mindlin {GSTAR!r}", "'mindlin' needs 2 values"),
    (f"hertz {ESTAR!r} coulomb -0.3", "friction coefficient must be >= 0"),
    (f"hertz {ESTAR!r} coated 0 1e9 0.1 0.1", "coated E2\\* must be > 0"),
    (f"hertz {ESTAR!r} large_dens 1e6 0.2 1 2 3 4 5", "'large_dens' needs 11 values"),
    (f"hertz {ESTAR!r} large_dens 1e6 0.2 -1 -2 -3 -4 -5 0 0 2 1", "large_dens d1 must be > 0"),
    (f"hertz {ESTAR!r} coated 1e9 1e9 0.1 0.1 jkr 0.1", "'coated' combines with hertz only"),
    (f"hertz {ESTAR!r} plastic 1e6 0 mindlin", "'mindlin' needs 2 values"),
])
def test_each_law_checks_its_pair_coeff_words(words, said):
    """The words after each law's keyword are read and checked by the law (laws/*.h)."""
    with pytest.raises(Exception, match=f"pair_coeff dp3d: {said}"):
        sphere_scene([(1, 0.0, 0.0, 0.0, 2 * R)], [f"pair_coeff 1 1 {words}"])



def test_a_contact_history_that_changes_its_layout_between_runs_is_refused():
    """LAMMPS keeps the contacts' history between runs in a NEIGH_HISTORY fix of the size
    the first run's laws declared: a later run whose laws keep more is stopped, not run on
    history values read at the wrong places."""
    lmp = sphere_scene([(1, 0.0, 0.0, 0.0, 2 * R), (1, 2 * R - DELTA, 0.0, 0.0, 2 * R)],
                       [f"pair_coeff 1 1 {LAWS['A'][2]}"])    # Mindlin: 3 values
    lmp.command(f"pair_coeff 1 1 hertz {ESTAR!r} jkr {W!r} mindlin {GSTAR!r} 0.1")
    lmp.command("run 0")    # the same layout: runs
    lmp.command(f"pair_coeff 1 1 hertz {ESTAR!r} plastic {SIGMA_STAR!r} 0 mindlin {GSTAR!r} 0.1")
    with pytest.raises(Exception, match="keep 5 history values per contact, those of the "
                                        "runs before kept 3"):
        lmp.command("run 0")
    lmp.close()


def test_radii_grown_between_runs_set_the_next_runs_cutoff():
    """Each run takes the types' largest radii for its neighbor cutoff (init_style): two
    spheres 20 um apart touch once grown by 30 um between runs, with eq. (1)'s force."""
    gap = 20e-6
    lmp = sphere_scene([(1, 0.0, 0.0, 0.0, 2 * R), (1, 2 * R + gap, 0.0, 0.0, 2 * R)],
                       [f"pair_coeff 1 1 hertz {ESTAR!r}"], after=["timestep 1e-9"])
    assert np.abs(by_tag(lmp, "f")).max() == 0.0
    grown = R + 15e-6
    lmp.command(f"set atom * diameter {2 * grown!r}")
    lmp.command("run 0")
    delta = 2 * grown - (2 * R + gap)
    expected = 4.0 / 3.0 * ESTAR * math.sqrt(grown / 2 * delta) * delta     # eq. (1)
    assert by_tag(lmp, "f")[1, 0] == pytest.approx(expected, rel=1e-12)
    lmp.close()


def test_a_radius_that_grows_past_the_cutoff_during_a_run_stops_it():
    """A fix that changes radii (fix adapt here; grain growth later) may not let them grow
    past the largest radius the run's neighbor cutoff was set from: the run stops, naming
    the particle, instead of missing its contacts."""
    lmp = sphere_scene([(1, 0.0, 0.0, 0.0, 2 * R), (1, 4 * R, 0.0, 0.0, 2 * R)],
                       [f"pair_coeff 1 1 hertz {ESTAR!r}"], run0=False, dynamic_radius=True,
                       after=["timestep 1e-9", "neigh_modify every 1 delay 0 check no",
                              f"variable d equal {2 * R!r}*(1+0.01*step)",
                              "fix grow all adapt 1 atom diameter v_d"])
    with pytest.raises(Exception, match="particle 1 has grown to radius .* past .* the "
                                        "largest of its type when the run started"):
        lmp.command("run 10")
    lmp.close()


MIXED_INPUT = """units si
atom_style sphere
atom_modify map array
newton on
boundary f f f
comm_modify vel yes
region b block -0.01 0.01 -0.01 0.01 -0.01 0.01
create_box 2 b
{atoms}
pair_style dp3d
{coeffs}
set group all density 7800
velocity all set 0 0 0
{motion}
fix move all nve/sphere
timestep 1e-8
run 300
write_dump all custom {dump} id x y z vx vy vz fx fy fz tqx tqy tqz &
    modify sort id format float %.17g
"""


@pytest.mark.scene
def test_a_mixed_scene_on_two_ranks_moves_as_on_one(tmp_path):
    """The three pairs of other laws, each straddling the boundary between the two ranks'
    halves (x = 0): the contacts with ghosts, their history moving between ranks, give the
    positions, velocities, forces and torques of one rank bit for bit (each particle has one
    contact, so no sum can change order)."""
    import shutil
    import subprocess
    import sys
    from pathlib import Path

    bin_dir = Path(sys.executable).parent
    mpirun = bin_dir / "mpirun"
    if not mpirun.exists() or shutil.which(str(bin_dir / "lmp")) is None:
        pytest.skip("the mpich wheel's mpirun or the lammps wheel's lmp is missing")
    atoms = []
    for k, (t, x, y, z, d) in enumerate(spheres(["A", "B", "C"]), start=1):
        x -= R    # each pair across x = 0
        atoms += [f"create_atoms {t} single {x!r} {y!r} {z!r}", f"set atom {k} diameter {d!r}"]
    motion = []
    for k in range(1, 7, 2):
        motion += [f"set atom {k} vx 0.3", f"set atom {k} vy 0.2", f"set atom {k + 1} omega 0 0 50"]
    dumps = []
    for ranks in (1, 2):
        dump = tmp_path / f"final.{ranks}"
        script = tmp_path / f"in.{ranks}"
        script.write_text(MIXED_INPUT.format(atoms="\n".join(atoms),
                                             coeffs="\n".join(mixed_coeffs()),
                                             motion="\n".join(motion), dump=dump))
        cmd = [str(bin_dir / "lmp"), "-in", str(script), "-log", "none", "-screen", "none"]
        if ranks == 2:
            cmd = [str(mpirun), "-np", "2", *cmd]
        out = subprocess.run(cmd, capture_output=True, text=True, timeout=300, cwd=tmp_path)
        assert out.returncode == 0, out.stdout + out.stderr
        dumps.append(dump.read_text().splitlines()[9:])    # the rows after the header
    assert len(dumps[0]) == 6
    assert dumps[0] == dumps[1]
