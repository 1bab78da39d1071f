"""zave's contact statistics as dp3D 3.6 writes them (docs/outputs.md), and the log's
kelastl kelastu ktens: C12%kelastu the Hertzian contacts whose overlap decreases, C13%ktensile
those in tension, C15%stick those not sliding, C16ao2rpeq the mean a/(2 R*), C19ho2rpeq the
mean delta/(2 R*), C20hmeanoR the mean delta over the mean radius, every contact counted, the
objects' included; C11ameanoR too counts the objects' contacts."""

import math

import pytest
from conftest import load_benchmark

from dp3d_lmp.dp3d_tables import contact_means, zave_values

bench = load_benchmark("dp3d_damping")

# dp3D_seq 3.6 on benchmarks/dp3d_damping.py's lattice (eight spheres, R = 0.1 mm, contacts
# along the x-z diagonals, overlaps 2e-3 R, fixed_dt 0.01 s, damping 0.05), run on
# 2026-12-24 with the strain rates (/s) and friction coefficients below, 40 steps, a zave
# row each step: at 0.04 s and 0.19 s, C12%kelastu, C15%stick, C16ao2rpeq, C19ho2rpeq,
# C20hmeanoR. Stretched along the diagonals (epsxdot + epszdot > 0) every contact unloads;
# at mu = 0.1 the contacts slide from 0.07 s on (C15%stick 100 until 0.06 s, then 0), at
# mu = 10 they stick; at mu = 0 dp3D counts them all sliding.
DP3D_LATTICE = {
    "stretched, mu 10": (10.0, (-1.0e-3, 1.5e-3), {
        0.04: (100.0, 100.0, 0.3146e-01, 0.1980e-02, 0.1980e-02),
        0.19: (100.0, 100.0, 0.3086e-01, 0.1905e-02, 0.1905e-02)}),
    "stretched, mu 0.1": (0.1, (-1.0e-3, 1.5e-3), {
        0.04: (100.0, 100.0, 0.3146e-01, 0.1980e-02, 0.1980e-02),
        0.19: (100.0, 0.0, 0.3086e-01, 0.1905e-02, 0.1905e-02)}),
    "compressed, mu 10": (10.0, (-1.5e-3, 1.0e-3), {
        0.04: (0.0, 100.0, 0.3178e-01, 0.2020e-02, 0.2020e-02),
        0.19: (0.0, 100.0, 0.3236e-01, 0.2095e-02, 0.2095e-02)}),
    "stretched, mu 0": (0.0, (-1.0e-3, 1.5e-3), {
        0.04: (100.0, 0.0, 0.3146e-01, 0.1980e-02, 0.1980e-02),
        0.19: (100.0, 0.0, 0.3086e-01, 0.1905e-02, 0.1905e-02)}),
}
COLUMNS = ("C12%kelastu", "C15%stick", "C16ao2rpeq", "C19ho2rpeq", "C20hmeanoR")


def _lattice(folder, mu: float, rates: tuple[float, float], steps: int = 20):
    bench.write_lattice(folder, mu, steps=steps)
    p = folder / "input_dp3D"
    text = p.read_text()
    for old, new in (("epsxdot=-1.0000E-03", f"epsxdot={rates[0]:.4E}"),
                     ("epszdot=1.5000E-03", f"epszdot={rates[1]:.4E}")):
        assert old in text
        text = text.replace(old, new)
    p.write_text(text)
    return bench.run_lmp(folder)


def _rows_by_time(out) -> list[tuple[float, dict, dict]]:
    return [(t["C6time(s)"], t, z) for t, z in zip(bench.rows(out / "tstress"),
                                                   bench.rows(out / "zave"), strict=True)]


@pytest.mark.scene
@pytest.mark.parametrize("name", list(DP3D_LATTICE))
def test_the_lattice_statistics_are_dp3ds(name, tmp_path):
    """The percentages exactly, the means to 2e-3 (dp3D writes 4 digits), at 0.04 and 0.19 s;
    and the means against the law at the start: a = sqrt(R* delta) (Hertz), R* = R/2,
    delta = 2e-3 R, so a/(2R*) = sqrt(1e-3), delta/(2R*) = delta/R = 2e-3."""
    mu, rates, expected = DP3D_LATTICE[name]
    rows = _rows_by_time(_lattice(tmp_path / "case", mu, rates))
    _, _, first = rows[0]
    assert first["C16ao2rpeq"] == pytest.approx(math.sqrt(1e-3), rel=1e-3)
    assert first["C11ameanoR"] == pytest.approx(math.sqrt(1e-3), rel=1e-3)
    assert first["C19ho2rpeq"] == pytest.approx(2e-3, rel=1e-3)
    assert first["C20hmeanoR"] == pytest.approx(2e-3, rel=1e-3)
    for t, want in expected.items():
        _, _, z = min(rows, key=lambda r: abs(r[0] - t))
        got = [z[c] for c in COLUMNS]
        assert got[:2] == list(want[:2]), (t, got, want)
        assert got[2:] == pytest.approx(want[2:], rel=2e-3), (t, got, want)
        assert z["C17ao2rpeqcl0"] == z["C16ao2rpeq"] and z["C13%ktensile"] == 0.0


@pytest.mark.scene
def test_sliding_starts_when_dp3d_says(tmp_path):
    """At mu = 0.1 the stretched lattice's contacts stick to 0.06 s and slide from 0.07 s,
    as in dp3D (its rows at 0.06 and 0.07 s)."""
    rows = _rows_by_time(_lattice(tmp_path / "case", 0.1, (-1.0e-3, 1.5e-3), steps=10))
    stick = {round(t, 2): z["C15%stick"] for t, _, z in rows}
    assert stick[0.06] == 100.0 and stick[0.07] == 0.0


@pytest.mark.scene
def test_the_contacts_in_tension_are_counted(tmp_path):
    """JKR, work of adhesion 5 J/m2, the lattice stretched along z at 1.5e-2 /s: dp3D 3.6
    (2026-12-24) has its 16 contacts in tension from 0.11 to 0.13 s (C13%ktensile 100, ktens
    16 in its log, the mean pressure below 0) and none before; at 0.14 s there are no
    contacts. Here: 100 % on each row where the lattice pulls (p < 0, all contacts alike),
    0 where it pushes, and the log's ktens the contacts' number."""
    folder = tmp_path / "case"
    bench.write_lattice(folder, 10.0, steps=14)
    p = folder / "input_dp3D"
    text = p.read_text()
    for old, new in (("adhes(1,1)=0.0000E+00", "adhes(1,1)=0.5000E+01"),
                     ("epsxdot=-1.0000E-03", "epsxdot=0.0000E+00"),
                     ("epszdot=1.5000E-03", "epszdot=1.5000E-02")):
        assert old in text
        text = text.replace(old, new)
    p.write_text(text)
    out = bench.run_lmp(folder)
    rows = _rows_by_time(out)
    pulling = [t for t, ts, z in rows if ts["C9pmean"] < 0.0 and z["C5zaver"] > 0.0]
    assert pulling and min(pulling) == pytest.approx(0.11, abs=0.011)
    for t, ts, z in rows:
        if z["C5zaver"] > 0.0:
            assert z["C13%ktensile"] == (100.0 if ts["C9pmean"] < 0.0 else 0.0), t
    ktens = [int(line.split()[-1]) for line in (out / "log").read_text().splitlines()
             if line.startswith("kelastl")]
    assert max(ktens) == 16 and ktens[0] == 0


def test_the_objects_contacts_count_with_the_pairs():
    """contact_means from a record: the objects' tallies (NAME_N) add to the pairs'; with
    no contacts dp3D writes C15%stick 100 and the rest 0."""
    rec = {"n_contacts": 3, "contacts_1": 1, "contacts_2": 0, "elastic_unloading": 1,
           "elastic_unloading_1": 1, "tensile": 0, "tensile_1": 1, "sliding": 2,
           "sliding_1": 0, "sum_a_2rstar": 0.3, "sum_a_2rstar_1": 0.1,
           "sum_delta_2rstar": 0.03, "sum_delta_2rstar_1": 0.01, "sum_delta": 4e-6,
           "sum_delta_1": 2e-6, "mean_radius": 1e-4}
    m = contact_means(rec)
    assert m["C12%kelastu"] == pytest.approx(50.0)
    assert m["C13%ktensile"] == pytest.approx(25.0)
    assert m["C15%stick"] == pytest.approx(50.0)
    assert m["C16ao2rpeq"] == pytest.approx(0.1) and m["C17ao2rpeqcl0"] == m["C16ao2rpeq"]
    assert m["C19ho2rpeq"] == pytest.approx(0.01)
    assert m["C20hmeanoR"] == pytest.approx(1.5e-2)
    assert contact_means({"n_contacts": 0, "mean_radius": 1e-4}) == {"C15%stick": 100.0}
    assert "C15%stick" in zave_values({**rec, "density": 0.5, "epsx": 0, "epsy": 0,
                                       "epsz": 0, "z_mean": 0, "aoR": 0, "atoms": 4,
                                       "radius_deviation": 0, "density_geom": 0.5},
                                      type("K", (), {"material_one": True})())


@pytest.mark.scene
def test_a_sphere_between_two_cylinders_counts_their_radii(tmp_path):
    """A sphere (R = 0.1 mm) between two coaxial cylinders along z, overlapping the outer
    one (inside it, RC = 10 R) by 1e-3 R and the inner one (outside it) by 2e-3 R: the
    first zave row holds both contacts, each with the R* of the cylinder taken as a sphere of
    its radius, (1/R -+ 1/RC)^-1 (as dp3D 3.6's first row of the release's cylinder example
    does, to its 4 digits): a = sqrt(R* delta), C11 the mean a over R, C16 the mean a/(2R*),
    C19 the mean delta/(2R*), C20 the mean delta over R; to 1e-3."""
    from dp3d_cases import write_case

    from dp3d_lmp.translators.coordfile import CoordFile, CoordObject, ObjectKind, Particle

    r, rc_out = 0.1, 1.0
    rc_in = rc_out - 2 * r + 3e-3 * r
    deltas = (1e-3 * r, 2e-3 * r)
    rstars = (1 / (1 / r - 1 / rc_out), 1 / (1 / r + 1 / rc_in))
    cylinders = tuple(CoordObject(0, ObjectKind.CYLINDER, (0.0, 0.0, 1.0, rc),
                                  axis_point=(0.0, 0.0, 0.0)) for rc in (rc_out, rc_in))
    # four such spheres a quarter turn apart (LAMMPS's box shrink-wraps their extent)
    d = rc_out - r + deltas[0]
    coord = CoordFile(box=(-rc_out, -rc_out, -0.15, rc_out, rc_out, 0.15),
                      particles=tuple(Particle(1, "cu", x, y, 0.0, r) for x, y in
                                      ((d, 0.0), (0.0, d), (-d, 0.0), (0.0, -d))),
                      objects=cylinders)
    folder = write_case(tmp_path / "case", coord, {
        "# general key words:": "none",
        "# simulation termination:": "timestep>=2",
        "# plastic parameters (Pa for stress):":     # elastic: Hertz's a
            "sigy(1)=1.0000E+33\nsigy(0)=20.5E+33\nMstrain=0.0000E+00\nNvisco=0.0000E+00",
        "# writing output files:": "timestep=1",
        "# periodic conditions:": "0x0y1z",
        "# loading conditions (Pa for stress):":
            "epsxdot=0.0000E+00\nepsydot=0.0000E+00\nepszdot=-0.1000E-02"})
    import subprocess
    import sys
    from pathlib import Path
    exe = Path(sys.executable).parent / "dp3d-lmp"
    subprocess.run([str(exe), str(folder)], check=True, capture_output=True)
    first = bench.rows(folder / "output" / "zave")[0]
    a = [math.sqrt(rs * d) for rs, d in zip(rstars, deltas, strict=True)]
    assert first["C11ameanoR"] == pytest.approx(sum(a) / 2 / r, rel=1e-3)
    assert first["C16ao2rpeq"] == pytest.approx(
        sum(x / (2 * rs) for x, rs in zip(a, rstars, strict=True)) / 2, rel=1e-3)
    assert first["C19ho2rpeq"] == pytest.approx(
        sum(d / (2 * rs) for d, rs in zip(deltas, rstars, strict=True)) / 2, rel=1e-3)
    assert first["C20hmeanoR"] == pytest.approx(sum(deltas) / 2 / r, rel=1e-3)
    assert first["C7z12"] == 2.0
