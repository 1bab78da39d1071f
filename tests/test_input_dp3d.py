"""The input_dp3D parser on the guide's examples and on broken inputs."""

from pathlib import Path

import pytest

from dp3d_lmp.translators.errors import Dp3dInputError
from dp3d_lmp.translators.input_dp3d import parse_input_dp3d, parse_input_text

EXAMPLES = Path(__file__).resolve().parents[1] / "examples"
GUIDE_EXAMPLES = sorted(p.parent.name for p in EXAMPLES.glob("*/input_dp3D")
                        if p.parent.name != "elastic_compaction")


def test_all_guide_examples_are_transcribed():
    # sixteen transcribed from the guide's listings, and fiber (2.13), whose input the guide
    # describes without listing it, written from that description (examples/fiber/README.md)
    assert len(GUIDE_EXAMPLES) == 17 and "fiber" in GUIDE_EXAMPLES


@pytest.mark.parametrize("name", GUIDE_EXAMPLES)
def test_guide_example_parses(name):
    case = parse_input_dp3d(EXAMPLES / name / "input_dp3D")
    assert case.mode in ("jamming", "elasto_plasticity", "viscoplasticity", "sintering")
    assert case.termination, "every example has a termination criterion"
    assert not case.warnings


def ex(name):
    return parse_input_dp3d(EXAMPLES / name / "input_dp3D")


def test_gaz_to_pack_values():
    c = ex("gaz_to_pack")
    assert c.coordinate_file == "lognorm_400init"
    assert c.mode == "jamming"
    assert c.flags("friction model") == ("Hertz_Mindlin",)
    assert c.flags("adhesion model") == ("DMT",)
    assert [(t.name, t.op, t.value) for t in c.termination] == [("epsvdot", "<=", 1.0e-10)]
    assert c.strain_rates == (-1.0e-4, -1.0e-4, -1.0e-4)
    # a stress and the strain rates that help its controller, in one class
    assert c.value("loading conditions", "pressure") == 2.0e4
    assert c.material_values("elastic parameters", "E") == {1: 2.0e10}
    assert c.schedule("writing output files") == ("density", 1.0e-4)
    assert c.schedule("writing contact history files") == ("end", None)


def test_closedie_and_composite_values():
    c = ex("closedie_compact")
    assert c.coordinate_file == "p400p6365ur"
    assert c.flags("friction model") == ("shear",)
    assert c.material_values("plastic parameters", "sigy") == {1: 4.0e8}
    assert c.material_values("density", "ro") == {1: 8.706e-3}
    k = ex("composite")
    assert k.pair_values("work of adhesion parameters", "adhes")[(2, 2)] == 20.0
    assert k.pair_values("friction parameters", "frict") == {(1, 1): 0.1, (1, 2): 0.1,
                                                             (2, 2): 0.05}
    assert [(t.name, t.op, t.value) for t in k.termination] == [("pressure", ">=", 2.0e8)]


def test_pair_indices_are_symmetric():
    c = ex("cylinder")          # gives frict(0,1)
    assert c.pair_values("friction parameters", "frict")[(0, 1)] == 0.6
    c2 = parse_input_text("# coordinate file:\nf\n# mode key word:\njamming\n"
                          "# simulation termination:\ndensity>=0.6\n"
                          "# friction parameters:\nfrict(2,1)=0.4\n")
    assert c2.pair_values("friction parameters", "frict") == {(1, 2): 0.4}


def test_periodic_and_affine_tokens_mean_different_things():
    c = ex("cylinder")
    assert c.periodic == (False, False, True)
    assert c.affine == (True, True, True)


def test_several_keywords_in_one_class_and_fortran_reals():
    c = ex("large_dens")
    assert set(c.flags("general key words")) == {"no_rotation", "stress_ref"}
    assert c.value("general key words", "large_dens") == 1.0
    assert c.material_values("plastic parameters", "sigy")[0] == 20.5e33
    assert c.pair_values("friction parameters", "frict")[(1, 1)] == 0.3     # '.3'
    assert c.value("numerical parameters", "fixed_dt") == 0.05
    t = ex("thermal_shock")
    assert t.material_values("bond stiffnesses", "K_N")[0] == 1810.0e9
    assert t.material_values("thermal expansion", "T_thermal") == {1: 31.11e-6}


def test_repeated_particle_lines():
    c = ex("buckling")
    (block,) = c.all_blocks("imposed disp. rotation force on part i")
    assert [(n, i, v) for n, i, v, _ in block.particles] == [
        ("deltax", 544, 0.0), ("deltax", 608, 0.0), ("deltax", 16361, 0.0),
        ("deltax", 16443, 0.0)]
    assert [(t.name, t.value) for t in c.termination] == [("epsilon", 0.3)]  # 'epsilon>= 0.3'


def test_repeated_temperature_stages():
    c = ex("sinter_ramp_temperature")
    stages = [(s.values["T_init"].value, s.values["T_final"].value, s.values["time"].value)
              for s in c.stages()]
    assert stages == [(300.0, 1100.0, 600.0), (1100.0, 1100.0, 600.0), (1100.0, 900.0, 1000.0)]
    assert c.pair_values("alpha parameter for sintering", "alpha") == {(1, 1): 4.5}


def test_sintering_values():
    c = ex("sinter_velocity")
    assert c.flags("sintering model") == ("Parhami_Mc_Meeking",)
    assert c.pair_values("diffusion parameter", "DeltabD0b") == {(1, 1): 5.12e-15}
    assert c.pair_values("diffusion parameter", "Qb") == {(1, 1): 105.0}
    assert c.value("sintering material", "materials") == (1,)
    g = ex("sinter_grain_growth")
    assert g.material_values("mobility activation energy", "Mob0") == {1: 0.01}
    assert g.periodic == (True, True, True)


def test_bonds_and_controls():
    c = ex("crushing")
    assert c.flags("bond key words") == ("large_bonds_full", "beam")
    assert c.value("bond key words", "psi_bar") == 0.0
    assert [(t.name, t.op) for t in c.termination] == [("epsilon", ">="), ("fracture", "=")]
    assert c.value("control of strain-rates for quasi-static conditions", "kin_energy") == 1e-8
    v = ex("closedie_viscoplast")
    assert v.value("plastic parameters", "Mstrain") == 0.5
    assert v.value("plastic parameters", "Nvisco") == 0.3


BASE = "# coordinate file:\nf\n# mode key word:\njamming\n# simulation termination:\ndensity>=0.6\n"


@pytest.mark.parametrize("text,message", [
    (BASE + "# numerical parameters:\nsafe_dt=abc\n",
     "input_dp3D:8: keyword 'safe_dt' in '# numerical parameters:': expected a real number"),
    (BASE + "# numerical parameters:\nsafe_dtt=0.1\n",
     "input_dp3D:8: unknown keyword 'safe_dtt=0.1' in class '# numerical parameters:'; "
     "did you mean 'safe_dt'?"),
    (BASE + "# friction model:\nHertz_Mindlinn\n", "did you mean 'Hertz_Mindlin'?"),
    (BASE + "# elastic parameters:\nE(12)=1.E+09\n",
     "input_dp3D:8: 'E(12)=1.E+09': expected a material index 0-9, found '12'"),
    (BASE + "# elastic parameters:\nE=1.E+09\n", "expected E(i)=value with i in 0-9"),
    (BASE + "# friction parameters:\nfrict(1)=0.3\n", "expected frict(i,j)=value"),
    (BASE + "# elastic parameters:\nE(1)=NaN\n", "'NaN' is not a number"),
    (BASE + "# periodic conditions:\n1x1y2z\n", "expects one of 1x1y1z"),
    (BASE + "# loading condition:\nepszdot=1.\n",
     "input_dp3D:7: unknown keyword class '# loading condition:'"),
    (BASE.replace("density>=0.6", "epsvdot>=0.6"), "expected epsvdot<=value"),
    ("jamming\n", "'jamming' comes after the file's start with no '# name:' line"),
    ("# mode key word:\njamming\n# simulation termination:\ndensity>=0.6\n",
     "required keyword class '# coordinate file:' is missing"),
    (BASE + "# imposed disp. (i,m/s), rotation (i,0.), force (i,N/s) on part i:\n"
     "deltax=0,1.\n", "expected a particle number >= 1"),
    (BASE + "# general key words:\nno_rotation=1\n", "keyword 'no_rotation' takes no value"),
])
def test_broken_inputs(text, message):
    with pytest.raises(Dp3dInputError) as err:
        parse_input_text(text, "input_dp3D")
    assert message in str(err.value)


def test_missing_file():
    with pytest.raises(Dp3dInputError, match="input_dp3D file not found"):
        parse_input_dp3d("/nonexistent/input_dp3D")


def test_case_is_immutable():
    c = ex("gaz_to_pack")
    with pytest.raises(AttributeError):
        c.path = "x"  # type: ignore[misc]
    with pytest.raises(TypeError):
        c.block("numerical parameters").values["safe_dt"] = 1  # type: ignore[index]


@pytest.mark.parametrize("edit, message", [
    # a value given twice: the last used to win silently (epszdot 500x the first)
    (("epszdot=-0.1000E-03", "epszdot=-0.1000E-03\nepszdot=-0.5000E-01"),
     r"input_dp3D:63: 'epszdot=-0.5000E-01': epszdot is already given in "
     r"'# loading conditions:' on line 62; give it once"),
    (("E(1)=0.2000E+12", "E(1)=0.2000E+12 E(1)=0.1000E+12"),
     r"E is already given .* on line 69; give it once"),
    # a pair is one pair whichever way round
    (("frict(1,1)=0.", "frict(1,2)=0.3\nfrict(2,1)=0.5"),
     r"'frict\(2,1\)=0.5': frict is already given .* on line 74"),
    (("# friction model:", "# friction parameters:\nfrict(1,1)=0.\n___\n# friction model:"),
     r"class '# friction parameters:' is given twice \(lines 23 and \d+\)"),
])
def test_a_keyword_or_class_given_twice_is_an_error(tmp_path, edit, message):
    text = (EXAMPLES / "elastic_compaction" / "input_dp3D").read_text()
    assert edit[0] in text
    p = tmp_path / "input_dp3D"
    p.write_text(text.replace(edit[0], edit[1], 1))
    with pytest.raises(Dp3dInputError, match=message):
        parse_input_dp3d(p)


def test_a_value_not_given_takes_the_keyword_tables_default():
    """Case.value reads defaults from the keyword table, not from its callers: gaz_to_pack
    gives no P_fact=, the table's default is 1 (guide 6)."""
    from dp3d_lmp.translators.keywords import BY_KEY

    c = ex("gaz_to_pack")
    table = {k.name: k.default for k in BY_KEY["numerical parameters"].keywords}
    assert "P_fact" not in c.block("numerical parameters").values
    assert c.value("numerical parameters", "P_fact") == table["P_fact"] == 1.0
    assert c.value("loading conditions", "pressure") == 2.0e4        # given: the file's


def test_materials_and_models_not_given_take_the_tables_defaults_too():
    """material_value and choice read the keyword table as value does: a material without
    ro(i)= has the table's ro, a case without '# adhesion model:' the table's JKR; what the
    file gives wins."""
    from dp3d_lmp.translators.keywords import BY_KEY

    c = ex("closedie_compact")
    ro = {k.name: k.default for k in BY_KEY["density"].keywords}["ro"]
    assert 7 not in c.material_values("density", "ro")
    assert c.material_value("density", "ro", 7) == ro
    given = c.material_values("elastic parameters", "E")
    m = next(iter(given))
    assert c.material_value("elastic parameters", "E", m) == given[m]
    text = (EXAMPLES / "closedie_compact" / "input_dp3D").read_text()
    block = "# adhesion model:\n# DMT JKR\nJKR\n"
    assert block in text
    bare = parse_input_text(text.replace(block, ""))
    assert not bare.flags("adhesion model")
    assert bare.choice("adhesion model") == BY_KEY["adhesion model"].default_flag == "JKR"
    dmt = parse_input_text(text.replace(block, block.replace("\nJKR\n", "\nDMT\n")))
    assert dmt.choice("adhesion model") == "DMT"


def test_a_keyword_the_table_lacks_is_a_programming_error_not_a_default():
    c = ex("gaz_to_pack")
    with pytest.raises(KeyError, match="no keyword 'dampin'"):
        c.value("numerical parameters", "dampin")
    with pytest.raises(KeyError, match="no class 'numerical parameter'"):
        c.value("numerical parameter", "damping")
