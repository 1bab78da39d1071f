"""The typed scene's loading and outputs (translators/scene.py): what the translator reads
from '# loading conditions:' and the '# writing ... files:' classes, before
translators/lammps_syntax.py writes it."""

from pathlib import Path

from dp3d_lmp.translators.input_dp3d import parse_input_text
from dp3d_lmp.translators.lammps_input import box_loading, box_loading_commands
from dp3d_lmp.translators.lammps_syntax import box_fix
from dp3d_lmp.translators.scene import AxisLoad, BoxLoading, Controller

EXAMPLES = Path(__file__).resolve().parents[1] / "examples"
LOADING = "# epsxdot= epsydot= epszdot= sigxx= sigyy= sigzz= equal_stress= pressure=\n"


def gaz_to_pack(loading: str):
    """The gaz_to_pack example (a periodic box) with its loading block replaced."""
    text = (EXAMPLES / "gaz_to_pack" / "input_dp3D").read_text()
    head, tail = text.split(LOADING, 1)
    rest = tail.split("\n\n", 1)[1]           # after the block's blank line
    return parse_input_text(head + LOADING + loading + "\n\n" + rest)


def test_a_stress_target_and_a_rate_are_typed_then_written():
    case = gaz_to_pack("epsxdot=-0.1000E-03\nepsydot=0.\nepszdot=-0.2000E-03\n"
                       "sigzz=-0.1000E+07")
    loading = box_loading(case, case.strain_rates)
    assert loading.axes == (AxisLoad(0, -1e-4), AxisLoad(2, -2e-4, -1e6))
    assert loading.pressure is None and loading.controller == Controller(1.0)
    assert loading.fracture_axis is None and loading.rate_control is None
    assert box_fix(loading) == (
        "fix dp3d_box all dp3d/box x rate -1.0000000000e-04 z stress -1.0000000000e+06 "
        "-2.0000000000e-04 1.0000000000e+06 affine 1 1 1 velocity current gain "
        "1.0000000000e+00 stress_compute dp3d_stress")


def test_a_pressure_target_takes_the_largest_rate_for_its_controller():
    case = gaz_to_pack("epsxdot=-0.1000E-03\nepsydot=-0.3000E-03\nepszdot=-0.1000E-03\n"
                       "pressure=0.2000E+05")
    loading = box_loading(case, case.strain_rates)
    assert loading.axes == () and loading.pressure == (2.0e4, 3.0e-4)
    assert "pressure 2.0000000000e+04 3.0000000000e-04 affine" in box_fix(loading)


def test_an_unloaded_box_has_no_loading_and_no_fix():
    case = gaz_to_pack("epsxdot=0.\nepsydot=0.\nepszdot=0.")
    assert box_loading(case, case.strain_rates) is None
    assert box_loading_commands(None) == []
    assert isinstance(box_loading(gaz_to_pack("epsxdot=-0.1000E-03"), (-1e-4, 0.0, 0.0)),
                      BoxLoading)
