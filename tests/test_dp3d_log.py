"""The log file in dp3D 3.6's layout (guide 5.1): its blocks against a block of dp3D's own
log, and a run's blocks against the same run's tstress."""

from __future__ import annotations

import re

import pytest
from conftest import read_rows

from dp3d_lmp.dp3d_log import LOG_UNFILLED, log_block, log_coord_notice

# The block dp3D_seq wrote at step 108 of the release's large_dens example as its input
# has it (run 2026-12-15, dp3D 3.6), with the values dp3d-lmp does not fill (dtflag,
# closep, nsearch, potential: LOG_UNFILLED), ferror, ups and inertia set to 0 here.
DP3D_BLOCK_108 = """\
______________________________________________________________________
istep                 108
dens   0.301038\t\tzaver    0.00667\tamean/R  0.003636
sigxx -0.105E-06 MPa\tsigyy -0.922E-06 MPa\tsigzz -0.301E-05 MPa
sigxx  0.000E+00 MPa refsigyy  0.000E+00 MPa refsigzz  0.000E+00 MPa ref
strnx  0.000E+00 /sec\tstrny  0.000E+00 /sec\tstrnz -0.100E-03 /sec
epsx   0.000E+00\tepsy   0.000E+00\tepsz  -0.956E-03
----------------------------------------------------------------------
dtflag    0\t\tdt      0.259E+00 sec\tistep         108
ups(1)  0.000E+00\tups(2)  0.000E+00\tpressure  0.135E-05 MPa
kin_n   0.871E-01\tferror  0.000E+00\tinertia   0.000E+00
closep  0.000000\tnsearch          0\tclock t   0.486E-01 sec
contacts         1\tpotential         0\tw objects         0
----------------------------------------------------------------------
kelastl          0\tkelastu           0\tktens          0
kplastu          0\tkplastlb          1\tksnap          0
______________________________________________________________________
 """


def test_a_log_block_is_dp3d_s():
    """Labels, units (MPa, /sec, sec), formats and tabs of dp3D's own block."""
    rec = {"timestep": 108, "density": 0.301038, "z_mean": 0.00667, "aoR": 0.003636,
           "sig_xx": -0.105, "sig_yy": -0.922, "sig_zz": -3.01, "epsxdot": 0.0,
           "epszdot": -1.0e-4, "eps_xx": 0.0, "eps_yy": 0.0, "eps_zz": -0.478e-3,
           "epsx": 0.0, "epsy": 0.0, "epsz": -0.956e-3,
           "dt": 0.259, "pressure": 1.35, "ekin_norm": 0.0871, "n_contacts": 1,
           "plastic": 1, "plast_unl": 0, "ferror": 0.0}
    assert log_block(rec, 0.0486, 0) == DP3D_BLOCK_108
    # ferror: tstress's C28ferror, which dp3D's log repeats (0.958E+00 on the chain of three)
    assert "\tferror  0.958E+00\t" in log_block({**rec, "ferror": 0.9583}, 0.0486, 0)
    # the contacts with objects, when there are; dp3D's 'contacts' counts them too (the
    # release's cylinder at its start: contacts 1078, w objects 248, zaver 4.77 = (2 x 830
    # + 248)/400)
    block = log_block(rec, 0.0486, 12)
    assert "w objects        12" in block and "contacts        13\t" in block
    # ups(1) and ups(2): the factor on the densities, one for every material
    block = log_block({**rec, "ups": 3.48e19}, 0.0486, 0)
    assert "ups(1)  0.348E+20\tups(2)  0.348E+20\tpressure" in block


# Blocks of dp3D 3.6's own logs (dp3D_seq, 2026-12-24): rate (1/s), ro (g/mm3), ups(1),
# pressure (MPa), the inertia it printed, and the units its log prints (length = the mean
# radius, mm; stress, Pa; time 1e6 s and density 0.7E+23 g/mm3 in all). The release's
# closedie_compact at its block of step 6461; the same with E(1) ten times (step 3, its
# rate 0.105E-05); the release's composite at step 4719; unl_rel at step 6831, unloading
# from 340 MPa.
DP3D_INERTIA = [
    (1.0e-6, 0.8706e-2, 0.453e16, 0.100e1, 0.725e-4, 0.1454, 0.3795e7),
    (1.05e-6, 0.8706e-2, 0.101e16, 0.201e1, 0.801e-4, 0.1454, 0.3795e8),
    (1.0e-6, 0.8920e-2, 0.322e16, 0.112e1, 0.755e-4, 0.1450, 0.6325e7),
    (1.0e-6, 0.8706e-2, 0.201e19, 0.340e3, 0.828e-4, 0.1454, 0.3795e7),
]


@pytest.mark.parametrize("rate, ro, ups, pressure, printed, length, stress", DP3D_INERTIA)
def test_the_inertia_is_dp3d_s(rate, ro, ups, pressure, printed, length, stress):
    """The log's inertia is dp3D's, F |rate| R sqrt(rho_s / p), on blocks of its own logs,
    to its three printed digits (0.25 %). dp3D's ups(1) is not the factor on the real
    density: its scaled density is ups(1) ro in its units, ups(1) ro / rho0 x S0 T0^2 / L0^2
    (docs/numerics.md), which dp3d-lmp's ups, the factor on the real density, gives."""
    from dp3d_lmp.dp3d_log import dp3d_inertia
    from dp3d_lmp.translators.units import density_si

    radius = length * 1e-3
    scaled = ups * ro / 0.7e23 * stress * 1.0e12 / radius ** 2       # kg/m3
    rec = {"timestep": 1, "density": 0.64, "z_mean": 6.0, "aoR": 0.05, "sig_xx": -1.0,
           "sig_yy": -1.0, "sig_zz": -1.0, "epszdot": -rate, "epsx": 0.0, "epsy": 0.0,
           "epsz": 0.0, "dt": 0.01, "pressure": pressure * 1e6, "ekin_norm": 0.0,
           "n_contacts": 1, "plastic": 0, "plast_unl": 0, "ferror": 0.0,
           "ups": scaled / density_si(ro)}
    block = log_block(rec, 0.0, 0, (radius, density_si(ro)))
    shown = float(re.search(r"\tinertia +(\S+)$", block, re.M).group(1))
    assert shown == pytest.approx(printed, rel=2.5e-3)
    assert dp3d_inertia(rate, radius, scaled, 0.0) == 0.0     # no pressure


@pytest.mark.scene
def test_the_log_s_ups_are_dp3d_s_with_dp3d_s_masses(tmp_path):
    """ups(1) and ups(2) are written as dp3D writes them: each material's scaled density in
    dp3D's units over its ro, not the factor on the real density. With dp3D's masses
    (--mass-scaling dp3d), below their pressure floor, they are dp3D's own: its log gives
    ups(1) 0.351E+16 and ups(2) 0.388E+16 there (dp3D_seq 2026-12-24, two spheres apart in
    the release's closedie_compact input, E 1.2e11 Pa, ro(1) 0.8706E-02, ro(2) its default
    0.7890E-02 g/mm3; the floor's masses do not depend on the radii)."""
    import shutil
    import subprocess
    import sys
    from pathlib import Path

    from conftest import EXAMPLES

    case = tmp_path / "case"
    shutil.copytree(EXAMPLES / "closedie_compact", case,
                    ignore=shutil.ignore_patterns("output", "lammps", "*.png"))
    p = case / "input_dp3D"
    p.write_text(p.read_text().replace("density>=0.8500E+00", "timestep>=300"))
    out = subprocess.run([str(Path(sys.executable).parent / "dp3d-lmp"), str(case),
                          "--mass-scaling", "dp3d"], capture_output=True, text=True,
                         timeout=600)
    assert out.returncode == 0, out.stdout + out.stderr
    log = (case / "output" / "log").read_text()
    ups = re.findall(r"^ups\(1\) +(\S+)\tups\(2\) +(\S+)\tpressure +(\S+) MPa$", log, re.M)
    assert ups and all(float(pr) < 0.7 for _, _, pr in ups)        # below the floor
    for one, two, _ in ups:
        assert float(one) == pytest.approx(0.351e16, rel=5e-3)
        assert float(two) == pytest.approx(0.388e16, rel=5e-3)


def test_the_units_block_is_dp3d_s():
    """The block of dp3D's units its log starts with, for the release's closedie_compact
    (mean radius 0.145394126326 mm, E 1.2e11 Pa, masses upscaled), as dp3D_seq wrote it
    (2026-12-24): the units dp3d-lmp's ups(1) and ups(2) are written in."""
    from dp3d_lmp.dp3d_log import log_units_block
    from dp3d_lmp.translators.units import dp3d_units

    assert log_units_block(dp3d_units(0.145394126326e-3, 0.12e12, True)) == "\n".join([
        " The adimensionalizing factors used in dp3D:",
        "time (sec):      0.1000E+07",
        "length (mm):    0.1454E+00",
        "stress (Pa):    0.3795E+07",
        "density (g.mm-3):   0.7000E+23",
        "force (microN):     0.8022E+05",
        " "])
    assert "time (sec):      0.1000E-05" in log_units_block(dp3d_units(1e-4, 1e11, False))


def test_a_coord_notice_is_dp3d_s():
    assert log_coord_notice(0.300909, "_coord0000").splitlines() == [
        " " + "!" * 30, "relative density=  0.300909",
        " writing coord file  : _coord0000" + " " * 20, " " + "!" * 30]


def test_a_run_s_log_blocks_are_its_tstress_rows(run_output):
    """Each output of the run has its block, with the step, density and stresses of its
    tstress row; each coordinate file its notice; the unfilled labels are documented."""
    log = (run_output / "log").read_text()
    rows = read_rows(run_output / "tstress")
    steps = [int(m) for m in re.findall(r"^istep +(\d+)$", log, re.M)]
    assert steps == [int(r["timestep"]) for r in rows]
    dens = [float(m) for m in re.findall(r"^dens +([-.\d]+)\t", log, re.M)]
    assert dens == pytest.approx([r["density"] for r in rows], abs=5e-7)
    sigzz = [float(m) for m in re.findall(r"\tsigzz +(\S+) MPa$", log, re.M)]
    assert sigzz == pytest.approx([r["sig_zz"] * 1e-6 for r in rows], rel=5e-3, abs=1e-30)
    coords = sorted(p.name for p in run_output.glob("_coord*") if p.name[6:].isdigit())
    assert re.findall(r"^ writing coord file  : (\S+)", log, re.M) == coords
    # the inertia of each block: dp3D's formula on that block's rate, ups and pressure,
    # with the example's ro(1) = 0.7890E-02 g/mm3 and mean radius (its rates are equal)
    import json

    from dp3d_lmp.dp3d_log import dp3d_inertia
    from dp3d_lmp.translators.coordfile import read_coord

    radius = read_coord(sorted(run_output.glob("_coord*"))[0]).computed_mean_radius() * 1e-3
    # the printed ups(1) is dp3D's number: the factor on the density is it over this one
    per_density = json.loads((run_output / "lammps" / "dp3d_case.json").read_text())[
        "log_ups_factors"][0]

    blocks = re.findall(r"\tstrnz +(\S+) /sec$.*?^ups\(1\) +(\S+)\t.*?pressure +(\S+) MPa$"
                        r".*?\tinertia +(\S+)$", log, re.M | re.S)
    assert len(blocks) == len(rows)
    for rate, ups, pressure, inertia in blocks:
        expected = dp3d_inertia(float(rate), radius, 7890.0 * float(ups) / per_density,
                                float(pressure) * 1e6)
        assert float(inertia) == pytest.approx(expected, rel=1e-2, abs=1e-30)
    assert max(float(b[3]) for b in blocks) > 0.0


def test_the_unfilled_log_labels_are_in_the_docs():
    from conftest import ROOT

    text = (ROOT / "docs" / "outputs.md").read_text()
    for label in LOG_UNFILLED:
        assert f"`{label}`" in text, label
