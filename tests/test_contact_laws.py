"""Pair dp3d laws on two particles against guide eqs. (1)-(4), against native pair granular
hertz/material + mindlin on two spheres, and the Mindlin history on 1 and 2 MPI ranks."""
import math

from mpi4py import MPI  # noqa: F401

import lammps
import numpy as np
import pytest

from dp3d_lmp.translators.numerics import effective_modulus
from dp3d_lmp.translators.plugin_columns import STATE_VECTOR, ref

from scenes import sphere_scene

E, NU, R1, R2 = 1.0e9, 0.3, 1.0e-3, 2.0e-3
ESTAR = effective_modulus(E, NU, E, NU)
GSTAR = E / (4.0 * (2.0 - NU) * (1.0 + NU))   # 1/G* = (2-nu)/G + (2-nu)/G, G = E/(2(1+nu))


def rstar(r1, r2):
    return r1 * r2 / (r1 + r2)


def pair_lmp(coeff, r1=R1, r2=R2, delta=10e-6, vt=0.0, dt=1e-7, style="dp3d"):
    """Particle 2 at +x from particle 1; particle 1 slides along +y at vt."""
    d = r1 + r2 - delta
    return sphere_scene([(1, 0.0, 0.0, 0.0, 2 * r1), (1, d, 0.0, 0.0, 2 * r2)],
                        [f"pair_coeff 1 1 hertz {ESTAR!r} {coeff}"], pair_style=style,
                        after=[f"timestep {dt!r}", "velocity all set 0 0 0",
                               f"set atom 1 vy {vt!r}"])


def forces(lmp):
    return lmp.numpy.extract_atom("f")[:2].copy(), lmp.numpy.extract_atom("torque")[:2].copy()


def hertz(delta, r1=R1, r2=R2):
    return 4.0 / 3.0 * ESTAR * math.sqrt(rstar(r1, r2)) * delta ** 1.5     # eq. (1)


@pytest.mark.parametrize("delta", [1e-7, 1e-6, 1e-5])
@pytest.mark.parametrize("r2", [1e-3, 2e-3, 5e-3])
def test_dmt(delta, r2):
    w = 0.5
    lmp = pair_lmp(f"dmt {w}", r2=r2, delta=delta)
    f, _ = forces(lmp)
    expected = hertz(delta, R1, r2) - 2.0 * math.pi * w * rstar(R1, r2)   # eq. (2)
    assert f[1][0] == pytest.approx(expected, rel=1e-12)
    lmp.close()


@pytest.mark.parametrize("delta", [1e-7, 1e-6, 1e-5])
@pytest.mark.parametrize("r2", [1e-3, 2e-3, 5e-3])
def test_dp3d_jkr(delta, r2):
    w = 1.0
    lmp = pair_lmp(f"jkr {w}", r2=r2, delta=delta)
    f, _ = forces(lmp)
    a = math.sqrt(rstar(R1, r2) * delta)                                    # eq. (3)
    expected = hertz(delta, R1, r2) - 2.0 * math.sqrt(2.0 * math.pi * w * ESTAR) * a ** 1.5
    assert f[1][0] == pytest.approx(expected, rel=1e-12)
    lmp.close()


def test_dp3d_jkr_reference_value():
    """dp3D's JKR (docs/references.md section 2) with w = 1 at R = 1, 2 mm, delta = 10 um
    is 0.511467 N."""
    lmp = pair_lmp("jkr 1.0")
    f, _ = forces(lmp)
    assert f[1][0] == pytest.approx(0.511467, rel=1e-6)
    lmp.close()


def test_no_adhesion_outside_contact():
    lmp = pair_lmp("jkr 1.0", delta=-1e-6)
    assert np.abs(forces(lmp)[0]).max() == 0.0
    lmp.close()


def test_mindlin_stick_then_slip():
    """Eq. (4): T = -8 G* a u_t while below mu N_Hertz, then |T| = mu N_Hertz."""
    mu, delta, vt, dt = 0.3, 10e-6, 1e-3, 1e-8
    lmp = pair_lmp(f"mindlin {GSTAR!r} {mu}", delta=delta, vt=vt, dt=dt)
    a = math.sqrt(rstar(R1, R2) * delta)
    kt = 8.0 * GSTAR * a
    limit = mu * hertz(delta)
    # no time integrator: positions and velocities stay, only the history evolves
    steps = 5
    lmp.command(f"run {steps}")
    f, t = forces(lmp)
    # history holds -kt * (accumulated tangential displacement) of particle 1 along y
    ut = vt * dt * steps           # one increment per step, none in the setup of a run
    assert -f[0][1] == pytest.approx(kt * ut, rel=1e-6)
    assert kt * ut < limit
    # the force acts at the contact plane, R1 - delta/2 from the centre of 1 along +x
    assert t[0][2] == pytest.approx((R1 - delta / 2) * f[0][1], rel=1e-12)
    assert t[1][2] == pytest.approx((R2 - delta / 2) * f[0][1], rel=1e-12)
    nslip = int(limit / (kt * vt * dt)) + 10
    lmp.command(f"run {nslip}")
    f, _ = forces(lmp)
    assert -f[0][1] == pytest.approx(limit, rel=1e-12)
    # sliding cuts delta_t back to mu N / (8 G* a): a reversal of the slip unloads at once
    lmp.command(f"set atom 1 vy {-vt!r}")
    lmp.command("run 5")
    f, _ = forces(lmp)
    assert -f[0][1] == pytest.approx(limit - kt * vt * dt * 5, rel=1e-9)
    lmp.close()


def test_with_the_whole_slip_a_reversed_contact_pushes_on_until_its_slip_has_come_back():
    """pair_style dp3d slip whole (dp3D 3.6's delta_t, measured on a sheared lattice:
    docs/contact_laws.md): sliding keeps the whole slip, so after a reversal |T| stays
    mu N the old way until delta_t is back to mu N/(8 G* a), then unloads along 8 G* a."""
    mu, delta, vt, dt = 0.3, 10e-6, 1e-3, 1e-8
    d = R1 + R2 - delta
    lmp = sphere_scene([(1, 0.0, 0.0, 0.0, 2 * R1), (1, d, 0.0, 0.0, 2 * R2)],
                       [f"pair_coeff 1 1 hertz {ESTAR!r} mindlin {GSTAR!r} {mu}"],
                       pair_style="dp3d slip whole",
                       after=[f"timestep {dt!r}", "velocity all set 0 0 0",
                              f"set atom 1 vy {vt!r}"])
    kt = 8.0 * GSTAR * math.sqrt(rstar(R1, R2) * delta)
    limit = mu * hertz(delta)
    step = vt * dt                                 # the slip of one step
    stick = int(limit / (kt * step))               # steps to reach the limit
    lmp.command(f"run {stick + 60}")               # then 60 or so steps of sliding
    excess = (stick + 60) * step - limit / kt      # the slip beyond the elastic part
    assert -forces(lmp)[0][0][1] == pytest.approx(limit, rel=1e-12)
    lmp.command(f"set atom 1 vy {-vt!r}")
    lmp.command("run 40")                          # back by 40 steps: still beyond it
    assert -forces(lmp)[0][0][1] == pytest.approx(limit, rel=1e-12)
    back = int(excess / step) + 21 - 40            # past the elastic part by m steps
    m = 40 + back - excess / step
    lmp.command(f"run {back}")
    assert -forces(lmp)[0][0][1] == pytest.approx(limit - kt * step * m, rel=1e-6)
    lmp.close()


@pytest.mark.parametrize("law", ["mindlin", "shear"])
def test_the_whole_slip_is_kept_at_most_the_contact_radius(law):
    """dp3D 3.6 keeps |delta_t| <= a (its _histc on the release's cylinder at 0.55: |delta_t|
    / a is 1.000 on a tenth of the contacts, never more; docs/contact_laws.md). A contact
    that slides far beyond a, then reverses, pushes mu N the old way only until delta_t has
    come back from a to mu N / (8 G* a): (a - mu N/(8 G* a)) / step steps, not the whole
    way back."""
    mu, delta, vt, dt = 0.3, 10e-6, 10.0, 1e-8
    lmp = pair_lmp(f"{law} {GSTAR!r} {mu}", delta=delta, vt=vt, dt=dt, style="dp3d slip whole")
    a = math.sqrt(rstar(R1, R2) * delta)
    kt, limit, step = 8.0 * GSTAR * a, mu * hertz(delta), vt * dt
    lmp.command(f"run {int(3 * a / step)}")          # three times a of slip
    assert -forces(lmp)[0][0][1] == pytest.approx(limit, rel=1e-12)
    lmp.command(f"set atom 1 vy {-vt!r}")
    back = (a - limit / kt) / step                   # steps until delta_t is mu N/(8 G* a)
    lmp.command(f"run {int(back) - 5}")
    assert -forces(lmp)[0][0][1] == pytest.approx(limit, rel=1e-12)
    lmp.command("run 25")
    m = int(back) + 20 - back
    assert -forces(lmp)[0][0][1] == pytest.approx(limit - kt * step * m, rel=1e-6)
    lmp.close()


def test_mindlin_force_follows_the_contact_radius():
    """Eq. (4) is secant, T = -8 G* a delta_t with the current a (dp3D 3.6, measured: a
    packing sheared by its box gives T = 8 G* a delta_t to 1e-3, docs/contact_laws.md): a
    stuck contact pressed further, delta_t unchanged, carries T in proportion to a."""
    mu, d1, d2, vt, dt = 5.0, 4e-6, 9e-6, 1e-3, 1e-8
    lmp = pair_lmp(f"mindlin {GSTAR!r} {mu}", delta=d1, vt=vt, dt=dt)
    lmp.command("run 5")
    t1 = -forces(lmp)[0][0][1]
    lmp.command("set atom 1 vy 0.0")
    lmp.command(f"set atom 2 x {R1 + R2 - d2!r}")
    lmp.command("run 1")
    t2 = -forces(lmp)[0][0][1]
    ut = vt * dt * 5
    assert t1 == pytest.approx(8.0 * GSTAR * math.sqrt(rstar(R1, R2) * d1) * ut, rel=1e-6)
    assert t2 / t1 == pytest.approx(math.sqrt(d2 / d1), rel=1e-9)
    lmp.close()


def test_coulomb_always_slides():
    mu, delta = 0.3, 10e-6
    lmp = pair_lmp(f"coulomb {mu}", delta=delta, vt=1e-9, dt=1e-8)
    lmp.command("run 1")
    f, _ = forces(lmp)
    assert -f[0][1] == pytest.approx(mu * hertz(delta), rel=1e-12)   # any slip: full mu N
    lmp.close()


@pytest.mark.parametrize("slip", ["elastic", "whole"])
def test_shear_on_an_elastic_contact_is_hertz_mindlin_turning_and_reversed(slip):
    """shear (guide 6) as dp3D 3.6 does it on elastic contacts (docs/contact_laws.md,
    measured 2026-12-15 and 2026-12-24): its stresses are Hertz_Mindlin's to every printed
    digit, sticking, sliding, and on a sheared lattice whose shear is reversed while it
    slides (T keeps pushing the old way). So its forces are Mindlin's here at every stage,
    with either slip rule: it sticks (T = -8 G* a delta_t), slides (|T| = mu N), and follows
    delta_t when the slip turns from y to z and then reverses."""
    mu, delta, vt, dt = 0.2, 10e-6, 1e-3, 1e-8
    kt = 8.0 * GSTAR * math.sqrt(rstar(R1, R2) * delta)
    limit = mu * hertz(delta)
    sticking = int(limit / (kt * vt * dt))
    stages = [("run 5", None), (f"run {sticking + 10}", None),
              ("run 1", (0.0, vt)), ("run 3", (0.0, -vt)), (f"run {2 * sticking}", (0.0, -vt))]
    seen = {}
    for law in ("shear", "mindlin"):
        lmp = pair_lmp(f"{law} {GSTAR!r} {mu}", delta=delta, vt=vt, dt=dt,
                       style=f"dp3d slip {slip}")
        seen[law] = []
        for command, turn in stages:
            if turn is not None:
                lmp.command(f"set atom 1 vy {turn[0]!r} vz {turn[1]!r}")
            lmp.command(command)
            seen[law].append(list(forces(lmp)[0][0]))
        lmp.close()
    assert -seen["shear"][0][1] == pytest.approx(kt * vt * dt * 5, rel=1e-6)    # sticks
    assert -seen["shear"][1][1] == pytest.approx(limit, rel=1e-12)              # slides
    for a, b in zip(seen["shear"], seen["mindlin"], strict=True):
        assert a == b


def test_shear_on_a_plastic_contact_turns_t_against_the_new_slip_velocity():
    """On a plastic contact dp3D 3.6's shear differs from its Hertz_Mindlin once sliding:
    the sheared lattice reversed while it slides (plastic contacts, sigma_y = 1e8 Pa) turns
    T at once with shear, not with Hertz_Mindlin (2026-12-24). Here both laws give the same
    forces while the contact sticks and slides; when the slip turns from y to z, shear's
    |T| = mu N opposes the new slip at once, Mindlin's still points along delta_t (y)."""
    mu, delta, vt, dt = 0.2, 10e-6, 1e-3, 1e-8
    seen = {}
    for law in ("shear", "mindlin"):
        lmp = pair_lmp(f"plastic 1e5 0.0 {law} {GSTAR!r} {mu}", delta=delta, vt=vt, dt=dt)
        seen[law] = []
        for command in ("run 5", "run 20000"):
            lmp.command(command)
            seen[law].append(list(forces(lmp)[0][0]))
        lmp.command(f"set atom 1 vy 0.0 vz {vt!r}")
        lmp.command("run 1")
        seen[law].append(list(forces(lmp)[0][0]))
        lmp.close()
    for k in (0, 1):
        assert seen["shear"][k] == seen["mindlin"][k]
    sliding = -seen["shear"][1][1]
    assert 0.0 < sliding < 0.5 * hertz(delta) * mu         # mu times the plastic force
    shear, mindlin = seen["shear"][2], seen["mindlin"][2]
    assert -shear[2] == pytest.approx(sliding, rel=1e-6) and shear[1] == 0.0
    assert -mindlin[1] > 10 * abs(mindlin[2])


def _packing(tmp_path):
    """A jammed packing of the bundled example, with random velocities and spins."""
    from pathlib import Path

    from dp3d_lmp.case_io import translate_case

    tr = translate_case(Path(__file__).resolve().parents[1] / "examples" / "elastic_compaction")
    folder = tr.write(tmp_path / "tr")
    lmp = lammps.lammps(cmdargs=["-screen", "none", "-log", "none", "-var", "dp3d_dir",
                                 str(folder)])
    lmp.command(f"include {folder}/case.lmp")
    lmp.command("run 5000000")   # fix dp3d/halt of case.lmp ends it at density 0.67
    lmp.command(f"write_data {tmp_path}/packed.data")
    lmp.close()
    return tmp_path / "packed.data", tr.numerics.timestep


def test_mindlin_equals_native_granular():
    """Our Hertz-Mindlin equals native hertz/material + tangential mindlin (zero damping),
    whose history is the tangential displacement too, cut back when sliding, on two spheres
    pressed together while sliding past each other (the normal turns, a grows): sticking
    (mu = 10) and sliding (mu = 0.05)."""
    from scenes import sphere_scene

    e, nu, r = 2.0e11, 0.3, 1.0e-3
    es = effective_modulus(e, nu, e, nu)
    gs = e / (4.0 * (2.0 - nu) * (1.0 + nu))

    def run(style, coeff, steps):
        lmp = sphere_scene([(1, 0.0, 0.0, 0.0, 2 * r), (1, 2 * r - 1e-6, 0.0, 0.0, 2 * r)],
                           [f"pair_coeff * * {coeff}"], pair_style=style,
                           after=["timestep 1e-7", "velocity all set 0 0 0",
                                  "set atom 1 vy 1e-3", "set atom 2 vx -1e-3",
                                  "set atom 2 vz 5e-4", "fix i all nve/sphere"])
        lmp.command(f"run {steps}")
        out = forces(lmp)
        lmp.close()
        return out

    for steps, mu in ((10, 10.0), (2000, 10.0), (2000, 0.05)):
        ours = run("dp3d", f"hertz {es!r} mindlin {gs!r} {mu}", steps)
        native = run("granular", f"hertz/material {e!r} 0.0 {nu!r} tangential mindlin NULL "
                                 f"0.0 {mu} damping velocity", steps)
        for a, b in zip(ours, native, strict=True):
            scale = np.abs(b).max()
            assert scale > 0
            assert np.abs(a - b).max() <= 1e-9 * scale, steps
        assert np.abs(ours[0][0][1]) > 1e-3 * np.abs(ours[0][0][0])     # a real T


@pytest.mark.parametrize("delta", [1e-7, 1e-5])
def test_linear_elasticity(delta):
    """linear_elasticity: N = k_n delta with dp3d-lmp's k_n = 0.2 E* R* (laws/linear.h)."""
    lmp = pair_lmp("linear", delta=delta)
    f, _ = forces(lmp)
    assert f[1][0] == pytest.approx(0.2 * ESTAR * rstar(R1, R2) * delta, rel=1e-12)
    lmp.close()


SCENE_SCRIPT = """
import sys
from mpi4py import MPI
import lammps
import numpy as np

data, dt, pair_style, pair_coeff, out = sys.argv[1:6]
lmp = lammps.lammps(comm=MPI.COMM_WORLD, cmdargs=["-screen", "none", "-log", "none"])
for c in ("units si", "atom_style sphere", "atom_modify map array", "boundary p p p",
          "newton on", "comm_modify vel yes", f"read_data {data}", "neighbor 2e-7 bin",
          "neigh_modify delay 0 every 1 check yes", f"pair_style {pair_style}",
          f"pair_coeff {pair_coeff}", f"timestep {dt}",
          # velocities from the positions (the same on any rank count; random() is not)
          "variable rv atom 3e-6*sin(4.1e4*x+2.3e4*y+1.7e4*z)",
          "variable rw atom 3e-2*cos(1.9e4*x+3.7e4*y+2.9e4*z)",
          "set group all vx v_rv vy v_rv vz v_rv omega v_rw v_rw v_rw",
          "fix i all nve/sphere", "run 400"):
    lmp.command(c)
f = np.array(lmp.gather_atoms("f", 1, 3)).reshape(-1, 3)
t = np.array(lmp.gather_atoms("torque", 1, 3)).reshape(-1, 3)
if MPI.COMM_WORLD.Get_rank() == 0:
    np.save(out, np.concatenate([f, t]))
"""


@pytest.mark.scene
def test_history_survives_rebuilds_wrapping_and_migration(tmp_path):
    """On 2 ranks with a small skin (many neighbour rebuilds, particles crossing periodic
    and sub-domain boundaries) the Mindlin history follows its contacts: the forces and
    torques after 300 steps are those of one rank to 1e-10."""
    import subprocess
    import sys
    from pathlib import Path

    mpirun = Path(sys.executable).parent / "mpirun"
    if not mpirun.exists():
        pytest.skip("the mpich wheel's mpirun is missing")
    data, dt = _packing(tmp_path)
    script = tmp_path / "scene.py"
    script.write_text(SCENE_SCRIPT)
    e, nu, mu = 2.0e11, 0.3, 0.5
    es = effective_modulus(e, nu, e, nu)
    gs = e / (4.0 * (2.0 - nu) * (1.0 + nu))
    coeff = f"* * hertz {es!r} mindlin {gs!r} {mu}"
    res = {}
    for ranks in (1, 2):
        out = tmp_path / f"np{ranks}.npy"
        p = subprocess.run([str(mpirun), "-np", str(ranks), sys.executable, str(script),
                            str(data), repr(dt), "dp3d", coeff, str(out)], capture_output=True,
                           text=True, timeout=600)
        assert p.returncode == 0, p.stdout + p.stderr
        res[ranks] = np.load(out)
    scale = np.abs(res[1]).max()
    assert scale > 0
    assert np.abs(res[2] - res[1]).max() <= 1e-10 * scale


def _cluster(pair_style: str, coeff: str, log, before_pair=()) -> lammps.lammps:
    """27 spheres of three radii on a jittered lattice, overlapping, moving and spinning."""
    rng = np.random.default_rng(7)
    spheres = []
    for k in range(27):
        ix, iy, iz = k % 3, (k // 3) % 3, k // 9
        d = 2 * R1 * (1.0 + 0.01 * (k % 3))
        spheres.append((1, *(2 * R1 * np.array([ix, iy, iz]) + 5e-6 * rng.standard_normal(3)),
                        d))
    spin = [f"set atom {k} omega {' '.join(repr(float(w)) for w in 20 * rng.standard_normal(3))}"
            for k in range(1, 28)]
    return sphere_scene(spheres, [f"pair_coeff 1 1 hertz {ESTAR!r} {coeff}"],
                        pair_style=pair_style, before_pair=before_pair,
                        after=[f"log {log}", "set group all density 7800",
                               "velocity all create 1e16 3 loop geom", *spin,
                               "fix move all nve/sphere", "timestep 1e-8"])


@pytest.mark.parametrize("coeff", ["", f"mindlin {GSTAR!r} 0.3",
                                   f"plastic 1e7 0.2 mindlin {GSTAR!r} 0.3"])
def test_the_hot_paths_kernels_equal_the_generic_kernel_bit_for_bit(coeff, tmp_path):
    """The kernels compiled for frictionless Hertz, Hertz-Mindlin and plastic + Mindlin
    (docs/performance.md) give the forces, torques and positions of the generic kernel, which
    takes the normal law at run time, to the last bit: 27 overlapping spheres, 200 steps."""
    out = []
    for kernel in ("specialised", "generic"):
        log = tmp_path / f"log.{kernel}"
        lmp = _cluster(f"dp3d kernel {kernel}", coeff, log)
        lmp.command("run 200")
        out.append([lmp.numpy.extract_atom(name)[:27].copy() for name in ("x", "f", "torque")])
        lmp.close()
        said = "a specialised" if kernel == "specialised" else "the generic"
        assert f"pair dp3d: {said} kernel" in log.read_text()
    (x1, f1, t1), (x2, f2, t2) = out
    assert np.abs(f1).max() > 0.0
    assert np.array_equal(x1, x2) and np.array_equal(f1, f2) and np.array_equal(t1, t2)


def test_the_large_dens_kernel_with_dp3ds_damping_equals_the_generic_kernel_bit_for_bit(
        tmp_path):
    """large_dens with Mindlin friction under dp3D's viscous damping (the release's large_dens
    case run with --dp3d-dynamics, docs/performance.md) has a kernel of its own: it gives the
    generic kernel's forces, torques and positions to the last bit, and its contacts load,
    unload and carry friction (27 overlapping spheres, 200 steps)."""
    dens = tmp_path / "cluster_voronoi_dens"
    dens.write_text("# test\n" + "".join(f"{k} 0.5\n" for k in range(1, 28)))
    cells = ["comm_modify cutoff 0.008",
             "compute voro all dp3d/radical_cell cutoff 0.007",
             f"fix local all dp3d/local_density voro every 1 density0_file {dens}"]
    # sigma* 1e8 Pa, M 0, eqs. (17)-(18)'s published alpha1 ... alpha2, d1 1, no bond strength
    coeff = (f"large_dens 1e8 0 0.97 1.75 11 8 15 1 0 2 1 mindlin {GSTAR!r} 0.3")
    out, counts = [], []
    for kernel in ("specialised", "generic"):
        log = tmp_path / f"log.{kernel}"
        lmp = _cluster(f"dp3d kernel {kernel} viscous_damping 5e-11", coeff, log, cells)
        phases = [ref("c_st", STATE_VECTOR, name) for name in
                  ("contacts", "plastic_loading", "plastic_unloading", "sliding")]
        lmp.command("compute st all dp3d/state")
        lmp.command(f"thermo_style custom step {' '.join(phases)}")
        for k, c in enumerate(phases):
            lmp.command(f"variable phase{k} equal {c}")
        lmp.command("run 200")
        counts.append([lmp.extract_variable(f"phase{k}") for k in range(len(phases))])
        out.append([lmp.numpy.extract_atom(name)[:27].copy() for name in ("x", "f", "torque")])
        lmp.close()
        said = "a specialised" if kernel == "specialised" else "the generic"
        assert f"pair dp3d: {said} kernel" in log.read_text()
    contacts, loading, unloading, sliding = counts[0]
    assert counts[0] == counts[1] and loading > 0 and unloading > 0 and sliding > 0
    assert contacts == loading + unloading
    (x1, f1, t1), (x2, f2, t2) = out
    assert np.abs(f1).max() > 0.0 and np.abs(t1).max() > 0.0
    assert np.array_equal(x1, x2) and np.array_equal(f1, f2) and np.array_equal(t1, t2)
