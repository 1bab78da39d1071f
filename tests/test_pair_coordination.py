"""zave's z11 z12 z21 z22 as dp3D 3.6 counts them (dp3d_lmp/pair_coordination.py): the mean
number of contacts of a particle of material 1 (kind 1) or of any other material (kind 2)
with partners of each kind, objects counting as kind 2."""

import pytest

from dp3d_lmp.pair_coordination import pair_coordinations


def _pair(i, j, a=1e-6):
    # compute dp3d/contacts' columns: i j delta a ...
    return [i, j, 1e-7, a, 1.0]


def test_the_counts_per_kind():
    # tags 1-3 of material 1, 4-5 of material 2 (and 3: any material but 1 is kind 2)
    materials = [1, 1, 1, 2, 3]
    pairs = [_pair(1, 2), _pair(2, 3), _pair(1, 4), _pair(4, 5),
             _pair(3, 5, a=0.0)]                     # an overlap without a contact surface
    objects = [[2, 1e-7, 1e-6], [5, 1e-7, 1e-6], [1, 1e-7, 0.0]]   # tag delta a
    z = pair_coordinations(materials, pairs, objects)
    # kind 1: contacts 1-2, 2-3 (each counts for both), 1-4, and particle 2 with an object
    assert z["z11"] == pytest.approx(4 / 3)
    assert z["z12"] == pytest.approx(2 / 3)          # 1-4 and 2-object
    assert z["z21"] == pytest.approx(1 / 2)          # 4-1
    assert z["z22"] == pytest.approx(3 / 2)          # 4-5 twice and 5-object
    # the mean coordination of the particles, zaver, is their weighted sum
    zaver = (3 * (z["z11"] + z["z12"]) + 2 * (z["z21"] + z["z22"])) / 5
    assert zaver == pytest.approx((2 * 4 + 2) / 5)


def test_the_release_s_composite_at_its_start():
    """The counts dp3D 3.6 printed for the release's composite (320 + 80 particles; 805,
    388 and 47 contacts): z11 5.031, z12 1.213, z21 4.850, z22 1.175."""
    materials = [1] * 320 + [2] * 80
    pairs = ([_pair(1 + k % 320, 1 + (k + 1) % 320) for k in range(805)]
             + [_pair(1 + k % 320, 321 + k % 80) for k in range(388)]
             + [_pair(321 + k % 80, 321 + (k + 1) % 80) for k in range(47)])
    z = pair_coordinations(materials, pairs, [])
    assert [round(z[k], 3) for k in ("z11", "z12", "z21", "z22")] == [5.031, 1.212, 4.85, 1.175]


@pytest.mark.scene
def test_a_two_material_run_writes_them(tmp_path):
    """examples/composite (320 + 80 spheres) to 2 MPa: zave's columns hold the counts, whose
    weighted sum is zaver, and the cross contacts count once from each side
    (N1 z12 = N2 z21, no objects)."""
    import shutil
    import subprocess

    from conftest import BIN, EXAMPLES, read_rows

    case = tmp_path / "composite"
    shutil.copytree(EXAMPLES / "composite", case, ignore=shutil.ignore_patterns("*.png"))
    p = case / "input_dp3D"
    p.write_text(p.read_text().replace("pressure>=200.E+06", "pressure>=2.E+06"))
    out = subprocess.run([str(BIN / "dp3d-lmp"), str(case)], capture_output=True, text=True,
                         timeout=600)
    assert out.returncode == 0, out.stdout + out.stderr
    rows = read_rows(case / "output" / "zave")
    assert len(rows) >= 3
    n1, n2 = 320, 80
    for r in rows:
        z11, z12, z21, z22 = (r[f"C{k}z{n}"] for k, n in ((6, 11), (7, 12), (8, 21), (9, 22)))
        assert z11 > 4.0 and z21 > 3.0 and z22 > 0.5                 # every kind touches
        assert n1 * z12 == pytest.approx(n2 * z21, abs=1.0)           # 4 digits written
        zaver = (n1 * (z11 + z12) + n2 * (z21 + z22)) / (n1 + n2)
        assert zaver == pytest.approx(r["C5zaver"], abs=2e-3)


def test_with_material_1_alone_they_come_from_the_record():
    """The release's cylinder at its start as dp3D 3.6 wrote it: 400 particles of material
    1, 830 contacts between them and 248 with its two cylinders: z11 4.150, z12 0.620."""
    from dp3d_lmp import dp3d_tables as t

    k = t.PackingConstants(True)
    rec = {"density": 0.51, "eps_xx": 0.0, "eps_yy": 0.0, "eps_zz": 0.0, "z_mean": 4.77,
           "epsx": 0.0, "epsy": 0.0, "epsz": 0.0,
           "aoR": 0.008, "density_geom": 0.51, "n_contacts": 830, "contacts_401": 200,
           "contacts_402": 48, "atoms": 400, "mean_radius": 1e-6, "radius_deviation": 0.0}
    z = t.zave_values(rec, k)
    assert (z["C6z11"], z["C7z12"], z["C8z21"], z["C9z22"]) == pytest.approx(
        (4.15, 0.62, 0.0, 0.0))
