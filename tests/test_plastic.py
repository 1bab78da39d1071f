"""Storakers plastic loading (guide eqs. 5-9) and Mesarovic-Johnson unloading (eq. 10),
on two particles, against references written here from docs/references.md (sections 1-2)."""

import math

from mpi4py import MPI  # noqa: F401

import pytest

from scenes import sphere_scene

E, NU, SIGY = 1.2e11, 0.34, 4.0e8
ESTAR = 1.0 / (2 * (1 - NU * NU) / E)
R1 = R2 = 1.0e-4
RSTAR = R1 * R2 / (R1 + R2)
SIGMA_STAR = 1.0 / (1.0 / SIGY + 1.0 / SIGY)       # eq. (6) as printed


def c2(m):
    return 1.43 * math.exp(-0.97 * m)              # docs/references.md section 1


def n_plast(delta, m=0.0, prefactor="printed"):
    two = 2 ** (1 - m / 2) if prefactor == "storakers" else 2 ** (1 - m)
    return (two * 3 ** (1 - m) * math.pi * SIGMA_STAR * c2(m) ** (1 + m / 2)
            * RSTAR ** (1 - m / 2) * delta ** (1 + m / 2))


def n_hertz(delta):
    return 4.0 / 3.0 * ESTAR * math.sqrt(RSTAR * delta) * delta


def delta_yield():
    """Perfectly plastic switch, eq. (9): (81 pi^2 / 4) c^4 sigma*^2 R* / E*^2
    (docs/references.md section 1)."""
    return 81 * math.pi ** 2 / 4 * c2(0.0) ** 2 * SIGMA_STAR ** 2 * RSTAR / ESTAR ** 2


def mj(delta, delta_max, m=0.0):
    """Eq. (10) without adhesion, x from the overlap (docs/references.md section 2)."""
    nmax = n_plast(delta_max, m)
    a0 = math.sqrt(2 * c2(m) * RSTAR * delta_max)
    p0 = nmax / (math.pi * a0 * a0)
    s = ESTAR * (delta_max - delta) / (2 * p0 * a0)
    if s >= 1:
        return 0.0
    x = math.sqrt(1 - s * s)
    return 2 * p0 * a0 * a0 * (math.asin(x) - x * math.sqrt(1 - x * x))


class Pair:
    def __init__(self, m=0.0, style="", friction=""):
        self.lmp = sphere_scene(
            [(1, 0.0, 0.0, 0.0, 2 * R1), (1, 2 * R1, 0.0, 0.0, 2 * R1)],
            [f"pair_coeff 1 1 hertz {ESTAR!r} plastic {SIGMA_STAR!r} {m!r} {friction}"],
            pair_style=f"dp3d {style}", after=["timestep 1e-9"])

    def force_at(self, delta):
        self.lmp.command(f"set atom 2 x {float(R1 + R2 - delta):.17g}")
        self.lmp.command("run 1")
        return self.lmp.numpy.extract_atom("f")[1][0]

    def close(self):
        self.lmp.close()


def test_elastic_then_plastic_loading():
    dy = delta_yield()
    assert n_plast(dy) == pytest.approx(n_hertz(dy), rel=1e-12)   # the switch of eq. (9)
    p = Pair()
    assert p.force_at(0.5 * dy) == pytest.approx(n_hertz(0.5 * dy), rel=1e-12)
    assert p.force_at(2.0 * dy) == pytest.approx(n_plast(2.0 * dy), rel=1e-12)
    # eq. (7): 6 pi sigma* c^2 R* delta; mean pressure N / (pi a^2) = 3 sigma*
    # (docs/references.md section 1)
    d = 3.0 * dy
    f = p.force_at(d)
    assert f == pytest.approx(6 * math.pi * SIGMA_STAR * c2(0) * RSTAR * d, rel=1e-12)
    assert f / (math.pi * 2 * c2(0) * RSTAR * d) == pytest.approx(3 * SIGMA_STAR, rel=1e-12)
    p.close()


def test_unloading_reloading_and_opening():
    dmax = 5.0 * delta_yield()
    p = Pair()
    p.force_at(0.5 * dmax)
    nmax = p.force_at(dmax)
    assert nmax == pytest.approx(n_plast(dmax), rel=1e-12)
    a0 = math.sqrt(2 * c2(0) * RSTAR * dmax)
    recovery = 2 * (nmax / (math.pi * a0 * a0)) * a0 / ESTAR   # elastic recovery 2 p0 a0/E*
    for frac in (0.1, 0.5, 0.9):
        d = dmax - frac * recovery
        assert p.force_at(d) == pytest.approx(mj(d, dmax), rel=1e-10)
    assert p.force_at(dmax - 1.01 * recovery) == 0.0                # open, no adhesion
    d = dmax - 0.3 * recovery                                       # reloading is elastic:
    assert p.force_at(d) == pytest.approx(mj(d, dmax), rel=1e-10)   # the same curve
    assert p.force_at(dmax) == pytest.approx(nmax, rel=1e-12)
    assert p.force_at(1.2 * dmax) == pytest.approx(n_plast(1.2 * dmax), rel=1e-12)
    p.close()


def test_an_elastic_contact_unloads_along_hertz():
    dy = delta_yield()
    p = Pair()
    p.force_at(0.8 * dy)
    assert p.force_at(0.4 * dy) == pytest.approx(n_hertz(0.4 * dy), rel=1e-12)
    p.close()


def test_hardening_and_prefactor_options():
    m, d = 0.5, 2e-7
    p = Pair(m, "no_elasticity yes")
    assert p.force_at(d) == pytest.approx(n_plast(d, m), rel=1e-12)
    p.close()
    p = Pair(m, "no_elasticity yes prefactor storakers")
    assert p.force_at(d) == pytest.approx(n_plast(d, m, "storakers"), rel=1e-12)
    assert n_plast(d, m, "storakers") / n_plast(d, m) == pytest.approx(2 ** 0.25, rel=1e-12)
    p.close()


def test_very_large_sigy_is_elastic():
    """The guide's exercise: sigy ~ 1e33 makes the material elastic."""
    lmp = Pair().lmp
    lmp.command(f"pair_coeff 1 1 hertz {ESTAR!r} plastic 0.2e33 0.0")
    lmp.command(f"set atom 2 x {R1 + R2 - 1e-6!r}")
    lmp.command("run 1")
    assert lmp.numpy.extract_atom("f")[1][0] == pytest.approx(n_hertz(1e-6), rel=1e-12)
    lmp.close()


def adhesive(w, a):
    return 2 * math.sqrt(2 * math.pi * w * ESTAR) * a ** 1.5       # eq. (10), second term


def snap_case():
    """A plastified contact at 5 delta_y whose (a/a0)_snap is 0.5 (eqs. 11-12)."""
    dmax = 5.0 * delta_yield()
    a0 = math.sqrt(2 * c2(0) * RSTAR * dmax)
    x_snap = 0.5
    chi = x_snap ** 3 * 4 / (9 * (math.pi - 2))
    w = chi * 9 * SIGMA_STAR ** 2 * a0 * (2 * math.pi - 4) / (math.pi * ESTAR)
    recovery = 2 * (n_plast(dmax) / (math.pi * a0 * a0)) * a0 / ESTAR   # 2 p0 a0 / E*
    return dmax, a0, w, recovery


def test_adhesive_unloading_and_snap_off():
    """dp3D 3.6 (docs/contact_laws.md, measured): plastic loading carries no adhesion; eq.
    (10) unloading carries -2 sqrt(2 pi w E*) (x a0)^3/2 until a/a0 falls below (a/a0)_snap of
    eqs. (11)-(12); then N = 0 for good, though the spheres still overlap."""
    dmax, a0, w, recovery = snap_case()
    p = Pair()
    p.lmp.command(f"pair_coeff 1 1 hertz {ESTAR!r} jkr {w!r} plastic {SIGMA_STAR!r} 0.0")
    assert p.force_at(dmax) == pytest.approx(n_plast(dmax), rel=1e-12)   # loading
    for x in (0.9, 0.6):                                   # above the snap radius
        d = dmax - recovery * math.sqrt(1 - x * x)
        assert p.force_at(d) == pytest.approx(mj(d, dmax) - adhesive(w, x * a0), rel=1e-9)
    d = dmax - recovery * math.sqrt(1 - 0.4 ** 2)          # below: snapped, the contact gone
    assert mj(d, dmax) > 0.0
    assert p.force_at(d) == 0.0
    d = dmax - recovery * math.sqrt(1 - 0.9 ** 2)          # and for good
    assert p.force_at(d) == 0.0
    p.close()


def test_jkr_force_jumps_up_at_the_plastic_switch():
    """dp3D 3.6 (docs/contact_laws.md, measured with w = 10 J/m2): elastic loading is
    Hertz - 2 sqrt(2 pi w E*) a^3/2 with a^2 = R* delta; plastic loading carries no adhesion,
    so at the switch of eq. (9) (N_plast = N_Hertz) the force jumps up by the adhesive term.
    The guide's sentence that eq. (9) keeps the force continuous is not what dp3D does."""
    dy, w = delta_yield(), 0.1
    p = Pair()
    p.lmp.command(f"pair_coeff 1 1 hertz {ESTAR!r} jkr {w!r} plastic {SIGMA_STAR!r} 0.0")
    below, above = (1 - 1e-5) * dy, (1 + 1e-5) * dy
    f_below, f_above = p.force_at(below), p.force_at(above)
    assert f_below == pytest.approx(n_hertz(below) - adhesive(w, math.sqrt(RSTAR * below)),
                                    rel=1e-9)
    assert f_above == pytest.approx(n_plast(above), rel=1e-12)
    jump = adhesive(w, math.sqrt(RSTAR * dy))
    assert f_above - f_below == pytest.approx(jump, rel=1e-3)   # the 2e-5 step in delta
    assert jump > 0.04 * f_above                               # 4 % of N here
    p.close()


@pytest.mark.parametrize("flag", [1, 2])
def test_snapped_flag_survives_a_histc_restart(tmp_path, flag):
    """A _histc row's plastic flag 2 (snapped off) restarts snapped: N = 0, no adhesion back;
    flag 1 restarts adhesive (eq. 10). Through the _histc reader and the pair's file."""
    from dp3d_lmp.translators.histc import header, read_histc, si_history_text

    dmax, a0, w, recovery = snap_case()
    d = dmax - recovery * math.sqrt(1 - 0.9 ** 2)
    mm = 1e3
    histc = tmp_path / "p_histc"
    histc.write_text(header("mm") + "\n" + f"{1:8d} {2:8d} " + " ".join(
        f"{v:20.12e}" for v in (d * mm, 0.0, 0.0, 0.0, 0.0, 0.0, dmax * mm)) + f" {flag:20d}\n")
    rows = read_histc(histc, 2, 0, "mm")
    assert rows[0].plastic == flag
    si = tmp_path / "history.si"
    si.write_text(si_history_text(rows, 1e-3, False))
    lmp = sphere_scene([(1, 0.0, 0.0, 0.0, 2 * R1), (1, 2 * R1 - d, 0.0, 0.0, 2 * R1)],
                       [f"pair_coeff 1 1 hertz {ESTAR!r} jkr {w!r} plastic {SIGMA_STAR!r} 0.0"],
                       pair_style=f"dp3d history_file {si}", after=["timestep 1e-9"])
    f = lmp.numpy.extract_atom("f")[1][0]
    expected = 0.0 if flag == 2 else mj(d, dmax) - adhesive(w, 0.9 * a0)
    assert f == pytest.approx(expected, rel=1e-6, abs=1e-12)
    lmp.close()


def test_histc_plastic_flag_outside_0_1_2_is_refused(tmp_path):
    from dp3d_lmp.translators.errors import Dp3dInputError
    from dp3d_lmp.translators.histc import header, read_histc

    histc = tmp_path / "p_histc"
    histc.write_text(header("mm") + "\n" + f"{1:8d} {2:8d} " + " ".join(
        f"{v:20.12e}" for v in (1e-3, 0.0, 0.0, 0.0, 0.0, 0.0, 1e-3)) + f" {3:20d}\n")
    with pytest.raises(Dp3dInputError, match="plastic flag 0, 1 or 2"):
        read_histc(histc, 2, 0, "mm")


def test_too_much_adhesion_stops_the_run():
    """(a/a0)_snap > 1: dp3D stops, 'not possible to treat this problem' (guide 2.5)."""
    dmax = 5.0 * delta_yield()
    p = Pair()
    p.lmp.command(f"pair_coeff 1 1 hertz {ESTAR!r} jkr 1.0e4 plastic {SIGMA_STAR!r} 0.0")
    p.force_at(dmax)
    with pytest.raises(Exception, match=r"\(a/a0\)_snap = .* > 1"):
        p.force_at(0.99 * dmax)


@pytest.mark.parametrize("rot_elast_only", [False, True])
def test_rot_elast_only_frees_plastic_contacts_of_rotations(rot_elast_only):
    """rot_elast_only (guide 6): plastic contacts neither drive nor see rotations; elastic
    contacts keep theirs. Sliding contact, Coulomb friction mu N_plast (eq. 4)."""
    mu = 0.3
    p = Pair(0.0, "rot_elast_only yes" if rot_elast_only else "", f"coulomb {mu!r}")
    lmp = p.lmp
    lmp.command("velocity all set 0 0 0")
    lmp.command("set atom 2 vy 1e-3")
    lmp.command("set atom 2 omega 0 0 0")
    torques = {}
    for name, delta in (("elastic", 0.5 * delta_yield()), ("plastic", 3.0 * delta_yield())):
        lmp.command("set atom * x 0")          # fresh contact for each case
        lmp.command("run 1")
        lmp.command(f"set atom 2 x {float(R1 + R2 - delta):.17g}")
        lmp.command("run 1")
        f = lmp.numpy.extract_atom("f")[1]
        t = lmp.numpy.extract_atom("torque")[1]
        n = n_hertz(delta) if name == "elastic" else n_plast(delta)
        assert f[1] == pytest.approx(-mu * n, rel=1e-10)      # slides: |T| = mu N, opposed
        torques[name] = t[2]
    # the elastic contact always drives a rotation: lever (R - delta/2) times T
    assert torques["elastic"] != 0.0
    if rot_elast_only:
        assert torques["plastic"] == 0.0
    else:
        d = 3.0 * delta_yield()
        assert abs(torques["plastic"]) == pytest.approx((R2 - d / 2) * mu * n_plast(d),
                                                        rel=1e-10)
    p.close()


def test_hardening_contact_through_load_unload_reload():
    """M = 0.5 (the issue's hardening case), no_elasticity: loading along eq. (6), elastic
    unloading along eq. (10) with a0 from eq. (8) at delta_max, reloading on the same curve
    and plastic loading again beyond delta_max."""
    m, dmax = 0.5, 4e-7
    p = Pair(m, "no_elasticity yes")
    try:
        assert p.force_at(0.5 * dmax) == pytest.approx(n_plast(0.5 * dmax, m), rel=1e-12)
        nmax = p.force_at(dmax)
        assert nmax == pytest.approx(n_plast(dmax, m), rel=1e-12)
        a0 = math.sqrt(2 * c2(m) * RSTAR * dmax)
        recovery = 2 * (nmax / (math.pi * a0 * a0)) * a0 / ESTAR
        for frac in (0.2, 0.6, 0.95):
            d = dmax - frac * recovery
            assert p.force_at(d) == pytest.approx(mj(d, dmax, m), rel=1e-10)
        d = dmax - 0.4 * recovery
        assert p.force_at(d) == pytest.approx(mj(d, dmax, m), rel=1e-10)     # reloading
        assert p.force_at(1.5 * dmax) == pytest.approx(n_plast(1.5 * dmax, m), rel=1e-12)
    finally:
        p.close()


def test_dmt_with_plasticity_as_dp3d_loads():
    """DMT with plasticity (dp3D 3.6 runs it; measured 2026-12-15 on the chain of four
    spheres of benchmarks/compare_dp3d_chain.py, w = 10 J/m2, docs/contact_laws.md): elastic
    loading is Hertz - 2 pi w R* (eq. 2) up to the switch of eq. (9), N_plast = N_Hertz;
    plastic loading carries no adhesion, as with JKR. Unloading (not measurable in dp3D,
    whose own restart of such a contact does not start from its force): eq. (10) minus the
    same 2 pi w R* while the contact surface lasts; once eq. (10) has opened it, N = 0 for
    good, as after a JKR snap-off."""
    dy, w = delta_yield(), 0.1
    dmt = 2 * math.pi * w * RSTAR
    p = Pair()
    p.lmp.command(f"pair_coeff 1 1 hertz {ESTAR!r} plastic {SIGMA_STAR!r} 0.0 dmt {w!r}")
    below, above = (1 - 1e-5) * dy, (1 + 1e-5) * dy
    assert p.force_at(0.5 * dy) == pytest.approx(n_hertz(0.5 * dy) - dmt, rel=1e-9)
    assert p.force_at(below) == pytest.approx(n_hertz(below) - dmt, rel=1e-9)
    dmax = 20 * dy
    assert p.force_at(above) == pytest.approx(n_plast(above), rel=1e-12)
    assert p.force_at(dmax) == pytest.approx(n_plast(dmax), rel=1e-12)
    a0 = math.sqrt(2 * c2(0.0) * RSTAR * dmax)
    recovery = 2 * (n_plast(dmax) / (math.pi * a0 * a0)) * a0 / ESTAR   # 2 p0 a0 / E*
    for x in (0.9, 0.3):
        d = dmax - recovery * math.sqrt(1 - x * x)
        assert p.force_at(d) == pytest.approx(mj(d, dmax) - dmt, rel=1e-9)
    assert p.force_at(dmax - 1.01 * recovery) == 0.0        # opened: the contact is gone
    assert p.force_at(dmax - 0.5 * recovery) == 0.0         # for good
    p.close()
    # a contact that never yielded unloads along Hertz - 2 pi w R*
    q = Pair()
    q.lmp.command(f"pair_coeff 1 1 hertz {ESTAR!r} dmt {w!r} plastic {SIGMA_STAR!r} 0.0")
    q.force_at(0.8 * dy)
    assert q.force_at(0.4 * dy) == pytest.approx(n_hertz(0.4 * dy) - dmt, rel=1e-9)
    q.close()
