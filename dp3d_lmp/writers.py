"""Writers of dp3D output files (guide section 5) from quantities read off LAMMPS."""

from __future__ import annotations

import datetime
from collections.abc import Callable
from pathlib import Path
from typing import TextIO

TSTRESS_COLUMNS = ("timestep", "time", "dt", "density", "density_geom", "eps_xx", "eps_yy",
                   "eps_zz", "sig_xx", "sig_yy", "sig_zz", "sig_xy", "sig_xz", "sig_yz",
                   "pressure", "epsvdot", "kin_energy", "ekin_norm")
ZAVE_COLUMNS = ("timestep", "time", "density", "z_mean", "aoR", "n_contacts")
INTEGER_COLUMNS = ("timestep", "n_contacts", "status", "coordination")
CONTACT_STATUSES = ("hertzian", "plastic", "plast_unl")   # dp3D status names (guide 5.8)
LARGE_DENS_STATUSES = ("hertzian", "plastic_ld", "unload_ld")  # the same under large_dens
# the viscoplastic mode's, whose contacts are tallied as loading plastically (dp3D's _histc
# word: viscoplast)
VISCOPLASTIC_STATUSES = ("hertzian", "viscoplast", "viscoplast")
CSTATUS_COLUMNS = ("timestep", "time", *CONTACT_STATUSES)


class ColumnFile:
    """A dp3D-style table: one header line of labels, then one row per output increment.
    With dp3d_lead (dp3d_tables.py), dp3D 3.6's own columns come first on each line, then
    ours."""

    def __init__(self, path: Path, columns: tuple[str, ...],
                 dp3d_lead: tuple[str, Callable[[dict[str, float]], str]] | None = None,
                 encoding: str = "utf-8"):
        """dp3d_lead: dp3D's columns as (their header, the row maker of a record)."""
        self.columns = columns
        self.lead = dp3d_lead
        self.fh: TextIO = path.open("w", encoding=encoding)
        lead = dp3d_lead[0] + " " if dp3d_lead else ""
        self.fh.write(lead + " ".join(f"{c:>20s}" for c in columns) + "\n")

    def row(self, values: dict[str, float]) -> None:
        cells = []
        for c in self.columns:
            v = values[c]
            integer = c in INTEGER_COLUMNS or c in CONTACT_STATUSES
            cells.append(f"{int(v):20d}" if integer else f"{v:20.12e}")
        lead = self.lead[1](values) + " " if self.lead else ""
        self.fh.write(lead + " ".join(cells) + "\n")
        self.fh.flush()

    def close(self) -> None:
        self.fh.close()


class LogFile:
    """The ``log`` file: a readable summary of the run, kept even when it fails (5.1)."""

    def __init__(self, path: Path):
        self.fh: TextIO = path.open("w")

    def line(self, text: str = "") -> None:
        self.fh.write(text + "\n")
        self.fh.flush()

    def header(self, title: str) -> None:
        stamp = datetime.datetime.now().isoformat(timespec="seconds")
        self.line(f"{title}  ({stamp})")
        self.line("-" * 72)

    def close(self) -> None:
        self.fh.close()
