"""Where the compiled dp3d plugin lives, for the ``lammps.plugins`` entry point."""

from __future__ import annotations

import importlib.metadata
import pathlib

PLUGIN_FILE = "dp3dplugin.so"


def plugin_path() -> pathlib.Path:
    """Absolute path of the installed ``dp3dplugin.so``."""
    here = pathlib.Path(__file__).resolve().parent / PLUGIN_FILE
    if here.exists():
        return here
    # Editable installs keep the compiled library in site-packages while the
    # Python sources stay in the checkout: look it up in the install record.
    for f in importlib.metadata.files("dp3d-lmp") or []:
        if f.name == PLUGIN_FILE:
            p = pathlib.Path(f.locate()).resolve()
            if p.exists():
                return p
    raise FileNotFoundError(
        f"{PLUGIN_FILE} is not installed; reinstall dp3d-lmp with 'pip install .'"
    )


def plugin_dir() -> str:
    """Entry point of group ``lammps.plugins``: the directory holding the plugin."""
    return str(plugin_path().parent)
