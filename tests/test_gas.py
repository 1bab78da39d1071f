"""dp3d-lmp gas: input_gas (guide 2.1) to a gas of non-overlapping spheres."""

import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from dp3d_lmp.translators.coordfile import ObjectKind, read_coord
from dp3d_lmp.translators.errors import Dp3dInputError, NotSupportedYet
from dp3d_lmp.translators.gas import GAS_CLASSES, draw_diameters, gas_classes, make_gas
from dp3d_lmp.translators.input_dp3d import parse_input_text

ROOT = Path(__file__).resolve().parents[1]
BIN = Path(sys.executable).parent


def gas_text(number=300, density=0.30, dist="plus_minus", size=100.0, dev=0.05, bc="1x1y1z",
             seed=-2, ratios=(1.0, 1.0, 1.0)):
    return f"""# coordinate file:
gas
# packing density to reach:
packing_density={density}
# boundary conditions:
{bc}
# simulation box size ratios:
x={ratios[0]}
y={ratios[1]}
z={ratios[2]}
# size distribution:
{dist}
# options:
none
# prop. of class (particle sizes in microm)           1:
number={number}
mat=1
name=cu
particle_size={size}
deviation={dev}
# random seed:
random_seed={seed}
"""


def gas(text):
    return make_gas(parse_input_text(text, "input_gas", GAS_CLASSES))


def density(c):
    v = sum(4.0 / 3.0 * math.pi * p.radius ** 3 for p in c.particles)
    return v / np.prod(np.array(c.box[3:]) - np.array(c.box[:3]))


def min_gap(c):
    x = np.array([[p.x, p.y, p.z] for p in c.particles])
    r = np.array([p.radius for p in c.particles])
    size = np.array(c.box[3:]) - np.array(c.box[:3])
    d = x[:, None] - x[None]
    d -= size * np.round(d / size)
    dist = np.linalg.norm(d, axis=2) - (r[:, None] + r[None])
    np.fill_diagonal(dist, np.inf)
    return dist.min()


def test_reaches_its_density_without_overlaps():
    c = gas(gas_text())
    assert c.n_particles == 300
    assert density(c) == pytest.approx(0.30, rel=1e-12)
    assert min_gap(c) >= 0.0
    # particle_size is a diameter (microm): mean radius ~ 50 microm
    assert c.computed_mean_radius() == pytest.approx(50e-6, rel=0.02)


def test_reproducible_and_seeded():
    a, b, c = gas(gas_text(seed=7)), gas(gas_text(seed=7)), gas(gas_text(seed=8))
    assert a == b and a != c


def test_box_ratios():
    c = gas(gas_text(ratios=(1.0, 1.0, 3.0)))
    size = np.array(c.box[3:]) - np.array(c.box[:3])
    assert size[2] / size[0] == pytest.approx(3.0, rel=1e-12)


@pytest.mark.parametrize("dist,dev,std", [("plus_minus", 0.1, 0.1), ("normal", 0.1, 0.1),
                                          ("lognormal", 20.0, 0.2)])
def test_size_distributions(dist, dev, std):
    case = parse_input_text(gas_text(number=20000, dist=dist, dev=dev), "input_gas",
                            GAS_CLASSES)
    (cls,) = gas_classes(case)
    d = draw_diameters(cls, dist, np.random.default_rng(1))
    assert d.mean() == pytest.approx(100e-6, rel=0.01)
    assert d.std() / d.mean() == pytest.approx(std, rel=0.05)


@pytest.mark.scene
def test_impossible_density_stops_with_the_density_reached():
    with pytest.raises(Dp3dInputError) as err:
        gas(gas_text(number=200, density=0.80, dev=0.0))
    msg = str(err.value)
    assert "could not place particle" in msg and "relative density of 0." in msg
    assert "packing_density=0.8" in msg


def test_cylinder_box():
    c = gas(gas_text(number=100, density=0.2, bc="0x0y1z\ncyl_z", ratios=(1.0, 1.0, 2.0)))
    (cyl,) = c.objects
    assert cyl.kind == ObjectKind.CYLINDER and cyl.params[:3] == (0.0, 0.0, 1.0)
    for p in c.particles:
        assert math.hypot(p.x, p.y) + p.radius <= cyl.params[3] * (1 + 1e-12)


def test_motifs_are_not_supported_yet():
    with pytest.raises(NotSupportedYet, match="motif="):
        gas(gas_text().replace("deviation=0.05", "deviation=0.05\nmotif=platelet"))


def test_cli_writes_and_refuses_to_overwrite(tmp_path):
    (tmp_path / "input_gas").write_text(gas_text(number=50))
    run = [str(BIN / "dp3d-lmp"), "gas", str(tmp_path)]
    out = subprocess.run(run, capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stdout + out.stderr
    assert read_coord(tmp_path / "gas").n_particles == 50
    out = subprocess.run(run, capture_output=True, text=True, timeout=120)
    assert out.returncode == 1 and "refusing to overwrite" in out.stderr


def test_guide_examples_input_gas_parse():
    from dp3d_lmp.translators.gas import parse_input_gas

    case = parse_input_gas(ROOT / "examples" / "generate_gas_particles" / "input_gas")
    classes = gas_classes(case)
    assert [c.number for c in classes] == [2000, 4000, 30000]
    assert [c.diameter for c in classes] == pytest.approx([1000e-6, 700e-6, 200e-6])
    assert case.value("random seed", "random_seed") == -2
