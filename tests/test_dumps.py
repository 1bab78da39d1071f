"""dp3d-lmp coord's dump reader: plain or gzipped text dumps, scaled (xs) and unwrapped (xu)
positions, the UNITS and TIME items of 'dump_modify units yes time yes'; a step given twice
is refused."""

import gzip

import pytest

from dp3d_lmp.dumps import dumps_to_coords, read_dump
from dp3d_lmp.translators.errors import Dp3dInputError

BOX = ((-1.0, 3.0), (0.0, 2.0), (-2.0, 2.0))


def dump_text(step: int, columns: str, rows: list[str], header: str = "") -> str:
    bounds = "\n".join(f"{lo} {hi}" for lo, hi in BOX)
    return (f"{header}ITEM: TIMESTEP\n{step}\nITEM: NUMBER OF ATOMS\n{len(rows)}\n"
            f"ITEM: BOX BOUNDS pp pp pp\n{bounds}\nITEM: ATOMS {columns}\n"
            + "\n".join(rows) + "\n")


def test_scaled_positions_in_a_gzipped_dump_with_units_and_time(tmp_path):
    path = tmp_path / "coord.5.lammpsdump.gz"
    with gzip.open(path, "wt") as fh:
        fh.write(dump_text(5, "id type xs ys zs radius", ["1 2 0.25 0.5 0.75 0.1"],
                           header="ITEM: UNITS\nsi\nITEM: TIME\n0.5\n"))
    (frame,) = read_dump(path)
    assert frame.timestep == 5
    # x = lo + xs (hi - lo) on each axis
    assert (frame.columns["x"][0], frame.columns["y"][0], frame.columns["z"][0]) == \
        pytest.approx((0.0, 1.0, 1.0), abs=1e-15)


def test_unwrapped_positions_come_back_into_the_box(tmp_path):
    path = tmp_path / "coord.0.lammpsdump"
    path.write_text(dump_text(0, "id type xu yu zu radius", ["1 2 4.5 -0.5 2.5 0.1"]))
    (frame,) = read_dump(path)
    assert (frame.columns["x"][0], frame.columns["y"][0], frame.columns["z"][0]) == \
        pytest.approx((0.5, 1.5, -1.5), abs=1e-15)


def test_a_binary_file_is_a_clear_error(tmp_path):
    path = tmp_path / "coord.0.lammpsdump"
    path.write_bytes(bytes(range(256)))
    with pytest.raises(Dp3dInputError, match="not a LAMMPS text dump"):
        read_dump(path)


def test_a_step_given_twice_is_refused(tmp_path):
    (tmp_path / "dp3d_case.json").write_text("{}\n")
    text = dump_text(100, "id type x y z radius", ["1 2 0 0 0 0.1"])
    (tmp_path / "a.lammpsdump").write_text(text)
    (tmp_path / "b.lammpsdump").write_text(text)
    with pytest.raises(Dp3dInputError, match="step 100 is also in"):
        dumps_to_coords([tmp_path / "a.lammpsdump", tmp_path / "b.lammpsdump"], tmp_path / "c")
