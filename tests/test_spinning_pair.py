"""tstress's C26kin_mJ holds the rotations' energy, as dp3D 3.6's does: a pair of spheres
spinning up from a loaded tangential spring (benchmarks/dp3d_spinning_pair.py)."""

import pytest
from conftest import load_benchmark

bench = load_benchmark("dp3d_spinning_pair")

# dp3D_seq 3.6 on benchmarks/dp3d_spinning_pair.py's case, measured on 2026-12-24: time (s),
# C26kin_mJ and C18sigzx (MPa). Its C26 is the translations' energy of its _coord velocities
# plus the rotations', 1/2 (2/5 m R^2) w^2, to 0.1 % (the translations alone: 0.61 of it)
DP3D_ROWS = ((0.40, 7.906e-07, -1.817e-03), (0.60, 1.699e-06, -1.596e-03),
             (0.80, 2.811e-06, -1.305e-03))


@pytest.mark.scene
def test_the_kinetic_energy_column_counts_the_rotations_as_dp3d_does(tmp_path):
    """Within 3 % of dp3D's C26 (dp3D's motion starts a step later than ours: 1-2 % here),
    where the translations alone would be 39 % low; its spring's stress C18 within 2 %."""
    case = tmp_path / "pair"
    bench.write_spinning_pair(case)
    ours = bench.rows(bench.run_lmp(case) / "tstress")
    for t, kinetic, sigzx in DP3D_ROWS:
        row = min(ours, key=lambda r: abs(r["C6time(s)"] - t))
        assert row["C6time(s)"] == pytest.approx(t, abs=1e-9)
        assert row["C26kin_mJ"] == pytest.approx(kinetic, rel=0.03)
        assert row["C18sigzx"] == pytest.approx(sigzx, rel=0.02)
