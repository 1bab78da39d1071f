"""zave's z11 z12 z21 z22 (guide 5.3), as dp3D 3.6 counts them (measured: the release's
composite, 320 particles of material 1 and 80 of material 2 with 805, 388 and 47 contacts
at its start, writes z11 = 2 x 805/320, z12 = 388/320, z21 = 388/80, z22 = 2 x 47/80; the
cylinder, 400 particles of material 1 with 830 contacts between them and 248 with its
cylinders, z11 = 2 x 830/400 and z12 = 248/400): z_ij is the mean number of contacts of a
particle of kind i with partners of kind j, kind 1 being material 1 and kind 2 everything
else, objects included. A contact is one with a contact surface (a > 0), as for zaver."""

from __future__ import annotations

from collections.abc import Iterable, Sequence

from dp3d_lmp.translators.plugin_columns import CONTACT_COLUMNS, OBJECT_CONTACT_COLUMNS

# columns of compute dp3d/contacts (i j delta a ...) and of fix dp3d/object (tag delta a ...)
PAIR_TAGS = (CONTACT_COLUMNS.index("i"), CONTACT_COLUMNS.index("j"))
PAIR_RADIUS = CONTACT_COLUMNS.index("a")
OBJECT_TAG, OBJECT_RADIUS = OBJECT_CONTACT_COLUMNS.index("tag"), OBJECT_CONTACT_COLUMNS.index("a")


def pair_coordinations(materials: Sequence[int], pairs: Iterable[Sequence[float]],
                       object_rows: Iterable[Sequence[float]]) -> dict[str, float]:
    """materials[k]: the material of the particle of tag k + 1; pairs: the contact rows;
    object_rows: the rows of the contacts with objects, all objects together."""
    def kind(tag: float) -> int:
        return 0 if materials[int(tag) - 1] == 1 else 1

    count = [[0, 0], [0, 0]]                       # contacts of kind i with kind j
    for row in pairs:
        if row[PAIR_RADIUS] <= 0.0:
            continue
        a, b = kind(row[PAIR_TAGS[0]]), kind(row[PAIR_TAGS[1]])
        count[a][b] += 1
        count[b][a] += 1
    for row in object_rows:
        if row[OBJECT_RADIUS] > 0.0:
            count[kind(row[OBJECT_TAG])][1] += 1   # an object counts as kind 2
    n = [sum(1 for m in materials if m == 1), sum(1 for m in materials if m != 1)]
    return {f"z{i + 1}{j + 1}": count[i][j] / n[i] if n[i] else 0.0
            for i in (0, 1) for j in (0, 1)}
