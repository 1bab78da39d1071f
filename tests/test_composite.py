"""Composites: the stress partition per material, guide eq. (64).

Sigma_ij,mat = (1/V) sum over the contacts of particles of that material of
F_i (R_p - delta/2) n_j: each particle of a contact carries the branch vector from its
centre to the contact point, so the contributions of all materials add up to the total
stress of eq. (63)."""

import math
import shutil
import subprocess

from mpi4py import MPI  # noqa: F401

import pytest
from conftest import BIN, EXAMPLES, read_rows

from dp3d_lmp.translators.numerics import effective_modulus

from scenes import sphere_scene

E1, E2, NU = 1.0e10, 1.0e11, 0.3
R1, R2 = 1.0e-4, 0.5e-4
L = 1.0e-3     # box edge


def test_two_particles_share_the_stress_by_their_branch_vectors():
    es = effective_modulus(E1, NU, E2, NU)
    delta = 2.0e-6
    lmp = sphere_scene([(1, 4e-4, 5e-4, 5e-4, 2 * R1),
                        (2, 4e-4 + R1 + R2 - delta, 5e-4, 5e-4, 2 * R2)],
                       [f"pair_coeff * * hertz {es!r}"], pair_style="dp3d material_stress yes",
                       types=2, region=(0.0, L, 0.0, L, 0.0, L), boundary="p p p",
                       after=["compute p all pressure NULL virial",
                              "compute m all dp3d/material_stress",
                              "thermo_style custom step c_p[1] c_m[1] c_m[7] c_m[2]"])
    try:
        n = 4.0 / 3.0 * es * math.sqrt(R1 * R2 / (R1 + R2)) * delta ** 1.5   # eq. (1)
        v = L ** 3
        thermo = lmp.last_thermo()
        total, mat1, mat2 = thermo["c_p[1]"], thermo["c_m[1]"], thermo["c_m[7]"]
        # LAMMPS's pressure sign: xx = + N l / V for a compressed contact along x
        assert total == pytest.approx(n * (R1 + R2 - delta) / v, rel=1e-10)
        assert mat1 == pytest.approx(n * (R1 - delta / 2) / v, rel=1e-10)
        assert mat2 == pytest.approx(n * (R2 - delta / 2) / v, rel=1e-10)
        assert thermo["c_m[2]"] == 0.0     # a contact along x has no yy term
    finally:
        lmp.close()


@pytest.mark.scene
def test_material_columns_of_a_composite_compaction_add_up(tmp_path):
    def composite(text: str) -> str:
        for a, b in (("gas200\n", "gas200_mixt\n"),
                     ("E(1)=0.2000E+12", "E(1)=0.2000E+11\nE(2)=0.2000E+12"),
                     ("poisson(1)=0.3000E+00", "poisson(1)=0.3000E+00\npoisson(2)=0.2500E+00"),
                     ("frict(1,1)=0.", "frict(1,1)=0.1\nfrict(1,2)=0.2\nfrict(2,2)=0.3"),
                     ("ro(1)=0.7890E-02", "ro(1)=0.7890E-02\nro(2)=0.8900E-02")):
            assert a in text, a
            text = text.replace(a, b)
        return text

    # the mixture is made beside the packing by dp3d-lmp mixture (cdp3D -mixture)
    case = tmp_path / "run"
    shutil.copytree(EXAMPLES / "elastic_compaction", case,
                    ignore=shutil.ignore_patterns("output", "lammps"))
    out = subprocess.run([str(BIN / "dp3d-lmp"), "mixture", str(case / "gas200"), "--fraction",
                          "0.3", "--material", "2"], capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    p = case / "input_dp3D"
    p.write_text(composite(p.read_text()))
    out = subprocess.run([str(BIN / "dp3d-lmp"), str(case)], capture_output=True, text=True,
                         timeout=600)
    assert out.returncode == 0, out.stdout + out.stderr
    rows = read_rows(case / "output" / "tstress")
    assert "sig_zz_mat_1" in rows[0] and "sig_xy_mat_2" in rows[0]
    assert "sig_xx_mat_0" not in rows[0]
    last = rows[-1]
    assert last["sig_zz"] < 0.0
    for row in rows:
        for c in ("xx", "yy", "zz", "xy", "xz", "yz"):
            parts = row[f"sig_{c}_mat_1"] + row[f"sig_{c}_mat_2"]
            assert parts == pytest.approx(row[f"sig_{c}"], rel=1e-9,
                                          abs=1e-9 * abs(row["sig_zz"]) + 1e-300)
    # both materials carry load; the stiff material 2 carries more per particle
    assert last["sig_zz_mat_1"] < 0.0 and last["sig_zz_mat_2"] < 0.0
    # ddp3D -dens -sigzz_mat_1 -sigzz_mat_2 -sigzz (guide 3.6): the plotted curves are the
    # file's columns, in MPa
    import numpy as np

    from dp3d_lmp.plot import curves, read_table

    fig = curves(case / "output", ["dens", "sigzz_mat_1", "sigzz_mat_2", "sigzz"])
    table = read_table(case / "output" / "tstress")
    (ax,) = fig.axes
    for line, col in zip(ax.lines, ("sig_zz_mat_1", "sig_zz_mat_2", "sig_zz"), strict=True):
        assert np.allclose(line.get_ydata(), table[col] * 1e-6, rtol=1e-15, atol=0)
    fig.savefig(tmp_path / "composite.png")
