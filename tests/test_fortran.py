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


def test_format_e_column_is_format_e():
    # the column formatter of the outputs gives format_e's strings, right-justified, for
    # random values over the whole range, zeros of both signs, values that round up to the
    # next power of ten (E+99 to E+100 included), and those that take format_e itself
    import random

    from dp3d_lmp.translators.fortran import format_e_column

    rng = random.Random(7)
    values = [rng.uniform(-1.0, 1.0) * 10.0 ** rng.randint(-95, 95) for _ in range(5000)]
    values += [0.0, -0.0, 1.0, -1.0, 9.9999999999995, 0.99999999999995, -9.99999995e-3,
               9.99999999999999e98, 1.0e-99, 3.0]
    for digits, width in ((12, 19), (12, 20), (12, 27), (7, 14), (7, 15), (4, 11), (4, 12)):
        expected = [f"{format_e(v, digits):>{width}s}" for v in values]
        assert format_e_column(values, digits, width) == expected
    beyond = [1.0e200, -3.0e-150, 5.0e-324, float(2)]   # three-digit exponents
    assert format_e_column(beyond, 12, 19) == [f"{format_e(v):>19s}" for v in beyond]
    assert format_e_column([0.5, -0.25], 12, 10) == [f"{format_e(v):>10s}" for v in (0.5, -0.25)]
    assert format_e_column([], 12, 19) == []
