"""Pair dp3d against guide eq. (1) on two particles; the virial against eq. (71)."""

import math

import pytest

from dp3d_lmp.translators.numerics import effective_modulus

from scenes import sphere_scene

E, NU, R1, R2, DELTA = 1.0e9, 0.3, 1.0e-3, 2.0e-3, 10.0e-6


def hertz_reference(estar, r1, r2, delta):
    """Guide eq. (1): N = 4/3 E* R*^1/2 delta^3/2."""
    rstar = r1 * r2 / (r1 + r2)
    return 4.0 / 3.0 * estar * math.sqrt(rstar) * delta ** 1.5


def two_particles(r1, r2, delta, estar, newton="on"):
    d = r1 + r2 - delta
    lmp = sphere_scene([(1, 0.0, 0.0, 0.0, 2 * r1), (1, d, 0.0, 0.0, 2 * r2)],
                       [f"pair_coeff 1 1 hertz {estar!r}"], newton=newton,
                       after=["compute p all pressure NULL virial",
                              "thermo_style custom step c_p[1] vol"])
    f = lmp.numpy.extract_atom("f")[:2].copy()
    thermo = lmp.last_thermo()
    pxx, vol = thermo["c_p[1]"], thermo["Volume"]
    lmp.close()
    return f, pxx * vol, d


@pytest.mark.parametrize("newton", ["on", "off"])
def test_hertz_force_matches_eq1(newton):
    estar = effective_modulus(E, NU, E, NU)
    f, _, _ = two_particles(R1, R2, DELTA, estar, newton)
    expected = hertz_reference(estar, R1, R2, DELTA)
    # Hertz's force (docs/references.md section 5) for these numbers, computed once
    assert expected == pytest.approx(0.598166, rel=1e-6)
    assert -f[0][0] == pytest.approx(expected, rel=1e-12)   # repulsive: particle 1 pushed -x
    assert f[1][0] == pytest.approx(expected, rel=1e-12)
    assert abs(f[0][1]) + abs(f[0][2]) < 1e-15


@pytest.mark.parametrize("delta", [1e-8, 1e-6, 1e-4])
def test_hertz_scaling(delta):
    estar = 1.0e11
    f, _, _ = two_particles(R1, R1, delta, estar)
    assert f[1][0] == pytest.approx(hertz_reference(estar, R1, R1, delta), rel=1e-12)


def test_virial_is_love_stress_eq63():
    """LAMMPS P_xx V = (R1 + R2 - delta) N for a repulsive contact along x; dp3D's
    sigma_xx (tension positive) is its negative (docs/units.md)."""
    estar = effective_modulus(E, NU, E, NU)
    _, pxx_v, d = two_particles(R1, R2, DELTA, estar)
    assert pxx_v == pytest.approx(d * hertz_reference(estar, R1, R2, DELTA), rel=1e-12)


def test_no_force_without_overlap():
    f, _, _ = two_particles(R1, R2, -1e-6, 1e11)
    assert abs(f).max() == 0.0


def test_effective_modulus_two_materials():
    # 1/E* = (1-nu1^2)/E1 + (1-nu2^2)/E2 (eq. 1)
    assert effective_modulus(2e11, 0.3, 1e11, 0.2) == pytest.approx(
        1.0 / (0.91 / 2e11 + 0.96 / 1e11), rel=1e-15)
