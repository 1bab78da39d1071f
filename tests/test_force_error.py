"""compute dp3d/force_error, dp3D 3.6's tstress C28ferror (docs/outputs.md, measured with
dp3D_seq: 1.0 on two spheres pushing apart, 0.4 with three more at rest, 0.9583 on a chain of
three): the mean over the particles of |the net force of a particle's contacts| over |the
largest of them|, 0 for a particle without contacts."""

import pytest

from scenes import sphere_scene

R, ESTAR = 1.0e-4, 6.6e10


def _force_error(spheres, newton="on"):
    lmp = sphere_scene(spheres, [f"pair_coeff * * hertz {ESTAR!r}"],
                       pair_style="dp3d particle_stress yes", newton=newton,
                       after=["compute fe all dp3d/force_error", "thermo_style custom step c_fe",
                              "timestep 1e-9"])
    value = lmp.extract_compute("fe", 0, 0)
    lmp.close()
    return value


@pytest.mark.parametrize("newton", ["on", "off"])
def test_a_chain_of_three_and_a_free_sphere(newton):
    """A-B overlapping by 2e-3 R, B-C by 5e-4 R: Hertz's forces are as (2e-3/5e-4)^1.5 = 8,
    so B's net force is 7/8 of its largest; A and C have one contact each (1), a fourth sphere
    none (0): (1 + 7/8 + 1 + 0) / 4; without it, dp3D's 0.9583 = (1 + 7/8 + 1) / 3."""
    d = 2.0 * R
    chain = [(1, -(d - 2e-3 * R), 0.0, 0.0, d), (1, 0.0, 0.0, 0.0, d),
             (1, d - 5e-4 * R, 0.0, 0.0, d)]
    assert _force_error(chain, newton) == pytest.approx((1 + 7 / 8 + 1) / 3, rel=1e-12)
    free = [*chain, (1, 0.0, 5 * d, 0.0, d)]
    assert _force_error(free, newton) == pytest.approx((1 + 7 / 8 + 1) / 4, rel=1e-12)


def test_two_spheres_pushing_apart():
    """dp3D's 1.0: each sphere's one contact is all of its force."""
    d = 2.0 * R
    pair = [(1, -0.5 * (d - 1e-3 * R), 0.0, 0.0, d), (1, 0.5 * (d - 1e-3 * R), 0.0, 0.0, d)]
    assert _force_error(pair) == pytest.approx(1.0, rel=1e-12)


# dp3D_seq 3.6 on benchmarks/dp3d_damping.py's chain of three at damping 0.2 (its viscous
# normal damping on: --damping dp3d), measured on 2026-12-24: C28ferror at 0.2, 0.5 and
# 0.8 s. At damping 0 its C28 is ours to 0.2 %; here the damping's normal force on the
# moving middle sphere counts in it (without it ours would be 0.94-0.96)
DP3D_DAMPED_CHAIN = ((0.2, 0.8860), (0.5, 0.7625), (0.8, 0.8533))


@pytest.mark.scene
def test_the_force_error_counts_the_viscous_normal_damping_as_dp3d_does(tmp_path):
    """Within 1 % of dp3D's C28 on the damped chain of three."""
    from conftest import load_benchmark, read_rows

    bench = load_benchmark("dp3d_damping")
    bench.write_chain(tmp_path / "case", damping=0.2, steps=100)
    rows = read_rows(bench.run_lmp(tmp_path / "case") / "tstress")
    for t, ferror in DP3D_DAMPED_CHAIN:
        row = min(rows, key=lambda r: abs(r["C6time(s)"] - t))
        assert row["C6time(s)"] == pytest.approx(t, abs=1e-9)
        assert row["C28ferror"] == pytest.approx(ferror, rel=0.01)
