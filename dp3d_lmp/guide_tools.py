"""dp3D's tools as its users type them (guide 3.1 vdp3D/ovdp3D, 3.3 cdp3D, 3.5 ddp3D): the
options dp3d-lmp does, and for every other option of the guide the reason it does not yet,
so that a command copied from the guide runs or says why not (never 'unknown option').

cdp3D's options become dp3d-lmp subcommands here (the `cdp3d` console command); vdp3d,
ovdp3d and ddp3d ask refusal() before their own parsing."""

from __future__ import annotations

import re
from pathlib import Path

from dp3d_lmp.translators.errors import Dp3dInputError, NotSupportedYet

BONDS = "bonded contacts, clusters and bond fracture (guide 2.8-2.11) are not supported yet"
THERMAL = "the thermal mode and particle temperatures (guide 2.14) are not supported yet"
SINTERING = ("sintering and grain growth (guide 2.15-2.18; radii and the particle count do "
             "not change yet)")
CLUMPS = "clumps and their _clumps files (guide 2.15) are not supported yet"
PICKING = "vdp3D picks particles in its RasMol window, and dp3d-lmp has no picking window"
INTERACTIVE = ("cdp3D asks its questions interactively; dp3d-lmp takes the answers as "
               "options instead")
NO_COLUMN = "dp3d-lmp's _coord files do not fill this column yet (written as zeros)"


def _pick(instead: str | None = None) -> str:
    if instead is None:
        return f"{PICKING} (nor yet another way to do this)"
    return f"{PICKING}: give the particles' numbers instead, {instead}"


# cdp3D -OPTION (guide 3.3) -> why not yet, for the options dp3d-lmp does not do
CDP3D_NOT_YET: dict[str, str] = {
    "bonds": BONDS, "break_bonds": BONDS, "class": BONDS, "crack_length": BONDS,
    "clumps": CLUMPS, "long_axis": CLUMPS, "sinter": SINTERING,
    "conduct": "the conductivity tools are not supported yet",
    "contact": "moving an object to touch its nearest particle is not supported yet",
    "cubic": "cubic arrangements of particles are not supported yet",
    "cut_rect": "cutting the packing to a new box is not supported yet",
    "disp_field": "2-D displacement fields of a section are not supported yet",
    "export_nxyz": "exports to n x y z files are not supported yet (view writes extended XYZ)",
    "export_nxyzR": "exports to n x y z R files are not supported yet (view writes extended "
                    "XYZ)",
    "free_surface": "free-surface tools are not supported yet",
    "full_info": "what -full_info adds to -info is not described by the guide: use "
                 "cdp3d -info FILE",
    "image": "packings cut from raw images are not supported yet",
    "import_xyz": "imports from other formats are not supported yet",
    "import_Geodict": "imports from other formats are not supported yet",
    "keep": "keeping a part of the packing is not supported yet",
    "library": "the dp3D_library of packings is not supported yet",
    "merge": "merging two packings is not supported yet",
    "noisolated": "enlarging isolated particles is not supported yet",
    "Nnetwork": "force networks of a 2-D section are not supported yet",
    "option_read": "cdp3D's option files are not supported yet",
    "option_write": "cdp3D's option files are not supported yet",
    "part": "extracting particles by number is not supported yet",
    "pick": "picking particles into a new file is not supported yet",
    "probe_x": "density probes are not supported yet",
    "probe_y": "density probes are not supported yet",
    "probe_z": "density probes are not supported yet",
    "rdf": "radial distribution functions are not supported yet",
    "renum": "renumbering particles is not supported yet",
    "resize": "resizing the particles is not supported yet",
    "rm": "removing particles by number is not supported yet",
    "rotate": "rotating a packing is not supported yet",
    "trans": "translating a packing is not supported yet",
    "voxel": "voxel images of a packing are not supported yet",
    "mixture": f"{INTERACTIVE}: dp3d-lmp mixture FILE --fraction F --material M "
               "[--label L] [--seed S]",
    "bc": f"{INTERACTIVE}: dp3d-lmp bc FILE --axis x|y|z [--gap G] [--material M]",
    "cut_cyl": f"{INTERACTIVE}: cdp3d -cut_cylK FILE (K mean diameters, as cdp3D), or "
               "dp3d-lmp cut_cyl FILE --radius R [--inner r] [--axis z]",
}

# vdp3D / ovdp3D -OPTION (guide 3.1) -> why not yet
VDP3D_NOT_YET: dict[str, str] = {
    "anim2": BONDS, "bonds": BONDS, "class": BONDS, "crack": BONDS, "damage": BONDS,
    "fract_bonds": BONDS, "histo_bonds": BONDS, "Nnetwork": BONDS,
    "center_clumps": CLUMPS, "normal_axis": CLUMPS, "contact": SINTERING, "Temp": THERMAL,
    "deltats": f"each particle's largest tangential strain: {NO_COLUMN}",
    "epsx": f"each particle's local strain: {NO_COLUMN}",
    "epsy": f"each particle's local strain: {NO_COLUMN}",
    "epsz": f"each particle's local strain: {NO_COLUMN}",
    "disp_field": "2-D displacement fields of a section are not supported yet",
    "iref": "pictures of the reference volume are not supported yet",
    "voronoi": "drawing the cells' edges is not supported yet (view -dens colours each "
               "particle by its cell, dp3d-lmp voronoi FILE writes FILE_voronoi_dens)",
    "ellipsoid": _pick(), "sphere": _pick(),
    "keep": _pick(), "rm": _pick(),
    "notch": _pick(), "pick": _pick(),
    "probe": _pick(),
    "tag": _pick("dp3d-lmp tag FILE nn mm ..."), "spy": _pick("dp3d-lmp spy FILE nn mm ..."),
    "ref_sphere": _pick("dp3d-lmp ref_sphere FILE I J"),
    "ref_rect": _pick("dp3d-lmp ref_rect FILE I J --normal x|y|z"),
}

# ddp3D labels (guide 3.5, dp3D 3.6's ddp3D_valid_y_labels) -> why not yet
DDP3D_NOT_YET: dict[str, str] = {
    "rp": SINTERING, "sigma_rp": SINTERING, "Npart": SINTERING, "size": SINTERING,
    "Surf": SINTERING, "Mob": SINTERING, "Temp": THERMAL, "temperature": THERMAL,
    "sigN_b": BONDS, "bonds": BONDS, "Nrupt": BONDS, "Trupt": BONDS, "Nc": BONDS,
    "class": BONDS, "elastic_en": BONDS, "crack_length": BONDS,
    "pressure_n": "tstress has no normalised pressure column yet",
}
# -sigzz_0 -sigzz_1 -sigzz_2: the stress of the non-bonded, bonded and broken contacts
BOND_STATUS_STRESS = re.compile(r"sig[xyz][xyz]_[0-9]")


def refusal(tool: str, option: str) -> NotSupportedYet | None:
    """The 'not supported yet' of a dp3D option this version does not do, else None."""
    table = {"cdp3D": CDP3D_NOT_YET, "vdp3D": VDP3D_NOT_YET, "ddp3D": DDP3D_NOT_YET}[tool]
    name = option.lstrip("-")
    if tool == "vdp3D":
        name = re.sub(r"^(keep|rm)\d+$", r"\1", name)       # -keep3, -rm3 (guide 3.1.20)
    why = table.get(name)
    if why is None and tool == "ddp3D" and BOND_STATUS_STRESS.fullmatch(name):
        why = BONDS
    return None if why is None else NotSupportedYet(f"not supported yet: {tool} -{name}: {why}")


# cdp3D's options that are dp3d-lmp subcommands of the same name
CDP3D_DONE = ("gas", "info", "tag", "spy", "rmobj")


def cdp3d_arguments(argv: list[str]) -> list[str]:
    """cdp3D's command line (guide 3.3: cdp3D -option file ...) as dp3d-lmp's."""
    if not argv or argv[0] in ("-help", "-h", "--help"):
        raise Dp3dInputError("usage: cdp3d -OPTION FILE ...; dp3d-lmp does -gas, -info, -tag, "
                             "-spy, -rmobj, -cut_cylK, and -mixture, -bc, -cut_cyl with their "
                             "answers as options (dp3d-lmp mixture|bc|cut_cyl --help); the "
                             "other options of the guide say why not yet")
    option, rest = argv[0], argv[1:]
    if not option.startswith("-"):
        raise Dp3dInputError(f"'{option}': cdp3d expects an option first (cdp3d -OPTION FILE)")
    name = option[1:]
    cut = re.fullmatch(r"cut_cyl([0-9.]+)", name)
    if cut:                                   # -cut_cylK: radius K mean particle diameters
        return _cut_cylinder(float(cut.group(1)), rest)
    if name in ("mixture", "bc", "cut_cyl") and any(a.startswith("--") for a in rest):
        return [name, *rest]                  # the answers given as options
    refused = refusal("cdp3D", name)
    if refused:
        raise refused
    if name not in CDP3D_DONE:
        raise Dp3dInputError(f"unknown cdp3D option -{name}; dp3d-lmp does "
                             + " ".join(f"-{k}" for k in CDP3D_DONE) + " -cut_cylK")
    if name == "gas":                         # the input_gas of the current folder
        return ["gas", *(rest or ["."])]
    if not rest:
        raise Dp3dInputError(f"cdp3D -{name} needs a coordinate file: cdp3d -{name} FILE")
    return [name, *rest]


def _cut_cylinder(diameters: float, rest: list[str]) -> list[str]:
    from dp3d_lmp.translators.coordfile import read_coord

    if not rest:
        raise Dp3dInputError("cdp3D -cut_cylK needs a coordinate file: cdp3d -cut_cyl3 FILE")
    c = read_coord(Path(rest[0]))
    radius = diameters * 2.0 * c.computed_mean_radius()
    return ["cut_cyl", rest[0], "--radius", f"{radius:.12g}", *rest[1:]]


def cdp3d_main(argv: list[str] | None = None) -> int:
    """The `cdp3d` console command: cdp3D's spelling."""
    import sys

    from .cli import EXIT_INPUT_ERROR, main

    args = list(sys.argv[1:] if argv is None else argv)
    try:
        translated = cdp3d_arguments(args)
    except Dp3dInputError as exc:
        print(f"cdp3d: {'error: ' if not str(exc).startswith('usage') else ''}{exc}",
              file=sys.stderr)
        return 0 if args[:1] in (["-help"], ["-h"], ["--help"]) else EXIT_INPUT_ERROR
    return main(translated)
