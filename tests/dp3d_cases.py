"""dp3D 3.6 input files for the small scenes that tests run end to end: an input_dp3D
written class by class (header comment line, the block, dp3D's separator line), and its
coordinate file, both from the project's own writers."""

from __future__ import annotations

from pathlib import Path

from dp3d_lmp.translators.coordfile import CoordFile, format_coord, in_millimetres

SEPARATOR = "_" * 70

# a frictionless elastic-plastic scene between objects, changed per test with edits
ELASTO_PLASTIC = {
    "# coordinate file:": "pack",
    "# mode key word:": "elasto_plasticity",
    "# general key words:": "no_rotation\nstress_ref",
    "# elasto_plasticiy and jamming key words:": "none",
    "# friction model:": "Hertz_Mindlin",
    "# adhesion model:": "JKR",
    "# simulation termination:": "epsilon>=0.2000E-01",
    "# writing coordinate files:": "end",
    "# writing output files:": "epsilon=0.2000E-02",
    "# writing contact history files:": "none",
    "# periodic conditions:": "0x0y0z",
    "# loading conditions (Pa for stress):":
        "epsxdot=0.0000E+00\nepsydot=0.0000E+00\nepszdot=-0.1000E-02",
    "# elastic parameters (Pa for stress):":
        "E(1)=1.2000E+11\npoisson(1)=0.3400E+00\nE(0)=2.0000E+11\npoisson(0)=0.3400E+00",
    "# plastic parameters (Pa for stress):":
        "sigy(1)=1.0000E+08\nsigy(0)=20.5E+33\nMstrain=0.0000E+00\nNvisco=0.0000E+00",
    "# friction parameters:": "frict(1,1)=0.0000E+00\nfrict(0,1)=0.0000E+00",
    "# work of adhesion parameters (J.m-2):": "adhes(1,1)=0.0000E+00",
    "# density (g.mm-3):": "ro(1)=0.8706E-02\nro(0)=0.8706E-02",
    "# affine motion conditions:": "1x1y1z",
    "# control of strain-rates for quasi-static conditions:": "none",
    "# numerical parameters:": "safe_dt=0.1000E-01\nupscale(1)=0.1000E+01\n"
                                "damping=0.5000E-01",
}


# the viscoplastic mode's classes in dp3D 3.6's order (the release's closedie_viscoplast):
# the viscoplastic model in place of the elasto_plasticity key words, a periodic box
VISCOPLASTIC = {
    (k if k != "# elasto_plasticiy and jamming key words:" else "# viscoplastic model:"):
    (v if k != "# elasto_plasticiy and jamming key words:" else "standard")
    for k, v in ELASTO_PLASTIC.items()}
VISCOPLASTIC.update({"# mode key word:": "viscoplasticity", "# general key words:": "none",
                     "# periodic conditions:": "1x1y1z"})
BASES = {"elasto_plastic": ELASTO_PLASTIC, "viscoplastic": VISCOPLASTIC}


def write_case(folder: Path, coord: CoordFile, edits: dict[str, str] | None = None,
               name: str = "pack", base: str = "elasto_plastic") -> Path:
    """folder/input_dp3D (BASES[base] with edits, the coordinate file named name) and
    folder/name (coord in mm, dp3D 3.6's header)."""
    blocks = {**BASES[base], "# coordinate file:": name, **(edits or {})}
    folder.mkdir(parents=True)
    (folder / name).write_text(format_coord(in_millimetres(coord, "mm")))
    (folder / "input_dp3D").write_text(
        "".join(f"{head}\n{body}\n{SEPARATOR}\n" for head, body in blocks.items()))
    return folder
