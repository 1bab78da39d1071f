"""A case from input_dp3D to dp3D outputs: dp3d-lmp, lmp -in, 2 MPI ranks, dumps."""

import shutil
import subprocess
import sys
from pathlib import Path

import pytest
from conftest import assert_halted_at, read_histc_rows, read_rows

from dp3d_lmp.dumps import dumps_to_coords, read_dump
from dp3d_lmp.translators.coordfile import read_coord

BIN = Path(sys.executable).parent
TARGET_DENSITY = 0.67   # the example's 'density>=0.6700E+00'


def run(args, cwd=None, timeout=600):
    out = subprocess.run(args, capture_output=True, text=True, cwd=cwd, timeout=timeout)
    return out.returncode, out.stdout + out.stderr


def table(path):
    return read_rows(path)


@pytest.mark.scene
def test_end_to_end(example_copy, tmp_path):
    before = {p.name: p.read_bytes() for p in example_copy.iterdir()}
    rc, text = run([str(BIN / "dp3d-lmp"), str(example_copy)])
    assert rc == 0, text
    out = example_copy / "output"
    assert f"dp3D outputs (log, tstress, zave, _coordNNNN) are in {out}" in text
    rows = table(out / "tstress")
    dens = [r["density"] for r in rows]
    assert dens[0] == pytest.approx(0.30, abs=1e-3)
    assert dens[-1] >= TARGET_DENSITY and dens[-1] < TARGET_DENSITY + 0.001
    assert all(b >= a for a, b in zip(dens[:-1], dens[1:], strict=True))           # compaction
    # schedule: one row per 0.002 of density (the last row is the termination)
    steps = [b - a for a, b in zip(dens[:-2], dens[1:-1], strict=True)]
    assert min(steps) >= 0.002 * (1 - 1e-6) and max(steps) < 0.0025
    # a frictionless Hertz packing is loose (p = 0) in the gas, stressed past jamming
    assert rows[0]["pressure"] == 0.0 and rows[-1]["pressure"] > 1e7
    # quasi-static at the end: normalised kinetic energy (eq. 24) small (measured 1e-9 to
    # 1.5e-6: rearrangements change it by decades when the packing changes at its rounding)
    assert 0.0 < rows[-1]["ekin_norm"] <= 1e-5
    zave = table(out / "zave")
    assert zave[-1]["z_mean"] > 6.0                               # isostatic Z = 6 for frictionless
    coords = sorted(out.glob("_coord*"))
    assert len(coords) >= 7
    last = read_coord(coords[-1])
    vol = 1.0
    for a in range(3):
        vol *= last.box[a + 3] - last.box[a]
    solid = sum(4.0 / 3.0 * 3.141592653589793 * p.radius ** 3 for p in last.particles)
    assert solid / vol == pytest.approx(dens[-1], rel=1e-9)
    assert sum(p.tagged for p in last.particles) == 2            # flags carried over
    assert "simulation terminated" in (out / "log").read_text()
    # inputs are never written to
    assert {p.name: p.read_bytes() for p in example_copy.iterdir() if p.name != "output"} == before
    # an existing output is refused without --overwrite
    rc, text = run([str(BIN / "dp3d-lmp"), str(example_copy)])
    assert rc == 1 and "is not empty; use --overwrite" in text and "Traceback" not in text


@pytest.mark.scene
def test_lmp_in_follows_the_same_trajectory(example_copy, tmp_path):
    """The translated folder travels: moved elsewhere after translation, with the case's
    own files gone, 'lmp -in in.dp3d' run inside it ends where dp3d-lmp does, and its
    dumps become _coord files with the case's labels and flags (from the folder's copy of
    the coordinate file)."""
    rc, text = run([str(BIN / "dp3d-lmp"), str(example_copy), "--out", str(tmp_path / "o")])
    assert rc == 0, text
    final_driver = table(tmp_path / "o" / "tstress")[-1]
    rc, text = run([str(BIN / "dp3d-lmp"), "translate", str(example_copy), "-o",
                    str(tmp_path / "t")])
    assert rc == 0, text
    original = read_coord(example_copy / "gas200")
    moved = tmp_path / "elsewhere" / "run"
    moved.parent.mkdir()
    shutil.move(tmp_path / "t", moved)
    shutil.rmtree(example_copy)
    rc, text = run([str(BIN / "lmp"), "-in", "in.dp3d", "-log", str(tmp_path / "lmp.log")],
                   cwd=moved)
    assert rc == 0, text
    log = (tmp_path / "lmp.log").read_text()
    line = [x for x in log.splitlines() if x.startswith("dp3d: terminated at step")][-1]
    assert int(line.split()[4]) == int(final_driver["timestep"])
    # one run and one summary, not a block per chunk of the driver's
    assert log.count("Loop time") == 3 and log.count("MPI task timing breakdown") == 1
    assert float(line.split()[-1]) == pytest.approx(final_driver["density"], rel=1e-12)
    # dumps back to _coord files: positions and radii to the printed precision
    dumps = sorted((moved / "dumps").glob("coord.*.lammpsdump"))
    # one numbered sequence for OVITO's wildcard, the last step's dump in it
    assert (moved / "dumps" / f"coord.{int(final_driver['timestep'])}.lammpsdump") in dumps
    written = dumps_to_coords(dumps, tmp_path / "coords")
    assert len(written) == len(dumps)
    frame = read_dump(moved / "dumps" / "coord.0.lammpsdump")[0]
    # the dump names each particle's dp3D material (LAMMPS type = material + 1), in a
    # number column and as the element name OVITO gives the type
    assert frame.columns["material"] == [t - 1 for t in frame.columns["type"]]
    rows = (moved / "dumps" / "coord.0.lammpsdump").read_text().splitlines()
    assert rows[8].split()[2:] == ["id", "type", "element", "material", "x", "y", "z",
                                   "radius"]
    assert {r.split()[2] for r in rows[9:]} == {f"material_{int(m)}"
                                                for m in frame.columns["material"]}
    first = read_coord(written[0])
    ids = [int(v) for v in frame.columns["id"]]
    for k, i in enumerate(ids):
        p, q = first.particles[i - 1], original.particles[i - 1]
        assert p.x * 1e-3 == pytest.approx(frame.columns["x"][k], rel=1e-11, abs=1e-18)  # mm
        assert p.radius == pytest.approx(q.radius, rel=1e-11)
        assert p.tagged == q.tagged and p.label == q.label
    assert any(q.tagged for q in original.particles)      # the flags were there to lose


@pytest.mark.scene
def test_two_mpi_ranks(example_copy, tmp_path):
    mpirun = BIN / "mpirun"
    if not mpirun.exists():
        pytest.skip("the mpich wheel's mpirun is missing")
    rc, text = run([str(mpirun), "-np", "2", str(BIN / "dp3d-lmp"), str(example_copy), "--out",
                    str(tmp_path / "o2")])
    assert rc == 0, text
    assert text.count("done at step") == 1                       # rank 0 alone speaks
    rows = table(tmp_path / "o2" / "tstress")
    assert_halted_at(rows, TARGET_DENSITY)
    assert "MPI ranks: 2" in (tmp_path / "o2" / "log").read_text()
    # from another folder, naming the run folder with -var dp3d_dir (the input's comment)
    rc, text = run([str(mpirun), "-np", "2", str(BIN / "lmp"), "-var", "dp3d_dir", "o2/lammps",
                    "-in", "o2/lammps/in.dp3d", "-log", str(tmp_path / "lmp2.log")],
                   cwd=tmp_path)
    assert rc == 0, text
    assert "with 2 MPI tasks" in (tmp_path / "lmp2.log").read_text()


def test_not_supported_yet_is_said(tmp_path):
    src = Path(__file__).resolve().parents[1] / "examples" / "sinter_grain_growth"
    case = tmp_path / "c"
    shutil.copytree(src, case)
    shutil.copy(Path(__file__).resolve().parents[1] / "examples" / "elastic_compaction" /
                "gas200", case / "p4000dens59R021n035")
    rc, text = run([str(BIN / "dp3d-lmp"), "translate", str(case)])
    assert rc == 1 and "Traceback" not in text
    assert "not supported yet: Mob0(1)=0.01 in '# mobility activation energy:'" in text
    assert "input_dp3D:120:" in text


def test_missing_coordinate_file(tmp_path):
    src = Path(__file__).resolve().parents[1] / "examples" / "gaz_to_pack"
    shutil.copytree(src, tmp_path / "g")
    (tmp_path / "g" / "lognorm_400init").unlink()
    rc, text = run([str(BIN / "dp3d-lmp"), str(tmp_path / "g")])
    assert rc == 1 and "Traceback" not in text
    assert "coordinate file 'lognorm_400init' named under '# coordinate file:' not found" in text


def test_friction_and_adhesion_translate_to_the_pair(example_copy, tmp_path):
    p = example_copy / "input_dp3D"
    p.write_text(p.read_text().replace("frict(1,1)=0.", "frict(1,1)=0.3")
                 .replace("adhes(1,1)=0.", "adhes(1,1)=0.2"))
    rc, text = run([str(BIN / "dp3d-lmp"), "translate", str(example_copy), "-o",
                    str(tmp_path / "t")])
    assert rc == 0, text
    lmp = (tmp_path / "t" / "case.lmp").read_text()
    gstar = 2.0e11 / (4.0 * (2.0 - 0.3) * (1.0 + 0.3))
    assert f"pair_coeff 2 2 hertz 1.0989010989e+11 dmt 2.0000000000e-01 mindlin {gstar:.10e} " \
           "3.0000000000e-01" in lmp
    assert "pair_style dp3d affine yes particle_stress yes" in lmp


def test_frictionless_scene_pays_for_no_friction(example_copy, tmp_path):
    rc, text = run([str(BIN / "dp3d-lmp"), "translate", str(example_copy), "-o",
                    str(tmp_path / "t")])
    assert rc == 0, text
    lmp = (tmp_path / "t" / "case.lmp").read_text()
    code = [line for line in lmp.splitlines() if not line.startswith("#")]
    assert "pair_style dp3d particle_stress yes" in code   # no affine slip correction
    for word in ("mindlin", "coulomb", "shear", "dmt", "jkr", "voronoi", "bond"):
        assert all(word not in line for line in code), word


@pytest.mark.scene
def test_dp3d_stress_signs(example_copy, tmp_path):
    """In compaction dp3D's stresses are negative (tension positive), pressure positive."""
    rc, text = run([str(BIN / "dp3d-lmp"), str(example_copy), "--out", str(tmp_path / "o")])
    assert rc == 0, text
    last = table(tmp_path / "o" / "tstress")[-1]
    assert last["sig_xx"] < 0 and last["sig_yy"] < 0 and last["sig_zz"] < 0
    assert last["pressure"] == pytest.approx(-(last["sig_xx"] + last["sig_yy"] + last["sig_zz"])
                                             / 3.0, rel=1e-9)
    assert last["eps_xx"] < 0


def test_blow_up_stops_with_a_diagnosis(example_copy, tmp_path):
    p = example_copy / "input_dp3D"
    p.write_text(p.read_text().replace("damping=0.5000E-01", "damping=0.5000E-01\nfixed_dt=5."))
    rc, text = run([str(BIN / "dp3d-lmp"), str(example_copy), "--out", str(tmp_path / "o")])
    assert rc == 3 and "Traceback" not in text
    assert "Lost atoms" in text and "time step is too large" in text
    # the diagnosis names what set the time step: fixed_dt here, not safe_dt
    assert "check fixed_dt=5 s" in text and "safe_dt does not act" in text
    assert "RUN FAILED" in (tmp_path / "o" / "log").read_text()


@pytest.mark.scene
def test_warnings_cstatus_and_length_unit(example_copy, tmp_path):
    """A packing written in metres without a column header (dp3d-lmp's older files) runs
    with --length-unit m as the same powder: the same density path, and its _coord files
    come back in metres, in the older layout (docs/units.md)."""
    import dataclasses

    from dp3d_lmp.translators.coordfile import write_coord

    p = example_copy / "input_dp3D"
    p.write_text(p.read_text().replace("Hertz_Mindlin\n", "Hertz_Mindlin\nCoulomb\n"))
    mm = read_coord(example_copy / "gas200")
    metres = dataclasses.replace(
        mm, box=tuple(v * 1e-3 for v in mm.box), column_header=None, mean_radius=None,
        particles=tuple(dataclasses.replace(q, x=q.x * 1e-3, y=q.y * 1e-3, z=q.z * 1e-3,
                                            radius=q.radius * 1e-3, extra=())
                        for q in mm.particles))
    write_coord(metres, example_copy / "gas200", overwrite=True)
    rc, text = run([str(BIN / "dp3d-lmp"), str(example_copy), "--out", str(tmp_path / "o"),
                    "--length-unit", "m"])
    assert rc == 0, text
    out = tmp_path / "o"
    warnings = (out / "warnings").read_text()
    assert "'# friction model:' takes one keyword; 'Coulomb' replaces the earlier one" in warnings
    assert "(length unit m)" in (out / "log").read_text()
    zave, cstatus = table(out / "zave"), table(out / "cstatus")
    assert [r["hertzian"] for r in cstatus] == [r["n_contacts"] for r in zave]
    assert_halted_at(table(out / "tstress"), TARGET_DENSITY)
    first = read_coord(sorted(out.glob("_coord*"))[0])
    assert first.column_header is None                                  # the older layout
    assert first.computed_mean_radius() == pytest.approx(50e-6, rel=0.01)   # in metres
    # read in mm, dp3D's unit, the same file is a powder of 50 nm: the log warns
    rc, text = run([str(BIN / "dp3d-lmp"), "translate", str(example_copy), "-o",
                    str(tmp_path / "t")])
    assert rc == 0 and "below 1 microm" in text and "--length-unit m" in text


@pytest.mark.scene
def test_contact_history_file(example_copy, tmp_path):
    """'end' under '# writing contact history files:' writes _NNNN_histc (guide 5.10):
    every contact once, with N, and the accumulated tangential displacement of eq. (4)
    (mm) as its Mindlin history."""
    p = example_copy / "input_dp3D"
    p.write_text(p.read_text().replace("frict(1,1)=0.", "frict(1,1)=0.3")
                 .replace("# density= epsilon= pressure= aoR= time= timestep= none end\nnone",
                          "# density= epsilon= pressure= aoR= time= timestep= none end\nend"))
    rc, text = run([str(BIN / "dp3d-lmp"), str(example_copy), "--out", str(tmp_path / "o")])
    assert rc == 0, text
    out = tmp_path / "o"
    last_coord = sorted(out.glob("_coord*"))[-1].name
    histc = out / f"_{last_coord[-4:]}_histc"
    # dp3D 3.6's layout (its 41 columns, forces in uN, compression negative), then ours
    named = read_histc_rows(histc)
    head = list(named[0])
    assert head[:3] == ["C1_idpt", "C2_jdpt", "C3_snap"] and head[40] == "C41cstatus"
    assert head[41:] == ["delta(mm)", "a(mm)", "N(N)", "h_x(mm)", "h_y(mm)", "h_z(mm)",
                         "delta_max(mm)", "plastic"]
    for r in named:
        assert r["C4_indent"] == pytest.approx(r["delta(mm)"], rel=1e-6)
        assert r["C21_Ncon"] == pytest.approx(-1e6 * r["N(N)"], rel=1e-6)
        assert r["C7_deltax_x"] == pytest.approx(r["h_x(mm)"], rel=1e-6, abs=1e-12)
        assert r["C41cstatus"] == "hertzian" and r["C5_h1"] == 0.0
    rows = [[r["C1_idpt"], r["C2_jdpt"], *(r[k] for k in head[41:])] for r in named]
    n = len(rows)
    assert n == table(out / "zave")[-1]["n_contacts"] > 0
    assert f"{histc.name} ({n} contacts, friction model Hertz_Mindlin" in (
        out / "log").read_text()
    pairs = {(int(r[0]), int(r[1])) for r in rows}
    assert len(pairs) == n and all(i < j for i, j in pairs)
    radius = [q.radius for q in read_coord(example_copy / "gas200").particles]
    for r in rows:
        delta, a, force = r[2], r[3], r[4]
        ri, rj = radius[int(r[0]) - 1], radius[int(r[1]) - 1]
        assert delta > 0 and force > 0
        assert a == pytest.approx((ri * rj / (ri + rj) * delta) ** 0.5, rel=1e-9)   # eq. (3)
        h = (r[5] ** 2 + r[6] ** 2 + r[7] ** 2) ** 0.5
        assert h < 0.1 * (ri + rj)                 # a slip, not a length of the packing
    assert any(r[5] or r[6] or r[7] for r in rows)     # the contacts have slipped
    # a _histc beside the coordinate file of the same step is read back (guide 2.5)...
    (example_copy / "restart").write_text((out / last_coord).read_text())
    (example_copy / "restart_histc").write_text(histc.read_text())
    p.write_text(p.read_text().replace("\ngas200\n", "\nrestart\n"))
    rc, text = run([str(BIN / "dp3d-lmp"), "translate", str(example_copy), "-o",
                    str(tmp_path / "t")])
    assert rc == 0 and f"contact history: {n} contacts from" in text
    lmp_in = (tmp_path / "t" / "case.lmp").read_text()
    assert "history_file ${dp3d_dir}/contact_history.si" in lmp_in
    si = (tmp_path / "t" / "contact_history.si").read_text().splitlines()[1:]
    assert float(si[0].split()[2]) == pytest.approx(rows[0][5] * 1e-3, rel=1e-11)   # h in m
    # ...and one beside another step's coordinate file is refused
    (example_copy / "gas200_histc").write_text(histc.read_text())
    p.write_text(p.read_text().replace("\nrestart\n", "\ngas200\n"))
    rc, text = run([str(BIN / "dp3d-lmp"), "translate", str(example_copy), "-o",
                    str(tmp_path / "t2")])
    assert rc == 1 and "this _histc was not written with this packing" in text


@pytest.mark.scene
def test_tag_and_spy_files(example_copy, tmp_path):
    """_tagNNNNNN_MMMMMM for contacts between tagged particles, _spyNNNNNN for spied ones
    (guide 5.12-5.13), written at the output increments."""
    import dataclasses
    import math

    from dp3d_lmp.packing import coordination
    from dp3d_lmp.translators.coordfile import format_coord

    c = read_coord(example_copy / "gas200")
    parts = tuple(dataclasses.replace(p, tagged=k < 40, spied=k == 2)
                  for k, p in enumerate(c.particles))
    (example_copy / "gas200").write_text(format_coord(dataclasses.replace(c, particles=parts)))
    rc, text = run([str(BIN / "dp3d-lmp"), str(example_copy), "--out", str(tmp_path / "o")])
    assert rc == 0, text
    out = tmp_path / "o"
    tags = sorted(out.glob("_tag*"))
    assert tags
    mm = 1e-3                  # _tag lengths are in the coordinate file's unit, mm
    radius = [p.radius * mm for p in parts]
    estar = 2.0e11 / (2 * (1 - 0.3 ** 2))
    for f in tags:
        i, j = map(int, f.name[4:].split("_"))      # dp3D 3.6's _tag0000012_0000034
        assert i < j <= 40
        row = table(f)[-1]
        rstar = radius[i - 1] * radius[j - 1] / (radius[i - 1] + radius[j - 1])
        d = row["indentation"] * mm
        assert row["force_n"] == pytest.approx(4 / 3 * estar * math.sqrt(rstar) * d ** 1.5,
                                               rel=1e-9)             # eq. (1)
        assert row["contact_radius"] * mm == pytest.approx(math.sqrt(rstar * d), rel=1e-9)
        assert row["status"] == 0                                     # hertzian
    spy = table(out / "_spy0000003")
    last = read_coord(sorted(out.glob("_coord*"))[-1])
    assert spy[-1]["x"] == pytest.approx(last.particles[2].x, rel=1e-9)
    assert spy[-1]["coordination"] == coordination(last)[2]
    assert spy[-1]["timestep"] == table(out / "tstress")[-1]["timestep"]
    # its stress is its _coord row's, as dp3D 3.6 writes both (measured 2026-12-24: the
    # release's closedie_compact with a spied particle, equal to the printed digits at four
    # densities); here both at the last step, which has a _coord
    for a in ("xx", "yy", "zz"):
        assert spy[-1][f"sig{a}(MPa)"] == pytest.approx(last.column(f"sig{a}_MPa")[2],
                                                         rel=1e-3, abs=1e-6)
    assert spy[-1]["sigzz(MPa)"] < 0.0          # compressed


def test_output_path_with_a_space_is_refused(example_copy, tmp_path):
    out = tmp_path / "my runs" / "o"
    rc, text = run([str(BIN / "dp3d-lmp"), str(example_copy), "--out", str(out)])
    assert rc == 1 and "Traceback" not in text
    assert "has a space in its path" in text and not out.exists()


def test_large_dens_in_the_jamming_mode_is_refused(example_copy, tmp_path):
    """large_dens is a plastic law (guide 2.7): in the jamming mode it is a clear error
    (its missing coefficients: tests/test_large_dens.py)."""
    p = example_copy / "input_dp3D"
    text = p.read_text()
    assert "# general key words:" in text
    lines = text.splitlines()
    k = next(i for i, line in enumerate(lines) if line.startswith("# general key words:"))
    j = next(i for i in range(k + 1, len(lines)) if not lines[i].startswith("#"))
    lines[j] = "large_dens"
    p.write_text("\n".join(lines) + "\n")
    rc, text = run([str(BIN / "dp3d-lmp"), "translate", str(example_copy), "-o",
                    str(tmp_path / "t")])
    assert rc == 1 and "Traceback" not in text
    assert "large_dens acts in the elasto_plasticity or viscoplasticity mode" in text
