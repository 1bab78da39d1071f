"""Objects of the coordinate file (guide 4.3-4.4): a particle against a plane through the
particle laws of pair dp3d, with R* = R (the plane's radius is infinite), and the exact
motion of a plane."""

import math

from mpi4py import MPI  # noqa: F401

import lammps
import pytest

from dp3d_lmp.translators.numerics import effective_modulus

R = 1.0e-4
E1, NU1, E0, NU0 = 1.2e11, 0.34, 2.1e11, 0.3       # particle (type 2) and plane (type 1)
ESTAR = effective_modulus(E1, NU1, E0, NU0)


def sphere_and_plane(law: str = "", plane_r: float = 0.0, extra: str = ""):
    lmp = lammps.lammps(cmdargs=["-screen", "none", "-log", "none"])
    for c in ("units si", "atom_style sphere", "atom_modify map array", "newton on",
              "boundary f f f", "comm_modify vel yes",
              "region b block -0.01 0.01 -0.01 0.01 -0.01 0.01", "create_box 2 b",
              f"create_atoms 2 single 0 0 {-3 * R!r}", f"set atom 1 diameter {2 * R!r}",
              "pair_style dp3d", f"pair_coeff * * hertz {ESTAR!r}{law}",
              # z = plane_r, normal +z: the particle lies below it
              f"fix wall all dp3d/plane 0 0 1 {plane_r!r} 1{extra}",
              "timestep 1e-9", "run 0"):
        lmp.command(c)
    return lmp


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
