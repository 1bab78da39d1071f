"""Pure-Python translators of dp3D files (installed as dp3d_lmp.translators)."""
