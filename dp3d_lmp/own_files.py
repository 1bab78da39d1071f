"""The pictures and view files dp3d-lmp writes carry its name (a PNG text chunk, a GIF
comment, an XYZ key), so that plotting again replaces our own earlier picture without
--overwrite, while any other file of the same name is still refused."""

from __future__ import annotations

from pathlib import Path

from dp3d_lmp.translators.errors import Dp3dInputError

MARK = "dp3d-lmp"
PNG_METADATA = {"Software": MARK}          # matplotlib's savefig(metadata=...)
XYZ_MARK = f'written_by="{MARK}"'           # a key of the extended XYZ comment line


def is_ours(path: Path) -> bool:
    """Whether dp3d-lmp wrote this picture or view file."""
    try:
        if path.suffix in (".png", ".gif"):
            from PIL import Image

            with Image.open(path) as im:
                said = im.text.get("Software", "") if path.suffix == ".png" else \
                    im.info.get("comment", b"").decode("latin-1")
            return said.startswith(MARK)
        if path.suffix == ".xyz":
            with path.open(encoding="utf-8", errors="replace") as fh:
                fh.readline()
                return XYZ_MARK in fh.readline()
    except (OSError, ValueError, SyntaxError):
        return False
    return False


def check_replaceable(target: Path, overwrite: bool) -> None:
    """Refuse to write over a file that is not one of our own pictures (unless asked)."""
    if target.exists() and not overwrite and not is_ours(target):
        raise Dp3dInputError("exists and was not written by dp3d-lmp; refusing to overwrite "
                             "it (use --overwrite)", str(target))


def mark_gif(path: Path) -> None:
    """Write our name into an animated GIF's comment (matplotlib's Pillow writer has none)."""
    from PIL import Image, ImageSequence

    with Image.open(path) as im:
        frames = [f.copy() for f in ImageSequence.Iterator(im)]
        duration = im.info.get("duration", 250)
    frames[0].save(path, save_all=True, append_images=frames[1:], duration=duration, loop=0,
                   comment=MARK.encode())
