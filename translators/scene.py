"""The typed scene the translator builds, part by part (issue 15, item 6): its materials
here; the contact model of each material pair in contact_model.py; the object kinds in
coordfile.py (ObjectKind)."""

from __future__ import annotations

from typing import NamedTuple


class Material(NamedTuple):
    """One material of the scene (guide 6: elastic parameters, density), in SI."""

    young: float      # E (Pa)
    poisson: float    # nu
    density: float    # kg/m3
