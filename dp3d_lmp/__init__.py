"""dp3d-lmp: dp3D cases on LAMMPS."""

__version__ = "0.1.0"
