import pytest

from dp3d_lmp.translators.fortran import format_e, parse_real


@pytest.mark.parametrize("text,value", [
    ("0.1000E+12", 1.0e11), ("1.E-07", 1.0e-7), (".3", 0.3), ("20.5E+33", 2.05e34),
    ("1810.E+09", 1.81e12), ("-0.", 0.0), ("7.89D-03", 7.89e-3), ("10", 10.0),
    ("-0.1000E-03", -1.0e-4),
])
def test_fortran_reals(text, value):
    assert parse_real(text) == pytest.approx(value, rel=1e-15)


@pytest.mark.parametrize("text", ["NaN", "inf", "0. 1000E+12", "1,5", "", "E+05", "1.0E+999"])
def test_not_reals(text):
    with pytest.raises(ValueError):
        parse_real(text)


@pytest.mark.parametrize("value", [0.209994526031e-04, -0.420316717224e-04, 1.0, 123.456, 0.0])
def test_format_e_reads_back(value):
    text = format_e(value)
    assert parse_real(text) == pytest.approx(value, rel=1e-11)
    assert format_e(parse_real(text)) == text
