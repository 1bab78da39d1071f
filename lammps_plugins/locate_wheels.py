"""Print the LAMMPS and MPI header directories of the installed wheels.

Used by CMake at build time. It does not import lammps (that would start
the MPI machinery); it only reads the installed distributions.
"""

import importlib.metadata
import importlib.util
import pathlib
import sys


def lammps_include() -> pathlib.Path:
    spec = importlib.util.find_spec("lammps")
    if spec is None or not spec.submodule_search_locations:
        raise SystemExit("the lammps wheel is not installed in the build environment")
    return pathlib.Path(spec.submodule_search_locations[0]) / "include" / "lammps"


def mpi_include() -> pathlib.Path:
    for f in importlib.metadata.files("mpich") or []:
        if f.name == "mpi.h":
            return pathlib.Path(f.locate()).parent
    raise SystemExit("mpi.h not found in the mpich wheel")


if __name__ == "__main__":
    inc = lammps_include()
    if not (inc / "pair.h").exists():
        sys.exit(f"LAMMPS headers missing in {inc}")
    print(f"{inc};{mpi_include()}", end="")
