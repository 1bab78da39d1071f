"""The plugin's output columns have one order: translators/plugin_columns.py (what the
translator and the driver read them by) and lammps_plugins/plugin_columns.h (what the C++
writes them by) list the same names in the same order, and the plugin's styles have as many
columns as the schema says."""

import re
from pathlib import Path

from mpi4py import MPI  # noqa: F401

import pytest
from lammps import LMP_SIZE_COLS, LMP_SIZE_VECTOR, LMP_STYLE_GLOBAL, LMP_STYLE_LOCAL

from dp3d_lmp.translators import plugin_columns as schema

from scenes import sphere_scene

HEADER = Path(__file__).resolve().parents[1] / "lammps_plugins" / "plugin_columns.h"
TABLES = {"box": schema.BOX_VECTOR, "state": schema.STATE_VECTOR, "solid": schema.SOLID_VECTOR,
          "object": schema.OBJECT_VECTOR, "contact": schema.CONTACT_COLUMNS,
          "tensor": schema.TENSOR_COMPONENTS,
          "object_contact": schema.OBJECT_CONTACT_COLUMNS,
          "particle_virial": schema.PARTICLE_VIRIAL_COLUMNS,
          "bond_break": schema.BOND_BREAK_COLUMNS}


def header_enums() -> dict[str, list[str]]:
    text = HEADER.read_text()
    found = re.findall(r"namespace (\w+) \{\s*enum \{([^}]*)\};", text)
    return {name: [w.strip() for w in body.replace("\n", " ").split(",") if w.strip()]
            for name, body in found}


@pytest.mark.parametrize("table", sorted(TABLES))
def test_python_and_cpp_list_the_same_columns_in_the_same_order(table):
    names = header_enums()[table]
    assert names[-1] == "COUNT"
    assert [n.lower() for n in names[:-1]] == list(TABLES[table])


def test_every_plugin_table_is_in_the_schema():
    assert set(header_enums()) == set(TABLES)


def test_the_styles_have_the_schemas_column_counts():
    lmp = sphere_scene([(1, 0.0, 0.0, 0.0, 2e-3), (1, 1.9e-3, 0.0, 0.0, 2e-3)],
                       ["pair_coeff 1 1 hertz 1e9"], boundary="p p p",
                       after=["compute st all dp3d/state", "compute ct all dp3d/contacts",
                              "fix wall all dp3d/object plane 0 0 1 5e-3 1",
                              "fix box all dp3d/box x rate 0.0",
                              "thermo_style custom step c_st[1]", "timestep 1e-9"],
                       run0=False)
    lmp.command("run 0")
    assert lmp.extract_compute("st", LMP_STYLE_GLOBAL, LMP_SIZE_VECTOR) == \
        len(schema.STATE_VECTOR)
    assert lmp.extract_compute("ct", LMP_STYLE_LOCAL, LMP_SIZE_COLS) == \
        len(schema.CONTACT_COLUMNS)
    assert lmp.extract_fix("wall", LMP_STYLE_GLOBAL, LMP_SIZE_VECTOR, 0, 0) == \
        len(schema.OBJECT_VECTOR)
    assert lmp.extract_fix("wall", LMP_STYLE_LOCAL, LMP_SIZE_COLS, 0, 0) == \
        len(schema.OBJECT_CONTACT_COLUMNS)
    assert lmp.extract_fix("box", LMP_STYLE_GLOBAL, LMP_SIZE_VECTOR, 0, 0) == \
        len(schema.BOX_VECTOR)
    lmp.close()


def test_a_reference_counts_from_one():
    assert schema.ref("f_dp3d_box", schema.BOX_VECTOR, "epsvdot") == "f_dp3d_box[4]"
    assert schema.index(schema.CONTACT_COLUMNS)["status"] == 10
