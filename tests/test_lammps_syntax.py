"""translators/lammps_syntax.py: the commands as LAMMPS spells them, and numbers that read
back as the same double where a run needs them to."""

import random

from dp3d_lmp.translators import lammps_syntax as syntax
from dp3d_lmp.translators.objects import ObjectFix


def test_exact_numbers_read_back_as_the_same_double():
    rng = random.Random(3)
    for _ in range(2000):
        x = rng.uniform(-1.0, 1.0) * 10.0 ** rng.randint(-12, 12)
        assert float(syntax.exact(x)) == x
    # rounded keeps 11 digits: what the inputs give, not every bit
    assert float(syntax.rounded(1.0 / 3.0)) == 0.33333333333


def test_commands_as_lammps_spells_them():
    assert syntax.fix("a", "nve/sphere") == "fix a all nve/sphere"
    assert syntax.compute("s", "pressure", ("NULL", "virial")) == \
        "compute s all pressure NULL virial"
    assert syntax.reduce("m", "max", ["v_r"]) == "compute m all reduce max v_r"
    assert syntax.reduce("w", "sum", ["c_p[1]", "c_p[2]"], region="ref") == \
        "compute w all reduce/region ref sum c_p[1] c_p[2]"
    assert syntax.equal("d", "v_a/v_b") == "variable d equal v_a/v_b"
    assert syntax.per_atom("v", "4.0/3.0*PI*radius^3") == "variable v atom 4.0/3.0*PI*radius^3"
    assert syntax.region("r", "block", ("0", "1", "0", "1", "0", "1", "units", "box")) == \
        "region r block 0 1 0 1 0 1 units box"
    assert syntax.pair_coeff(1, 2, "hertz 1.0e+09") == "pair_coeff 1 2 hertz 1.0e+09"


def test_an_object_fix_keeps_its_keywords_in_the_order_they_were_added():
    o = ObjectFix("dp3d_obj9", 9, 2, 1, ("plane", "0.0", "0.0", "1.0", "1e-3", "1", "rate",
                                         "0", "0", "0", "-1e-3"))
    o = o.with_keyword("history_file", "h.si").with_keyword("control", "-1e6", "1e6", "1")
    assert o.command() == ("fix dp3d_obj9 all dp3d/object plane 0.0 0.0 1.0 1e-3 1 rate 0 0 0 "
                           "-1e-3 history_file h.si control -1e6 1e6 1")
