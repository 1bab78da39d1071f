"""Bad values and unreachable terminations are said before a run, with the file, the line,
the keyword and what it takes (issue 17 d.4); a run whose terminations stop approaching
ends with a diagnosis."""

import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from dp3d_lmp.translators.coordfile import ObjectKind
from dp3d_lmp.translators.errors import Dp3dInputError
from dp3d_lmp.translators.input_dp3d import parse_input_dp3d, parse_input_text
from dp3d_lmp.translators.keywords import CLASSES, in_range, range_text
from dp3d_lmp.translators.termination import termination_warnings

ROOT = Path(__file__).resolve().parents[1]
EXAMPLE = ROOT / "examples" / "elastic_compaction"
BIN = Path(sys.executable).parent


def example_text() -> str:
    return (EXAMPLE / "input_dp3D").read_text()


def line_of(text: str, token: str) -> int:
    return next(k for k, ln in enumerate(text.splitlines(), start=1) if ln.strip() == token)


@pytest.mark.parametrize("valid, inside, outside", [
    ("> 0", [1e-30, 5.0], [0.0, -1.0]),
    (">= 0", [0.0, 3.0], [-1e-30]),
    ("!= 0", [-2.0, 2.0], [0.0]),
    ("[0, 1)", [0.0, 0.999], [1.0, -0.1]),
    ("(-1, 0.5)", [-0.99, 0.0, 0.499], [-1.0, 0.5]),
    ("(0, 180]", [180.0, 1.0], [0.0, 181.0]),
])
def test_ranges(valid, inside, outside):
    assert all(in_range(valid, v) for v in inside)
    assert not any(in_range(valid, v) for v in outside)
    assert in_range("", -1e300)


@pytest.mark.parametrize("old, new, message", [
    ("ro(1)=0.7890E-02", "ro(1)=-1.", "expected a value >= 0, found '-1.'"),
    ("safe_dt=0.1000E+00", "safe_dt=0.", "expected a value > 0, found '0.'"),
    ("safe_dt=0.1000E+00", "safe_dt=-0.1", "expected a value > 0"),
    ("upscale(1)=0.1000E+01", "upscale(1)=-1.", "expected a value >= 0"),
    ("frict(1,1)=0.", "frict(1,1)=-0.3", "'frict' in '# friction parameters:'"),
    ("adhes(1,1)=0.", "adhes(1,1)=-0.3", "expected a value >= 0"),
    ("damping=0.5000E-01", "damping=1.5", "expected a value in [0, 1), found '1.5'"),
    ("damping=0.5000E-01", "damping=-0.1", "expected a value in [0, 1)"),
    ("poisson(1)=0.3000E+00", "poisson(1)=0.6", "expected a value in (-1, 0.5)"),
    ("density=0.5000E-01", "timestep=0", "'timestep' in '# writing coordinate files:'"),
    ("density=0.2000E-02", "density=-0.002", "expected a value > 0"),
])
def test_a_value_out_of_range_names_its_line_keyword_and_range(old, new, message):
    text = example_text().replace(old, new, 1)
    with pytest.raises(Dp3dInputError) as err:
        parse_input_text(text, "input_dp3D")
    assert err.value.line == line_of(text, new)
    assert message in str(err.value)


def test_every_release_shaped_value_of_the_examples_is_in_range():
    """The bundled examples (dp3D 3.6 files) parse with the ranges on."""
    for path in sorted(ROOT.glob("examples/*/input_dp3D")):
        parse_input_dp3d(path)


def test_every_numeric_keyword_says_its_range_in_the_docs():
    doc = (ROOT / "docs" / "keywords.md").read_text()
    for c in CLASSES:
        for k in c.keywords:
            if k.valid:
                assert range_text(k.valid) in doc, (c.key, k.name)


def test_a_material_in_use_needs_a_density_and_a_modulus(tmp_path):
    """ro(1)=0 and E(1)=0 are in range (materials not used may give 0) but the particles of
    material 1 need them: the error names the keyword's line."""
    case = tmp_path / "c"
    shutil.copytree(EXAMPLE, case, ignore=shutil.ignore_patterns("output", "lammps"))
    p = case / "input_dp3D"
    for old, new, said in (("ro(1)=0.7890E-02", "ro(1)=0.", "ro(1) must be > 0"),
                           ("E(1)=0.2000E+12", "E(1)=0.", "E(1) must be defined and > 0")):
        text = example_text().replace(old, new)
        p.write_text(text)
        out = subprocess.run([str(BIN / "dp3d-lmp"), "translate", str(case)],
                             capture_output=True, text=True, timeout=120)
        assert out.returncode == 1 and "Traceback" not in out.stderr
        assert f"input_dp3D:{line_of(text, new)}: {said}" in out.stderr, out.stderr


def test_unreachable_terminations_are_warned():
    text = example_text()
    case = parse_input_text(text.replace("density>=0.6700E+00", "density>=1.5"))
    (w,) = termination_warnings(case, (-1e-4, -1e-4, -1e-4), False, 0.30)
    assert "density>=1.5 lies above 1" in w and w.startswith("WARNING: input_dp3D:37:")
    case = parse_input_text(text)
    (w,) = termination_warnings(case, (1e-4, 1e-4, 0.0), False, 0.30)
    assert "can never be reached: the box does not shrink" in w
    assert termination_warnings(case, (1e-4, 1e-4, 0.0), True, None) == []   # objects load
    assert termination_warnings(case, (-1e-4, 1e-4, 0.0), False, 0.30) == []
    (w,) = termination_warnings(case, (-1e-4, -1e-4, -1e-4), False, 0.70)
    assert "holds at the start (relative density 0.7000)" in w
    held = parse_input_text(text.replace("epszdot=-0.1000E-03", "epszdot=-0.1000E-03\n"
                                         "sigzz=-0.1000E+07"))
    assert termination_warnings(held, (1e-4, 1e-4, 0.0), False, 0.30) == []   # controlled
    shrink = parse_input_text(text.replace("density>=0.6700E+00", "density<=0.2"))
    (w,) = termination_warnings(shrink, (-1e-4, -1e-4, -1e-4), False, 0.30)
    assert "density<=0.2 can never be reached: the box only shrinks" in w


def test_a_termination_that_holds_at_the_start_is_warned_by_translate(tmp_path):
    """The translator measures the packing's starting density (0.30 here) itself."""
    case = tmp_path / "c"
    shutil.copytree(EXAMPLE, case, ignore=shutil.ignore_patterns("output", "lammps"))
    (case / "input_dp3D").write_text(example_text().replace("density>=0.6700E+00",
                                                            "density>=0.2500E+00"))
    out = subprocess.run([str(BIN / "dp3d-lmp"), "translate", str(case)],
                         capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr
    assert "density>=0.25 holds at the start (relative density 0.3000)" in out.stdout + out.stderr


def test_a_stress_target_opposite_to_its_rate_is_said():
    from dp3d_lmp.translators.termination import opposed_stress_targets

    text = example_text().replace("epszdot=-0.1000E-03", "epszdot=-0.1000E-03\nsigzz=0.1000E+07")
    case = parse_input_text(text)
    (w,) = opposed_stress_targets(case, case.strain_rates)
    assert w.startswith(f"WARNING: input_dp3D:{line_of(text, 'sigzz=0.1000E+07')}: sigzz=1e+06 "
                        "asks for tension while epszdot=-0.0001 compresses")
    same = parse_input_text(text.replace("sigzz=0.1000E+07", "sigzz=-0.1000E+07"))
    assert opposed_stress_targets(same, same.strain_rates) == []


@pytest.mark.scene
def test_a_run_that_cannot_reach_its_termination_stops_with_a_diagnosis(tmp_path):
    """An expanding box with density>=0.67: warned before the run, and stopped once no
    condition has come closer for 200000 steps (exit 3, the log says why)."""
    case = tmp_path / "c"
    shutil.copytree(EXAMPLE, case, ignore=shutil.ignore_patterns("output", "lammps"))
    text = re.sub(r"eps(.)dot=-0.1000E-03", r"eps\1dot=0.1000E-03", example_text())
    (case / "input_dp3D").write_text(text)
    out = subprocess.run([str(BIN / "dp3d-lmp"), str(case)], capture_output=True, text=True,
                         timeout=300)
    said = out.stdout + out.stderr
    assert out.returncode == 3 and "Traceback" not in said
    assert "density>=0.67 can never be reached" in (case / "output" / "warnings").read_text()
    log = (case / "output" / "log").read_text()
    assert re.search(r"RUN FAILED: stopped at step 2\d{5}: no termination condition came "
                     r"closer to its target during the last 2\d{5} steps", log), log[-600:]


def packing(centres, radius=0.05, objects=(), header=True):
    from dp3d_lmp.translators.coordfile import CoordFile, Particle

    parts = tuple(Particle(1, "cu", *c, radius) for c in centres)
    return CoordFile(box=(-0.5, -0.5, -0.5, 0.5, 0.5, 0.5), particles=parts,
                     objects=tuple(objects), path="pack",
                     column_header="mat type xcenter_mm" if header else None)


def test_coincident_centres_are_an_error_naming_both_lines():
    from dp3d_lmp.translators.packing_checks import check_coincident_centres

    check_coincident_centres(packing([(0, 0, 0), (0.1, 0, 0), (0.1, 0.1, 0)]))
    with pytest.raises(Dp3dInputError, match=r"particles 1 \(line 4\) and 3 \(line 6\) have "
                                             "the same centre"):
        check_coincident_centres(packing([(0.2, 0, 0), (0.1, 0, 0), (0.2, 0, 0)]))
    # a lattice: many equal x, none coincident
    lattice = [(x * 0.1, y * 0.1, z * 0.1) for x in range(4) for y in range(4) for z in range(4)]
    check_coincident_centres(packing(lattice))


def test_an_object_through_the_packing_is_an_error_and_a_deep_overlap_a_warning():
    from dp3d_lmp.translators.coordfile import CoordObject
    from dp3d_lmp.translators.packing_checks import check_objects

    top = CoordObject(0, "plane", (0.0, 0.0, 1.0, 0.3))       # z = 0.3, particles below
    assert check_objects(packing([(0, 0, 0), (0, 0, 0.2)], objects=[top])) == []
    (w,) = check_objects(packing([(0, 0, 0), (0, 0, 0.28)], objects=[top]))
    assert "overlap object 3 (plane) by more than 0.5 of their radius (particle 2, line 5" in w
    with pytest.raises(Dp3dInputError, match=r"particle 2 \(line 5\) has its centre beyond "
                                             r"object 3 \(plane"):
        check_objects(packing([(0, 0, 0), (0, 0, 0.35)], objects=[top]))
    wall = CoordObject(0, ObjectKind.CYLINDER, (0.0, 0.0, 1.0, 0.3), axis_point=(0.0, 0.0, 0.0))
    inside = [(0.1 * k, 0, 0) for k in range(-2, 3)]
    assert check_objects(packing(inside, objects=[wall])) == []
    with pytest.raises(Dp3dInputError, match="beyond object 7 \\(cylin"):
        check_objects(packing([*inside, (0.4, 0, 0)], objects=[wall]))


def test_a_centre_outside_the_periodic_box_is_warned():
    from dp3d_lmp.translators.packing_checks import outside_periodic_box

    assert outside_periodic_box(packing([(0.6, 0, 0)]), (False, True, True)) == []
    (w,) = outside_periodic_box(packing([(0, 0, 0), (0.6, 0, 0)]), (True, True, True))
    assert "outside the periodic box on x (particle 2, line 5: x = 0.6" in w


def test_a_histc_of_another_packing_is_refused(tmp_path):
    from dp3d_lmp.translators.histc import ContactHistory
    from dp3d_lmp.translators.packing_checks import check_history_overlaps

    p = packing([(0, 0, 0), (0.099, 0, 0), (0.45, 0, 0), (-0.45, 0, 0)])
    touching = ContactHistory(1, 2, (0.0, 0.0, 0.0), 0.001, 0, 0.001)
    across = ContactHistory(3, 4, (0.0, 0.0, 0.0), 0.0, 0, 0.0)        # periodic image
    assert check_history_overlaps(p, [touching, across], (True, True, True), "p_histc") == []
    # one contact in a hundred a step apart (dp3D writes a few so): a warning
    many = [touching] * 99 + [across]
    (w,) = check_history_overlaps(p, many, (False, True, True), "p_histc")
    assert "1 of 100 contacts have another overlap" in w and "contact 3-4" in w
    with pytest.raises(Dp3dInputError, match=r"contact 3-4 has the overlap 0 there, but the "
                                             r"coordinate file pack gives -0\.8"):
        check_history_overlaps(p, [touching, across], (False, True, True), "p_histc")


def test_invisible_characters_are_shown_and_long_tokens_cut():
    """Issue 17 d.5: a byte-order mark, a zero-width space or a control character is shown
    as its escape; a 200 kB token is cut, its length said."""
    with pytest.raises(Dp3dInputError) as err:
        parse_input_text("\ufeff" + example_text())
    assert "'\\ufeff'" in str(err.value) and err.value.line == 1
    text = example_text().replace("Hertz_Mindlin\n", "Hertz\u200b_Mindlin\n", 1)
    with pytest.raises(Dp3dInputError, match=r"unknown keyword 'Hertz\\u200b_Mindlin'"):
        parse_input_text(text)
    text = example_text().replace("Hertz_Mindlin\n", "Hertz\x07Mindlin\n", 1)
    with pytest.raises(Dp3dInputError, match=r"'Hertz\\x07Mindlin'"):
        parse_input_text(text)
    text = example_text().replace("Hertz_Mindlin\n", "H" * 200_000 + "\n", 1)
    with pytest.raises(Dp3dInputError) as err:
        parse_input_text(text)
    assert re.search(r"\.\.\.\[20000\d characters\]\.\.\.", str(err.value))  # its quotes too
    assert len(str(err.value)) < 600


def test_binary_files_and_a_file_for_a_folder_are_refused(tmp_path):
    case = tmp_path / "c"
    shutil.copytree(EXAMPLE, case, ignore=shutil.ignore_patterns("output", "lammps"))
    noise = bytes(range(256)) * 8

    def translate(*extra):
        return subprocess.run([str(BIN / "dp3d-lmp"), "translate", str(case), *extra],
                              capture_output=True, text=True, timeout=120)

    (case / "gas200_histc").write_bytes(noise)
    out = translate()
    assert out.returncode == 1 and "Traceback" not in out.stderr
    assert "gas200_histc:1: not a text file: it holds binary data" in out.stderr
    (case / "gas200_histc").unlink()
    (tmp_path / "a_file").write_text("")
    out = translate("-o", str(tmp_path / "a_file"))
    assert out.returncode == 1 and "is a file, not a folder" in out.stderr
    (case / "gas200").write_bytes(noise)
    out = translate()
    assert out.returncode == 1 and "gas200:1: not a text file" in out.stderr


def test_a_wall_on_a_periodic_axis_names_its_line(tmp_path):
    from dp3d_lmp.translators.coordfile import CoordObject, read_coord, write_coord

    case = tmp_path / "c"
    shutil.copytree(EXAMPLE, case, ignore=shutil.ignore_patterns("output", "lammps"))
    coord = read_coord(case / "gas200")
    top = CoordObject(1, "plane", (0.0, 0.0, 1.0, 0.34))
    import dataclasses

    (case / "gas200").unlink()
    write_coord(dataclasses.replace(coord, objects=(top,)), case / "gas200")
    line = next(k for k, ln in enumerate((case / "gas200").read_text().splitlines(), start=1)
                if ln.split()[1:2] == ["plane"])
    out = subprocess.run([str(BIN / "dp3d-lmp"), "translate", str(case)], capture_output=True,
                         text=True, timeout=120)
    assert out.returncode == 1, out.stdout + out.stderr
    assert f"gas200:{line}: object 201 (plane) is normal to z, which '# periodic " \
           "conditions:' (" in out.stderr, out.stderr


@pytest.mark.scene
def test_a_run_folder_with_non_ascii_characters_runs(tmp_path):
    """LAMMPS cannot read a non-ASCII path: it is given an ASCII link to the folder."""
    case = tmp_path / "cas_é"
    shutil.copytree(EXAMPLE, case, ignore=shutil.ignore_patterns("output", "lammps"))
    (case / "input_dp3D").write_text(example_text().replace("density>=0.6700E+00",
                                                            "density>=0.3100E+00"))
    out = subprocess.run([str(BIN / "dp3d-lmp"), str(case), "--out", str(tmp_path / "résultat")],
                         capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, out.stdout + out.stderr
    rows = (tmp_path / "résultat" / "tstress").read_text().splitlines()
    assert len(rows) > 2 and (tmp_path / "résultat" / "_coord0001").exists()


def test_an_output_folder_that_cannot_be_made_is_said_without_a_traceback(tmp_path):
    """A file-system condition (here a file where a folder of the path should be; a
    read-only folder gives the same path, exit 4): the reason, no traceback."""
    case = tmp_path / "c"
    shutil.copytree(EXAMPLE, case, ignore=shutil.ignore_patterns("output", "lammps"))
    (tmp_path / "a_file").write_text("")
    out = subprocess.run([str(BIN / "dp3d-lmp"), str(case), "--out",
                          str(tmp_path / "a_file" / "sub")], capture_output=True, text=True,
                         timeout=120)
    assert out.returncode == 4 and "Traceback" not in out.stdout + out.stderr
    assert "Not a directory" in out.stderr


def test_input_gas_values_name_their_line():
    """input_gas (guide 2.1) has ranges too: a box ratio of 0 names its line."""
    from test_gas import gas_text

    from dp3d_lmp.translators.gas import GAS_CLASSES

    text = gas_text(ratios=(1.0, 0.0, 1.0))
    with pytest.raises(Dp3dInputError) as err:
        parse_input_text(text, "input_gas", GAS_CLASSES)
    assert "expected a value > 0, found '0.0'" in str(err.value)
    assert err.value.line == line_of(text, "y=0.0")


def test_linear_elasticity_warns_that_dp3d_refuses_it(tmp_path):
    """dp3D 3.6 refuses linear_elasticity as obsolete and writes nothing (measured): the
    translation keeps it and says so."""
    from dp3d_lmp.case_io import load_case
    from dp3d_lmp.translators.lammps_input import translate

    _, coord = load_case(EXAMPLE)
    text = example_text()
    old = "# elasto_plasticity and jamming key words:"
    if old not in text:
        old = next(ln for ln in text.splitlines() if "jamming key words" in ln)
    lines = text.splitlines()
    k = lines.index(old)
    lines[k + 2 if lines[k + 1].startswith("#") else k + 1] = "linear_elasticity"
    notes = translate(parse_input_text("\n".join(lines) + "\n"), coord, tmp_path).notes
    assert any(n.startswith("WARNING") and "dp3D 3.6 refuses it as obsolete" in n
               for n in notes)


def test_a_rate_of_zero_before_the_loading_is_not_the_target_met():
    """epsvdot<=1e-10 (guide 2.2's gaz_to_pack): the first record's rate is 0, before the
    loading starts; the watch must follow the rate that then falls towards the target, not
    call the run stalled because it never came closer than that 0 (it did so, at step
    200100 of the example), and the density rising in the gas at the full rate is progress
    too (the rate only falls once the packing jams)."""
    from dp3d_lmp.progress import STALL_MIN_STEPS, StallWatch
    from dp3d_lmp.translators.input_dp3d import Condition

    cond = (Condition("epsvdot", "<=", 1e-10, 1),)
    watch = StallWatch(cond, {"timestep": 0, "epsvdot": 0.0, "density": 0.3})
    rate, density = 3e-4, 0.3
    for step in range(100, 4 * STALL_MIN_STEPS, 100):
        if step > 2 * STALL_MIN_STEPS:
            rate *= 0.9995                                  # the packing jams, slowly
        else:
            density += 1e-4                                 # the gas compacts at full rate
        assert watch.check({"timestep": step, "epsvdot": -rate, "density": density}) is None
    # and a rate that stops falling is still caught, after as long again as it fell
    stuck = 4 * STALL_MIN_STEPS
    said = None
    for step in range(stuck, stuck + 5 * STALL_MIN_STEPS, 100):
        said = said or watch.check({"timestep": step, "epsvdot": -rate, "density": density})
    assert said and "no termination condition came closer" in said
    # pressure>= in a gas: the pressure stays 0 while the density rises
    watch = StallWatch((Condition("pressure", ">=", 2e8, 1),),
                       {"timestep": 0, "pressure": 0.0, "density": 0.3})
    for step in range(100, 5 * STALL_MIN_STEPS, 100):
        rec = {"timestep": step, "pressure": 0.0, "density": 0.3 + 1e-7 * step}
        assert watch.check(rec) is None, step


@pytest.mark.parametrize("example, keyword, given, said", [
    # dp3D 3.6 gives byte-identical tstress with Nvisco=0. and 0.3 in the elasto_plasticity
    # mode, large_dens included (docs/contact_laws.md)
    ("closedie_compact", "Nvisco=", "0.3000E+00", "Nvisco=0.3 acts only in the viscoplasticity"),
    ("large_dens", "Nvisco=", "0.3000E+00", "Nvisco=0.3 acts only in the viscoplasticity"),
    # and byte-identical tstress and cstatus with adhes(1,1)=0. and 0.5 on the release's
    # large_dens case, over 1500 steps of loading and 1500 of unloading into tension
    ("large_dens", "adhes(1,1)=", "0.5000E+00", "work of adhesion (adhes > 0) changes nothing "
                                                "under large_dens"),
    # in the viscoplasticity mode, the same tstress with adhes(1,1)=0. and 10., and with
    # Mstrain 0., 0.5 and 1. (periodic chains of four, 2026-12-25, docs/contact_laws.md)
    ("closedie_viscoplast", "adhes(1,1)=", "0.1000E+02", "(adhes > 0) changes nothing in "
                                                         "the viscoplasticity mode"),
    ("closedie_viscoplast", "Mstrain=", "0.5000E+00", "Mstrain changes nothing in the "
                                                      "viscoplasticity mode"),
])
def test_what_changes_nothing_in_dp3d_changes_nothing_here(example, keyword, given, said,
                                                           tmp_path):
    """A keyword dp3D 3.6 ignores in this case: the same translation as without it, with a
    warning that says so."""
    from dp3d_lmp.case_io import translate_case

    out = {}
    for value in ("0.0000E+00", given):
        case = tmp_path / f"v{value}"
        shutil.copytree(ROOT / "examples" / example, case)
        text = (case / "input_dp3D").read_text()
        old = next(ln for ln in text.splitlines() if ln.startswith(keyword))
        (case / "input_dp3D").write_text(text.replace(old, f"{keyword}{value}", 1))
        tr = translate_case(case)
        out[value] = (tr.case_lmp.replace(str(case), "CASE"), tr.data, tr.extra_files,
                      [n for n in tr.notes if said in n])
    same, changed = out["0.0000E+00"], out[given]
    assert changed[:3] == same[:3]
    assert same[3] == [] and len(changed[3]) == 1


@pytest.mark.parametrize("keyword", ["rot_elast_only"])
def test_a_guide_keyword_dp3d_refuses_runs_with_a_warning(keyword, tmp_path):
    """dp3D 3.6 refuses rot_elast_only ("not correct or obsolete", in the elasto_plasticity
    and viscoplasticity modes alike; measured 2026-12-25 on a chain of four): dp3d-lmp keeps
    the guide's meaning and says that dp3D would not run the file."""
    from dp3d_lmp.case_io import translate_case

    case = tmp_path / "case"
    shutil.copytree(ROOT / "examples" / "closedie_compact", case)
    p = case / "input_dp3D"
    text = p.read_text()
    lines = text.splitlines()
    k = next(i for i, ln in enumerate(lines) if ln.startswith("# general key words:"))
    j = next(i for i in range(k + 1, len(lines)) if not lines[i].startswith("#"))
    lines[j] = keyword
    p.write_text("\n".join(lines) + "\n")
    tr = translate_case(case)
    assert any(f"{keyword} runs here" in n and "will not run in dp3D" in n for n in tr.notes)
    assert f"{keyword} yes" in tr.case_lmp
