"""tstress, zave and cstatus in dp3D 3.6's layout (issue 14 d.3): dp3D's numbered columns
first, in its order and units (MPa, h, mJ, microns), then ours (SI, named); each dp3D
column is the same quantity as ours, and ddp3d reads a file with dp3D's columns alone, as
dp3D writes it."""

import dataclasses
import math

import numpy as np
import pytest
from conftest import read_rows

from dp3d_lmp import dp3d_tables as t
from dp3d_lmp.plot import curves
from dp3d_lmp.translators.coordfile import ObjectKind, read_coord

RECORD = {"timestep": 37, "time": 0.2074, "dt": 5.289e-9, "density": 0.349838,
          "density_geom": 0.35, "eps_xx": -2.074e-4, "eps_yy": 0.0, "eps_zz": 0.0,
          "epsx": -2.074e-4, "epsy": 0.0, "epsz": 0.0,
          "sig_xx": -1.392e6, "sig_yy": 0.0, "sig_zz": -0.8212e6, "sig_xy": 0.0,
          "sig_xz": 2.0e5, "sig_yz": 0.0, "pressure": 0.7377e6, "epsvdot": -1.0e-3,
          "epsxdot": -1.0e-3, "epsydot": 0.0, "epszdot": 0.0, "kin_energy": 8.0e-6,
          "kin_energy_dp3d": 8.665e-6, "rot_energy": 0.0, "ferror": 0.25,
          "ekin_norm": 9.914e-4, "z_mean": 4.0, "aoR": 0.03322, "n_contacts": 16,
          "plastic": 3, "plast_unl": 2, "atoms": 8, "mean_radius": 100.0e-6,
          "radius_deviation": 1.5e-6}
K = t.PackingConstants(True)


def test_the_columns_are_dp3d_s_in_its_order():
    assert len(t.TSTRESS) == 39 and len(t.ZAVE) == 23 and len(t.CSTATUS) == 33
    for names in (t.TSTRESS, t.ZAVE, t.CSTATUS):
        numbers = [int(n[1:3].rstrip("abcdefghijklmnopqrstuvwxyz%")) for n in names]
        assert numbers == list(range(1, len(names) + 1))
    assert set(t.UNFILLED) <= set(t.TSTRESS) | set(t.ZAVE) | set(t.CSTATUS)
    assert set(t.TAG_UNFILLED) <= set(t.TAG) and set(t.SPY_UNFILLED) <= set(t.SPY)


def test_tstress_values_in_dp3d_units():
    v = t.tstress_values(RECORD, K)
    assert v["C11sigxx"] == pytest.approx(-1.392) and v["C9pmean"] == pytest.approx(0.7377)
    assert v["C15sigxz"] == v["C18sigzx"] == pytest.approx(0.2)             # symmetric, MPa
    # von Mises: sqrt(((sxx-syy)^2 + (syy-szz)^2 + (szz-sxx)^2)/2 + 3 sxz^2)
    q = math.sqrt(0.5 * (1.392 ** 2 + 0.8212 ** 2 + (1.392 - 0.8212) ** 2) + 3 * 0.2 ** 2)
    assert v["C10q(Mises)"] == pytest.approx(q, rel=1e-12)
    assert v["C7time(h)"] == pytest.approx(0.2074 / 3600)
    assert v["C24Ddot"] == pytest.approx(0.349838e-3)    # d(rho)/dt = -rho epsvdot
    assert v["C26kin_mJ"] == pytest.approx(8.665e-6 * 1e6 / 8)     # dp3D's: the next test
    assert v["C30rp(mic)"] == pytest.approx(100.0, rel=1e-15)      # the record's, in microm
    assert v["C31sigxx_0"] == v["C11sigxx"] and "C34sigxx_1" not in v    # no bonds: 0


def test_the_kinetic_energy_column_is_dp3ds_mean_per_particle():
    """dp3D 3.6's C26kin_mJ, measured (dp3D_seq, 2026-12-24): two spheres of R = 0.1 mm
    overlapping by 2e-3 R push apart in a periodic box (frictionless, no_rotation, damping 0,
    E = 120 GPa, ro 8.706e-3 g/mm3, safe_dt 0.01; its masses: the density 2372 s^2 x 0.7 MPa
    / L0^2 of translators/numerics.py, L0 = R). At step 5 its _coord gives them u_x = -+6.001e-7
    mm/s and its tstress C26kin_mJ = 0.1251E-06: one half m v^2 per particle with v in mm/s.
    Its C26 is 1e6 / N times the kinetic energy in J, to the mass law's 0.3 %."""
    from dp3d_lmp.translators.numerics import DP3D_MASS_CONSTANT, DP3D_MASS_PRESSURE_FLOOR

    radius, speed = 1.0e-4, 6.001e-7 * 1.0e-3              # m, m/s
    density = DP3D_MASS_CONSTANT * DP3D_MASS_PRESSURE_FLOOR / radius ** 2
    mass = density * 4.0 / 3.0 * math.pi * radius ** 3
    kinetic = 2 * 0.5 * mass * speed ** 2                    # J, both spheres
    v = t.tstress_values({**RECORD, "kin_energy_dp3d": kinetic, "atoms": 2}, K)
    assert v["C26kin_mJ"] == pytest.approx(0.1251e-6, rel=3e-3)
    # three more spheres at rest: the same energy over five
    five = t.tstress_values({**RECORD, "kin_energy_dp3d": kinetic, "atoms": 5}, K)
    assert five["C26kin_mJ"] == pytest.approx(v["C26kin_mJ"] * 2 / 5, rel=1e-12)


def test_cstatus_counts_the_contacts_with_objects_as_dp3d_does():
    """dp3D's C5kn1 is every contact, those with objects included: the release's cylinder
    at its start, 1078 = 830 between particles + 248 with its two cylinders (its log)."""
    rec = {**RECORD, "n_contacts": 830, "plastic": 0, "plast_unl": 0, "contacts_401": 200,
           "contacts_402": 48}
    v = t.cstatus_values(rec, K)
    assert v["C5kn1"] == 1078 and v["C06hertzian"] == 1078
    assert t.cstatus_values({**rec, "contacts_401": 0, "contacts_402": 0}, K)["C5kn1"] == 830


def test_under_large_dens_cstatus_tallies_every_contact_as_plastic_ld_or_unload_ld():
    """dp3D's large_dens unloading of the guide's exercise (2.7), its first row: 1163
    contacts, 208 of them with the three walls, 0 hertzian, all in C26plastic_ld and
    C27unload_ld (here the split of dp3d-lmp's state, 296 + 660 between particles)."""
    import dataclasses

    ld = dataclasses.replace(K, large_dens=True)
    rec = {**RECORD, "n_contacts": 956, "plastic": 296, "plast_unl": 660,
           "contacts_301": 89, "contacts_302": 58, "contacts_303": 61,
           "plastic_301": 10, "plast_unl_301": 79, "plastic_302": 0, "plast_unl_302": 58,
           "plastic_303": 1, "plast_unl_303": 60}
    v = t.cstatus_values(rec, ld)
    assert v["C5kn1"] == 1164 and v["C06hertzian"] == 0
    assert (v["C26plastic_ld"], v["C27unload_ld"]) == (307, 857)
    assert "C24plastic" not in v and "C25plast_unl" not in v
    # without large_dens the same counts go to dp3D's C24plastic and C25plast_unl
    w = t.cstatus_values(rec, K)
    assert (w["C24plastic"], w["C25plast_unl"], w["C06hertzian"]) == (307, 857, 0)


def test_cells_are_fortran_e_and_the_header_lines_up():
    row = t.dp3d_row(t.TSTRESS, t.tstress_values(RECORD, K))
    cells = row.split()
    assert len(cells) == 39 and cells[0] == "0.349838" and cells[4] == "37"
    assert cells[10] == "-0.1392E+01" and cells[1] == "-0.2074E-03"
    header = t.dp3d_header(t.TSTRESS)
    assert header.split() == list(t.TSTRESS)
    # each name ends above its cell (right-aligned, 15 characters each after the first),
    # but for the one too long for it (C8elast_energy(mJ): the next one catches up)
    for k in (1, 4, 6, 10, 38):
        end = 9 + 15 * k
        assert header[:end].split()[-1] == t.TSTRESS[k] and row[:end].split()[-1] == cells[k]
    zave = t.dp3d_row(t.ZAVE, t.zave_values(RECORD, K)).split()
    assert zave[4] == "0.4000E+01" and zave[17] == "8" and zave[13] == "0"
    status = t.dp3d_row(t.CSTATUS, t.cstatus_values(RECORD, K)).split()
    assert status[4:6] == ["16", "11"] and status[23:25] == ["3", "2"]


def test_a_run_writes_dp3d_s_columns_then_ours(run_output):
    rows = read_rows(run_output / "tstress")
    head = (run_output / "tstress").read_text().split("\n", 1)[0].split()
    assert head[:39] == list(t.TSTRESS) and head[39:42] == ["timestep", "time", "dt"]
    packing = read_coord(run_output.parent / "gas200")
    mean_um = packing.computed_mean_radius() * 1e3   # mm
    deviation_um = math.sqrt(sum((p.radius * 1e3 - mean_um) ** 2 for p in packing.particles)
                             / packing.n_particles)
    for r in rows[1:]:
        assert r["C1rou"] == pytest.approx(r["density"], abs=5e-7)
        assert r["C5istep"] == r["timestep"]
        for dp3d, ours in (("C13sigzz", "sig_zz"), ("C11sigxx", "sig_xx"),
                           ("C9pmean", "pressure"), ("C2epsx", "eps_xx")):
            # no cylinder: dp3D's printed strain is the box's (printed_strain.py)
            scale = 1e-6 if ours.startswith(("sig", "pressure")) else 1.0
            # four digits of mantissa 0.1 to 1: within 5e-4 of the value
            assert r[dp3d] == pytest.approx(r[ours] * scale, rel=5e-4, abs=1e-30), dp3d
        assert r["C20epsxdot"] == pytest.approx(-1.0e-4)   # the example's epsxdot
        assert r["C30rp(mic)"] == pytest.approx(mean_um, rel=5e-4)
    zave = read_rows(run_output / "zave")
    assert all(z["C5zaver"] == pytest.approx(z["z_mean"], rel=5e-4, abs=1e-30) for z in zave)
    assert all(z["C18Npart"] == 200 for z in zave)
    # the radii as compute dp3d/solid measures them, against the coordinate file's
    assert all(z["C21rp_mic"] == pytest.approx(mean_um, rel=5e-4) for z in zave)
    assert all(z["C22sigma_rp"] == pytest.approx(deviation_um, rel=5e-4) for z in zave)
    status = read_rows(run_output / "cstatus")
    assert all(s["C5kn1"] == s["C06hertzian"] + s["C24plastic"] + s["C25plast_unl"]
               for s in status)
    assert status[-1]["C5kn1"] > 500


def test_ddp3d_reads_dp3d_s_own_files(tmp_path):
    """A tstress and zave with dp3D's columns alone (as dp3D writes them: no step column in
    zave, rows one per output): -dens -sigzz and -dens -z draw those columns."""
    recs = [dict(RECORD, density=0.35 + 0.01 * k, sig_zz=-1e6 * k, z_mean=4.0 + k,
                 timestep=10 * k) for k in range(5)]
    for name, cols, values in (("tstress", t.TSTRESS, t.tstress_values),
                               ("zave", t.ZAVE, t.zave_values)):
        lines = [t.dp3d_header(cols)] + [t.dp3d_row(cols, values(r, K)) for r in recs]
        (tmp_path / name).write_text("\n".join(lines) + "\n")
    fig = curves(tmp_path, ["dens", "sigzz", "z"])
    (ax,) = fig.axes
    assert np.allclose(ax.lines[0].get_xdata(), [r["density"] for r in recs])
    assert np.allclose(ax.lines[0].get_ydata(), [r["sig_zz"] * 1e-6 for r in recs])
    assert np.allclose(ax.lines[1].get_ydata(), [r["z_mean"] for r in recs])
    assert "MPa" in ax.lines[0].get_label()
    # ddp3D's group -epsdot (guide 2.16) is dp3D's C20epsxdot C21epsydot C22epszdot
    from dp3d_lmp.plot import run

    said = run(["-dens", "-epsdot"], tmp_path, tmp_path / "rates.png", False)
    assert said == f"wrote {tmp_path / 'rates.png'}"
    fig = curves(tmp_path, ["dens", "epsxdot", "Mises"])
    rates = fig.axes[0].lines[0].get_ydata()
    assert np.allclose(rates, [r["epsxdot"] for r in recs]) and "1/s" in fig.axes[0].lines[
        0].get_label()
    q = [t.tstress_values(r, K)["C10q(Mises)"] for r in recs]
    assert np.allclose(fig.axes[0].lines[1].get_ydata(), q, rtol=5e-4)
    # -ferror (ddp3D's label): C28ferror, which compute dp3d/force_error fills
    fig = curves(tmp_path, ["dens", "ferror"])
    assert np.allclose(fig.axes[0].lines[0].get_ydata(), [r["ferror"] for r in recs])


def test_object_file_columns_as_dp3d_writes_them():
    """dp3D 3.6's object file (read off its run of a cylinder between two pistons): per
    object 'Nbonds Nsigx(MPa) Nforcex(N) ... Nkn1_obj'; a piston's sigz is its force over
    its area, signed along z (top +660 MPa, bottom -654 MPa there), a cylinder's sigrr its
    radial stress, compression positive (188 MPa there)."""
    objects = [{"number": 9, "kind": ObjectKind.CYLINDER, "axis": 2},
               {"number": 10, "kind": "plane", "axis": 2},
               {"number": 11, "kind": "plane", "axis": 2}]
    area = 60.09e-6                                                    # m^2
    rec = {"density": 0.9, "eps_xx": 0.04, "eps_yy": 0.04, "eps_zz": -1.1,
           "epsx": 0.04, "epsy": 0.04, "epsz": -2.2,
           "fx_9": -795.6, "fy_9": -454.7, "fz_9": -263.3, "sig_9": -188.0e6, "contacts_9": 89,
           "fx_10": 18.9, "fy_10": 154.6, "fz_10": 3.967e4, "sig_10": -3.967e4 / area,
           "contacts_10": 58,
           "fx_11": 126.9, "fy_11": -2.2, "fz_11": -3.929e4, "sig_11": -3.929e4 / area,
           "contacts_11": 60}
    names = t.object_columns(objects)
    values = dict(zip(names, t.object_values(rec, objects), strict=True))
    assert len(names) == 4 + 3 * 11 and names[4:7] == ("1bonds", "1sigrrMPa)", "1forcex(N)")
    assert values["1sigrrMPa)"] == pytest.approx(188.0) and values["1kn1_obj"] == 89
    assert values["2sigz(MPa)"] == pytest.approx(660.2, rel=1e-3)
    assert values["3sigz(MPa)"] == pytest.approx(-653.9, rel=1e-3)
    assert values["2sigx(MPa)"] == pytest.approx(18.9 / area * 1e-6)
    row = t.object_row(names, t.object_values(rec, objects)).split()
    assert len(row) == len(names) and row[0] == "0.900000" and row[-1] == "60"


def test_tag_rows_relate_their_columns_as_dp3d_s_do():
    """A _tag row of dp3D 3.6 (read off its run: forceN -155.1 N, sigN -300 MPa, a/2R*
    0.5729, 2R*/Rmean 1.966, (a/Rmean)^2 1.268) is rebuilt from the contact it describes."""
    a = math.sqrt(155.1 / (300e6 * math.pi))                    # sigN = N / (pi a^2)
    two_rstar = a / 0.5729
    rmean = two_rstar / 1.966
    contact = t.TaggedContact(1, 0.2295 * two_rstar, 0.2295 * two_rstar, a, 155.1, 0.52, 0.0,
                              two_rstar / 2, 7, 156)
    rec = dict(RECORD, density=0.900057, timestep=14301, time=5878.0, mean_radius=rmean)
    row = t.tag_row(rec, contact).split()
    values = dict(zip(t.TAG, row, strict=True))
    assert values["C6cstatus"] == "plastic" and values["C5istep"] == "14301"
    assert values["C8forceN(N)"] == "-0.1551E+03" and values["C9sigN(MPa)"] == "-0.3000E+03"
    assert values["C15a/2Rstar"] == "0.5729E+00" and values["C18indent/2Rstar"] == "0.2295E+00"
    assert values["C25tworpeq/Rmean"] == "0.1966E+01"
    assert float(values["C26a2/Rmean2"]) == pytest.approx(1.268, rel=2e-3)
    assert values["C20ncoi"] == "7" and values["C21ncoj"] == "156"
    assert t.dp3d_header(t.TAG).split() == list(t.TAG)
    # the viscoplasticity mode's contacts: dp3D 3.6 writes 'viscoplast' (its run of the
    # release's closedie_viscoplast packing without large_dens, 2026-12-25)
    viscous = dataclasses.replace(contact, viscoplastic=True)
    assert dict(zip(t.TAG, t.tag_row(rec, viscous).split(), strict=True))["C6cstatus"] == (
        "viscoplast")


def test_spy_rows_relate_their_columns_as_dp3d_s_do():
    """A _spy row of dp3D 3.6 (read off its run of a spied particle: f 0.1090E-09 N, Nmax
    0.1223E+00 N, f/Nmax 0.8909E-09; fx 0.1022E-09 N, accx 0.9633E-10 micron/s^2) rebuilt
    from the particle: f/Nmax is |f| over the largest normal force, acc is f/m."""
    fx, fz = 0.1022e-9, 0.3791e-10
    mass = fx / (0.9633e-10 * 1e-6)                                  # kg (upscaled)
    p = t.SpiedParticle((-211.703e-6, 0.0, -211.92e-6), (0.2117e-6, 0.0, 0.0), (fx, 0.0, fz),
                        mass, 100e-6, 0.1223, 4)
    row = dict(zip(t.SPY, t.spy_row(dict(RECORD, timestep=75), p).split(), strict=True))
    assert row["x(micron)"] == "-0.211703000000E+03" and row["ux(micron.s-1)"] == "0.2117E+00"
    assert row["accx"] == "0.9633E-10" and row["f(N)"] == "0.1090E-09"
    # dp3D's Nmax is printed to four digits: f/Nmax agrees to that rounding
    assert float(row["f/Nmax"]) == pytest.approx(0.8909e-9, rel=6e-4)
    assert row["nco"] == "4" and row["istep"] == "75"
    assert row["rp(micron)"] == "0.1000E+03"
    assert len(t.SPY) == 38
