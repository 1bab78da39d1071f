"""A pair of spheres spinning up from a loaded tangential spring, as dp3D 3.6 writes it
(benchmarks/dp3d_spinning_pair.py): tstress's C26kin_mJ holds the rotations' energy, and
its stress tensor, sum F_a l_b / V, is not symmetric (the spring's force along z, the
branch along x: C18sigzx carries it, C15sigxz is the small l_z F_x of the turned pair)."""

import pytest
from conftest import load_benchmark

bench = load_benchmark("dp3d_spinning_pair")

# dp3D_seq 3.6 on benchmarks/dp3d_spinning_pair.py's case, measured on 2026-12-24: time (s),
# C26kin_mJ, C18sigzx and C15sigxz (MPa). Its C26 is the translations' energy of its _coord
# velocities plus the rotations', 1/2 (2/5 m R^2) w^2, to 0.1 % (the translations alone:
# 0.61 of it); its _coord's sigxz and sigzx are these C15 and C18 (two particles alike)
DP3D_ROWS = ((0.40, 7.906e-07, -1.817e-03, -3.784e-09), (0.60, 1.699e-06, -1.596e-03, -8.169e-09),
             (0.80, 2.811e-06, -1.305e-03, -1.348e-08))


@pytest.mark.scene
def test_the_kinetic_energy_column_counts_the_rotations_as_dp3d_does(tmp_path):
    """Within 3 % of dp3D's C26 (dp3D's motion starts a step later than ours: 1-2 % here),
    where the translations alone would be 39 % low; its spring's stress C18 within 2 %."""
    case = tmp_path / "pair"
    bench.write_spinning_pair(case)
    ours = bench.rows(bench.run_lmp(case) / "tstress")
    for t, kinetic, sigzx, _ in DP3D_ROWS:
        row = min(ours, key=lambda r: abs(r["C6time(s)"] - t))
        assert row["C6time(s)"] == pytest.approx(t, abs=1e-9)
        assert row["C26kin_mJ"] == pytest.approx(kinetic, rel=0.03)
        assert row["C18sigzx"] == pytest.approx(sigzx, rel=0.02)


@pytest.mark.scene
def test_the_stress_tensor_is_dp3ds_not_symmetric_one(tmp_path):
    """C15sigxz within 8 % of dp3D's, 2e5 times smaller than C18sigzx (the symmetric tensor
    wrote C18 in both); C14 = C16 = C17 = C19 = 0; the _coord files' nine columns give each
    particle the same pattern, their mean over the two equal particles being tstress's."""
    from dp3d_lmp.translators.coordfile import read_coord

    case = tmp_path / "pair"
    bench.write_spinning_pair(case)
    out = bench.run_lmp(case)
    ours = bench.rows(out / "tstress")
    for t, _, _, sigxz in DP3D_ROWS:
        k, row = min(enumerate(ours), key=lambda r: abs(r[1]["C6time(s)"] - t))
        assert row["C15sigxz"] == pytest.approx(sigxz, rel=0.08)
        assert abs(row["C15sigxz"]) < 1e-4 * abs(row["C18sigzx"])
        assert [row[c] for c in ("C14sigxy", "C16sigyx", "C17sigyz", "C19sigzy")] == [0.0] * 4
        coord = read_coord(out / f"_coord{k:04d}")
        for name, value in (("sigxz_MPa", row["C15sigxz"]), ("sigzx_MPa", row["C18sigzx"])):
            assert coord.column(name) == pytest.approx([value, value], rel=2e-3)
