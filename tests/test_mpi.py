"""1 and 2 MPI ranks give the same density and stress after 1000 steps of a dense scene.

Tolerance: the two runs differ only in the order in which contact forces are summed (other
neighbour orders and ghost atoms), a round-off of 1e-16 relative per step. A jammed packing
amplifies it, but over 1000 quasi-static steps the amplification stays far below 1e4, so
the stress must agree to 1e-9 relative (measured: equal to the 13 printed digits).
The density depends only on the box, which both runs move identically: it must agree
to 1e-14.
"""

import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from dp3d_lmp.translators.coordfile import format_coord, read_coord

ROOT = Path(__file__).resolve().parents[1]
BIN = Path(sys.executable).parent


def run(args):
    out = subprocess.run(args, capture_output=True, text=True, timeout=600)
    assert out.returncode == 0, out.stdout + out.stderr


def last_row(path):
    lines = path.read_text().splitlines()
    return dict(zip(lines[0].split(), map(float, lines[-1].split()), strict=True))


@pytest.mark.scene
def test_one_and_two_ranks_agree(tmp_path):
    mpirun = BIN / "mpirun"
    if not mpirun.exists():
        pytest.skip("the mpich wheel's mpirun is missing")
    src = tmp_path / "pack"
    shutil.copytree(ROOT / "examples" / "elastic_compaction", src,
                    ignore=shutil.ignore_patterns("output", "lammps"))
    p = src / "input_dp3D"
    p.write_text(p.read_text().replace("density>=0.6700E+00", "density>=0.6500E+00")
                 .replace("frict(1,1)=0.", "frict(1,1)=0.3"))
    run([str(BIN / "dp3d-lmp"), str(src)])
    dense = read_coord(sorted((src / "output").glob("_coord*"))[-1])
    case = tmp_path / "dense"
    case.mkdir()
    (case / "gas200").write_text(format_coord(dense))
    (case / "input_dp3D").write_text(p.read_text().replace("density>=0.6500E+00",
                                                           "timestep>=1000"))
    run([str(BIN / "dp3d-lmp"), str(case), "--out", str(tmp_path / "one")])
    run([str(mpirun), "-np", "2", str(BIN / "dp3d-lmp"), str(case), "--out",
         str(tmp_path / "two")])
    one, two = last_row(tmp_path / "one" / "tstress"), last_row(tmp_path / "two" / "tstress")
    assert one["timestep"] == two["timestep"] == 1000
    assert one["pressure"] > 1e5                          # a loaded, frictional packing
    assert two["density"] == pytest.approx(one["density"], rel=1e-14)
    scale = max(abs(one[k]) for k in ("sig_xx", "sig_yy", "sig_zz"))
    for k in ("sig_xx", "sig_yy", "sig_zz", "sig_xy", "sig_xz", "sig_yz", "pressure"):
        assert abs(two[k] - one[k]) <= 1e-9 * scale, k
    # zave's contact statistics (C11-C20): each contact tallied once over the ranks
    z1, z2 = (_last_dp3d_row(tmp_path / d / "zave") for d in ("one", "two"))
    assert z1["C5zaver"] > 0.0 and z1["C11ameanoR"] > 0.0
    for k in ("C5zaver", "C12%kelastu", "C13%ktensile", "C15%stick", "C14ksnap"):
        assert z2[k] == z1[k], k
    for k in ("C11ameanoR", "C16ao2rpeq", "C19ho2rpeq", "C20hmeanoR"):
        assert z2[k] == pytest.approx(z1[k], rel=1e-9), k
    # the particles' stresses of the last _coord (eq. 61): each rank tallies its particles'
    # shares, the ghosts' go back to their owners; the same to 1e-9 as on one rank
    last = sorted(p for p in (tmp_path / "one").glob("_coord*") if p.name[6:].isdigit())[-1]
    c1, c2 = read_coord(last), read_coord(tmp_path / "two" / last.name)
    for p1, p2 in zip(c1.particles, c2.particles, strict=True):
        for a, b in zip(p1.extra, p2.extra, strict=True):
            assert abs(float(a) - float(b)) <= 1e-9 * scale


def _last_dp3d_row(path) -> dict[str, float]:
    """The last row of a dp3D-layout table (tstress, zave, cstatus) by its column names."""
    lines = [line for line in path.read_text().splitlines() if line.strip()]
    return dict(zip(lines[0].split(), map(float, lines[-1].split()), strict=True))


@pytest.mark.scene
@pytest.mark.parametrize("alpha2", [0.0, 100.0])
def test_large_dens_on_one_and_two_ranks(tmp_path, alpha2):
    """large_dens from a jammed packing, 5000 steps with three tessellations: the local
    densities of the particles near the rank boundary reach the other rank's contacts as
    ghosts (fix dp3d/local_density's forward communication).

    With and without the density term of eq. (18) (alpha2 = 100, 0) the stresses agree to
    1e-9, the tolerance of the test above: compute dp3d/radical_cell cuts each cell by the
    same neighbours in the same order on any number of ranks (LAMMPS's voronoi/atom, used
    before, gave ten of these 200 cells volumes that differed by up to 3e-4 on 2 ranks)."""
    mpirun = BIN / "mpirun"
    if not mpirun.exists():
        pytest.skip("the mpich wheel's mpirun is missing")
    jam = tmp_path / "jam"
    shutil.copytree(ROOT / "examples" / "elastic_compaction", jam,
                    ignore=shutil.ignore_patterns("output", "lammps"))
    p = jam / "input_dp3D"
    p.write_text(p.read_text().replace("density>=0.6700E+00", "epsvdot<=0.1000E-07\n"
                                       "time>=0.2000E+05")
                 .replace("epszdot=-0.1000E-03", "epszdot=-0.1000E-03\npressure=0.1000E+07"))
    run([str(BIN / "dp3d-lmp"), str(jam)])
    case = tmp_path / "ld"
    case.mkdir()
    (case / "gas200").write_text(format_coord(read_coord(
        sorted((jam / "output").glob("_coord*"))[-1])))
    text = p.read_text().replace("epsvdot<=0.1000E-07\ntime>=0.2000E+05", "timestep>=5000")
    text = text.replace("\npressure=0.1000E+07", "")
    for a, b in (("\njamming\n", "\nelasto_plasticity\n"),
                 ("# constant_velocity gravity thermal\nnone",
                  "# constant_velocity gravity thermal\nlarge_dens"),
                 ("# friction parameters:", "# plastic parameters (Pa for stress):\n"
                  "sigy(1)=0.1000E+09\nMstrain=0.\n\n# bond strength in tension (Pa):\n"
                  "sig_N(1,1)=0.5000E+09\n\n# friction parameters:")):
        assert a in text, a
        text = text.replace(a, b)
    (case / "input_dp3D").write_text(text)
    (case / "harthong_coefficients").write_text(
        "# test values\nalpha1=6.7\nbeta1=0.\ngamma1=0.\ndelta1=0.\n"
        f"alpha2={alpha2}\n")
    run([str(BIN / "dp3d-lmp"), "voronoi", str(case / "gas200")])
    run([str(BIN / "dp3d-lmp"), str(case), "--out", str(tmp_path / "one")])
    run([str(mpirun), "-np", "2", str(BIN / "dp3d-lmp"), str(case), "--out",
         str(tmp_path / "two")])
    calls = {ranks: int((tmp_path / ranks / "log").read_text()
                        .split("Number of calls to get_density_voronoi: ")[1].split()[0])
             for ranks in ("one", "two")}
    assert calls["one"] == calls["two"] >= 3, calls     # the start's, on the way, the end's
    one, two = last_row(tmp_path / "one" / "tstress"), last_row(tmp_path / "two" / "tstress")
    assert one["timestep"] == two["timestep"] == 5000
    assert one["pressure"] > 1e6
    scale = max(abs(one[k]) for k in ("sig_xx", "sig_yy", "sig_zz"))
    for k in ("sig_xx", "sig_yy", "sig_zz", "sig_xy", "sig_xz", "sig_yz", "pressure"):
        assert abs(two[k] - one[k]) <= 1e-9 * scale, k


@pytest.mark.scene
@pytest.mark.parametrize("control, steps", [("kin_energy=1.E-07\nctrl_fact=100.", 20000),
                                            ("ferror=0.03\nctrl_fact=10.", 20000),
                                            ("vmax=100.\nctrl_fact=100.", 12000)])
def test_kin_energy_control_on_one_and_two_ranks(tmp_path, control, steps):
    """kin_energy= (guide 2.9): every rank reads the same global eq. (24), so the ranks
    share one multiplier. The control feeds the packing's kinetic energy, which amplifies
    the summation-order round-off faster than an uncontrolled run: measured, 1 and 2 ranks
    differ by 5e-4 on the multiplier and 8e-4 on sigma_zz after 20 000 steps of the close
    die (3e-5 on sigma_zz without the control). Tolerance 5e-3. ferror= reads dp3D's force
    error, the same global mean on every rank (compute dp3d/force_error's exact sum); vmax=
    the largest particle speed, a maximum over the ranks. That control, on one particle's
    speed, amplifies the round-off faster: measured, 1 and 2 ranks differ by 3e-8 on the
    multiplier at step 10 000, 6e-5 at 12 000 (C28 6e-4), 5e-3 at 20 000; compared at
    12 000."""
    from test_quasi_static import with_control

    mpirun = BIN / "mpirun"
    if not mpirun.exists():
        pytest.skip("the mpich wheel's mpirun is missing")
    case = tmp_path / "closedie"
    shutil.copytree(ROOT / "examples" / "closedie_compact", case,
                    ignore=shutil.ignore_patterns("output", "lammps", "*.png"))
    p = case / "input_dp3D"
    p.write_text(with_control(p.read_text(), control)
                 .replace("density>=0.8500E+00", f"timestep>={steps}"))
    run([str(BIN / "dp3d-lmp"), str(case), "--out", str(tmp_path / "one")])
    run([str(mpirun), "-np", "2", str(BIN / "dp3d-lmp"), str(case), "--out",
         str(tmp_path / "two")])
    one, two = last_row(tmp_path / "one" / "tstress"), last_row(tmp_path / "two" / "tstress")
    assert one["timestep"] == two["timestep"] == steps
    assert one["rate_factor"] != 1.0                      # the control acted
    for k in ("rate_factor", "sig_zz", "density", "C28ferror") + \
            (("vmax",) if "vmax" in control else ()):
        assert two[k] == pytest.approx(one[k], rel=5e-3), k


@pytest.mark.parametrize("rank", [0, 1])
def test_a_fault_on_one_rank_ends_every_rank(example_copy, tmp_path, rank):
    """An error on one MPI rank alone (here an OSError injected on that rank after the first
    chunk, as when rank 0's output folder vanishes) ends both ranks at once with exit code
    4, the message printed once, naming the rank, and no traceback; none hangs."""
    mpirun = BIN / "mpirun"
    if not mpirun.exists():
        pytest.skip("the mpich wheel's mpirun is missing")
    env = dict(os.environ, DP3D_LMP_FAULT_RANK=str(rank))
    out = subprocess.run([str(mpirun), "-np", "2", str(BIN / "dp3d-lmp"), str(example_copy),
                          "--out",
                          str(tmp_path / "o")], capture_output=True, text=True, timeout=300,
                         env=env)
    text = out.stdout + out.stderr
    assert out.returncode == 4, text
    assert text.count("injected fault") == 1, text
    assert f"(MPI rank {rank} of 2)" in text and "Traceback" not in text


@pytest.mark.scene
def test_viscoplastic_on_one_and_two_ranks(tmp_path):
    """The viscoplasticity mode (examples/closedie_viscoplast, 400 particles, eqs. 58-60 with
    the viscous shear) over 3000 steps: its forces follow the ghosts' velocities (comm_modify
    vel), and its masses the stress. The contact counts agree exactly; the stresses to 1e-9
    over the first 1200 steps, as above, but this packing's motion amplifies the round-off
    much faster than the elastic one's (measured on the example to 0.70: 1e-13 relative at
    step 1400, 2e-4 by step 3000, then 1-3e-4 to the end; with 5 times heavier masses and 5
    times shorter steps the same, 1.7e-4: the packing's, not the step's; docs/numerics.md),
    so to 1e-3 after."""
    from conftest import read_rows

    mpirun = BIN / "mpirun"
    if not mpirun.exists():
        pytest.skip("the mpich wheel's mpirun is missing")
    case = tmp_path / "case"
    shutil.copytree(ROOT / "examples" / "closedie_viscoplast", case,
                    ignore=shutil.ignore_patterns("output", "lammps"))
    p = case / "input_dp3D"
    p.write_text(p.read_text().replace("density>=0.8500E+00", "timestep>=3000"))
    run([str(BIN / "dp3d-lmp"), str(case), "--out", str(tmp_path / "one")])
    run([str(mpirun), "-np", "2", str(BIN / "dp3d-lmp"), str(case), "--out",
         str(tmp_path / "two")])
    one, two = (read_rows(tmp_path / d / "tstress") for d in ("one", "two"))
    assert len(one) == len(two) > 10 and one[-1]["timestep"] == two[-1]["timestep"] == 3000
    assert one[-1]["pressure"] > 5e5
    early = 0
    for r1, r2 in zip(one, two, strict=True):
        assert r1["timestep"] == r2["timestep"]
        scale = max(abs(r1[k]) for k in ("sig_xx", "sig_yy", "sig_zz"))
        tolerance = 1e-9 if r1["timestep"] <= 1200 else 1e-3
        early += r1["timestep"] <= 1200
        for k in ("sig_xx", "sig_yy", "sig_zz", "sig_xy", "sig_xz", "sig_yz", "pressure"):
            assert abs(r2[k] - r1[k]) <= tolerance * scale, (k, r1["timestep"])
    assert early >= 5
    s1, s2 = (_last_dp3d_row(tmp_path / d / "cstatus") for d in ("one", "two"))
    assert s1["C33viscoplast"] == s2["C33viscoplast"] == s1["C5kn1"] > 1000


def write_bonded_lattice(folder: Path, particle_strength: bool = False) -> None:
    """64 spheres of R = 0.1 mm on a jittered cubic lattice of 0.19 mm in a periodic box,
    each bonded to its six neighbours (the stiffness model, K_N 1e9 Pa, sig_N 1 MPa, sig_T
    0.5 MPa, free rotations), pulled along x at 1e-3 /s until about half the bonds along x
    have broken (the strain of eq. 30's sig_N: 1.6e-3). particle_strength: part_hydrostatic
    in place of eq. (30), sig_T 0 and sig_N 0.3 MPa, each particle's strength."""
    import random

    sys.path.insert(0, str(ROOT / "benchmarks"))
    import dp3d_bond_laws as chains

    from dp3d_lmp.translators.coordfile import CoordFile, Particle, in_millimetres

    rng = random.Random(7)
    n, s = 4, 0.19
    index = {}
    particles = []
    for a in range(n):
        for b in range(n):
            for c in range(n):
                index[(a, b, c)] = len(particles) + 1
                particles.append(Particle(1, "cu", *(s * (k - (n - 1) / 2)
                                                     + rng.uniform(-0.002, 0.002)
                                                     for k in (a, b, c)), 0.1))
    def neighbour(site: tuple[int, int, int], axis: int) -> int:
        return index[tuple((q + (k == axis)) % n for k, q in enumerate(site))]

    bonds = sorted({tuple(sorted((index[site], neighbour(site, d))))
                    for site in index for d in range(3)})
    half = n * s / 2
    coord = CoordFile(box=(-half, -half, -half, half, half, half), particles=tuple(particles),
                      bonds=tuple(bonds), bond_type="geom")
    folder.mkdir(parents=True)
    (folder / "chain4").write_text(format_coord(in_millimetres(coord, "mm")))
    text = chains.input_text(dict(shape="x", kn={1: 1e9}, kt={1: 5e8}, rate=1e-3,
                                  strain=2.6e-3, sig_n=0.3e6 if particle_strength else 1e6,
                                  sig_t=0.0 if particle_strength else 0.5e6, no_rotation=False))
    if particle_strength:
        text = text.replace("# bond key words:\nstiffness", "# bond key words:\nstiffness\n"
                            "part_hydrostatic")
    (folder / "input_dp3D").write_text(text.replace("damping=0.0000E+00", "damping=0.5000E-01"))


@pytest.mark.scene
def test_bonds_on_one_and_two_ranks(tmp_path):
    """Stiffness bonds (their history rides with LAMMPS's contact history across ranks, and
    each pair is computed once with newton on): 1 and 2 ranks give the same bonds that hold
    at every output, exactly (192, then 161 and 148 as a plane of them breaks), and the same
    stresses to 1e-9 while every bond holds. Once the lattice has come apart its free pieces
    turn and collide, which amplifies the round-off of the summation order (measured: 1e-10
    of the stress before the breaks, 4e-10 at the first, then 1e-5 of the peak stress by the
    end, while the stress falls to 2e-3 of the peak): to 1e-4 of the peak there."""
    from conftest import read_rows

    mpirun = BIN / "mpirun"
    if not mpirun.exists():
        pytest.skip("the mpich wheel's mpirun is missing")
    case = tmp_path / "case"
    write_bonded_lattice(case)
    run([str(BIN / "dp3d-lmp"), str(case), "--out", str(tmp_path / "one")])
    run([str(mpirun), "-np", "2", str(BIN / "dp3d-lmp"), str(case), "--out",
         str(tmp_path / "two")])
    c1, c2 = (read_rows(tmp_path / d / "cstatus") for d in ("one", "two"))
    assert [r["C17bonded"] for r in c1] == [r["C17bonded"] for r in c2]
    assert c1[0]["C17bonded"] == 192 and c1[-1]["C17bonded"] < 160
    one, two = (read_rows(tmp_path / d / "tstress") for d in ("one", "two"))
    assert len(one) == len(two) > 10
    names = ("sig_xx", "sig_yy", "sig_zz", "sig_xy", "sig_xz", "sig_yz")
    peak = max(abs(r[k]) for r in one for k in names)
    held = 0
    for r1, r2, c in zip(one, two, c1, strict=True):
        whole = c["C17bonded"] == 192
        held += whole
        scale = max(abs(r1[k]) for k in ("sig_xx", "sig_yy", "sig_zz")) if whole else peak
        for k in names:
            assert abs(r2[k] - r1[k]) <= (1e-9 if whole else 1e-4) * scale, (k, r1["timestep"])
    assert held >= 5


@pytest.mark.scene
def test_part_hydrostatic_on_one_and_two_ranks(tmp_path):
    """part_hydrostatic sums each particle's shares on its owner (reverse communication)
    and tells the ghosts which particles break (forward communication): 1 and 2 ranks break
    the same bonds at the same outputs."""
    from conftest import read_rows

    mpirun = BIN / "mpirun"
    if not mpirun.exists():
        pytest.skip("the mpich wheel's mpirun is missing")
    case = tmp_path / "case"
    write_bonded_lattice(case, particle_strength=True)
    run([str(BIN / "dp3d-lmp"), str(case), "--out", str(tmp_path / "one")])
    run([str(mpirun), "-np", "2", str(BIN / "dp3d-lmp"), str(case), "--out",
         str(tmp_path / "two")])
    c1, c2 = (read_rows(tmp_path / d / "cstatus") for d in ("one", "two"))
    assert [r["C17bonded"] for r in c1] == [r["C17bonded"] for r in c2]
    assert c1[0]["C17bonded"] == 192 and c1[-1]["C17bonded"] < 192
    f1, f2 = ((tmp_path / d / "fract_bonds").read_text().splitlines()[1:] for d in ("one", "two"))
    assert sorted(f1) == sorted(f2) and f1


@pytest.mark.scene
def test_sintering_on_one_and_two_ranks(tmp_path):
    """The sintering mode (examples/sinter_velocity, 400 particles) to 0.66: each step's
    quasi-static solve (fix dp3d/viscous_solve) sums its conjugate-gradient products over the
    ranks, whose order differs, and stops at its tolerance (1e-6 of the residual and of the
    stresses in play); in the first steps, where new necks close fast and the necks'
    viscosities span a million, it stops at its 1000 iterations short of it. The two runs then
    differ by 3e-3 in the time of a step in the first hundred, by 5e-4 later (measured): the
    densities at equal steps agree to 2e-5, the stresses hold the target to 2e-3 from step
    100 (1e-2 before), and the time at 0.66 agrees to 1e-3."""
    from conftest import read_rows

    mpirun = BIN / "mpirun"
    if not mpirun.exists():
        pytest.skip("the mpich wheel's mpirun is missing")
    case = tmp_path / "case"
    shutil.copytree(ROOT / "examples" / "sinter_velocity", case,
                    ignore=shutil.ignore_patterns("output", "lammps"))
    p = case / "input_dp3D"
    p.write_text(p.read_text().replace("density>=0.9000E+00", "density>=0.6600E+00"))
    run([str(BIN / "dp3d-lmp"), str(case), "--out", str(tmp_path / "one")])
    run([str(mpirun), "-np", "2", str(BIN / "dp3d-lmp"), str(case), "--out",
         str(tmp_path / "two")])
    one, two = (read_rows(tmp_path / d / "tstress") for d in ("one", "two"))
    assert len(one) > 100
    target = -4e-3 * 1.72 / 6.75e-6
    for r1, r2 in zip(one, two, strict=False):     # the rows of the shorter run
        if r1["timestep"] != r2["timestep"]:
            continue
        assert abs(r1["density"] - r2["density"]) <= 2e-5, r1["timestep"]
        if r1["timestep"] > 0:      # the first steps' solves stop at their iterations
            for r in (r1, r2):
                assert r["sig_xx"] == pytest.approx(
                    target, rel=2e-3 if r["timestep"] > 100 else 1e-2), r["timestep"]
    assert one[-1]["time"] == pytest.approx(two[-1]["time"], rel=1e-3)
    s1, s2 = (_last_dp3d_row(tmp_path / d / "cstatus") for d in ("one", "two"))
    assert abs(s1["C5kn1"] - s2["C5kn1"]) <= 2 and s1["C29sinter"] > 1000
