"""The contact model of a scene, typed: per material pair, the laws of pair dp3d (guide 2.2,
2.7, Fig. 30), each a small object that knows its pair_coeff words and what it asks of the
plugin (a history per contact, the velocities of ghost particles).

The words are those that pair dp3d's laws parse (lammps_plugins/laws/*.h, parse_NAME), in
SI; lammps_input.py writes them into the pair_coeff lines.
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from dataclasses import dataclass

from .lammps_syntax import rounded


@dataclass(frozen=True)
class Law(ABC):
    """One law of a material pair."""

    keeps_history = False       # pair dp3d keeps values per contact for it (laws/contact_state.h)
    is_friction = False         # reads the velocities of ghost particles

    @abstractmethod
    def words(self) -> str:
        """Its pair_coeff words."""


@dataclass(frozen=True)
class Hertz(Law):
    """Eq. (1): the elastic normal law every pair has, with its E*."""

    estar: float

    def words(self) -> str:
        return f"hertz {rounded(self.estar)}"


@dataclass(frozen=True)
class LinearElasticity(Law):
    """linear_elasticity: k_n = 0.2 E* R* in place of Hertz (laws/linear.h)."""

    def words(self) -> str:
        return "linear"


@dataclass(frozen=True)
class Plastic(Law):
    """Storakers plastic loading, eqs. (5)-(9), Mesarovic-Johnson unloading, eq. (10)."""

    sigma_star: float
    hardening: float
    keeps_history = True

    def words(self) -> str:
        return f"plastic {rounded(self.sigma_star)} {rounded(self.hardening)}"


@dataclass(frozen=True)
class LargeDens(Law):
    """Harthong's law of large densities, eqs. (14)-(23)."""

    sigma_star: float
    hardening: float
    coefficients: tuple[float, float, float, float, float]    # alpha1 beta1 gamma1 delta1 alpha2
    d1: float
    sigma_n: float
    slope: float            # k of the slope k S, eq. (14)
    nu_factor: float
    keeps_history = True

    def words(self) -> str:
        return " ".join(("large_dens", rounded(self.sigma_star), rounded(self.hardening),
                         *map(rounded, self.coefficients), rounded(self.d1),
                         rounded(self.sigma_n), f"{self.slope:g}", rounded(self.nu_factor)))


@dataclass(frozen=True)
class Viscoplastic(Law):
    """The viscoplastic mode's normal law, eqs. (58)-(59) (laws/viscoplastic.h): the pair's
    strength sigma0 (Pa s^N), the rate exponent N and the hardening exponent M (dp3D 3.6:
    0 without large_dens)."""

    sigma0: float
    rate_exponent: float
    hardening: float = 0.0
    is_friction = True          # its force follows the relative velocity, ghosts' included

    def words(self) -> str:
        return (f"viscoplastic {rounded(self.sigma0)} {rounded(self.rate_exponent)} "
                f"{rounded(self.hardening)}")


@dataclass(frozen=True)
class ViscousShear(Law):
    """Eq. (60) as dp3D 3.6 computes it: sigma (material 1's sigma1), N and the viscous
    parameter mu of frict(i,j)."""

    sigma: float
    rate_exponent: float
    mu: float
    hardening: float = 0.0      # the M of its c, at M + N
    is_friction = True

    def words(self) -> str:
        return (f"viscous_shear {rounded(self.sigma)} {rounded(self.rate_exponent)} "
                f"{rounded(self.mu)} {rounded(self.hardening)}")


@dataclass(frozen=True)
class Coated(Law):
    """Coated particles, Fig. 30: the multiplied moduli and each material's delta_c."""

    estar2: float
    gstar2: float
    delta_c_i: float
    delta_c_j: float
    keeps_history = True

    def words(self) -> str:
        return (f"coated {rounded(self.estar2)} {rounded(self.gstar2)} {rounded(self.delta_c_i)} "
                f"{rounded(self.delta_c_j)}")


@dataclass(frozen=True)
class Adhesion(Law):
    """DMT, eq. (2), or dp3D's JKR, eq. (3), with the work of adhesion w (J/m2)."""

    dmt: bool
    w: float

    def words(self) -> str:
        return f"{'dmt' if self.dmt else 'jkr'} {rounded(self.w)}"


@dataclass(frozen=True)
class Mindlin(Law):
    """Eq. (4): Mindlin's stiffness 8 G* a up to mu N; shear sticks the same way and differs
    once sliding (docs/contact_laws.md)."""

    gstar: float
    mu: float
    shear: bool = False
    keeps_history = True
    is_friction = True

    def words(self) -> str:
        return f"{'shear' if self.shear else 'mindlin'} {rounded(self.gstar)} {rounded(self.mu)}"


@dataclass(frozen=True)
class Coulomb(Law):
    """Coulomb friction: T = mu N, always sliding."""

    mu: float
    keeps_history = True
    is_friction = True

    def words(self) -> str:
        return f"coulomb {rounded(self.mu)}"


@dataclass(frozen=True)
class StiffnessBond(Law):
    """The stiffness bond model, eqs. (35)-(37) (laws/bond_stiffness.h): the pair's mixed
    K_N and K_T, its strengths sig_N and sig_T (eq. 30, or Rankine's eq. 42 on sig_N), and
    the friction coefficient of its broken and unbonded contacts; the pair's only law."""

    kn: float
    kt: float
    sig_n: float
    sig_t: float
    mu: float
    rankine: bool
    expansion: float = 0.0      # the pair's mean T_expansion (1/K), with temperature stages
    keeps_history = True
    is_friction = True          # its tangential springs and moments read the velocities

    def words(self) -> str:
        return (f"stiffness {rounded(self.kn)} {rounded(self.kt)} {rounded(self.sig_n)} "
                f"{rounded(self.sig_t)} {rounded(self.mu)} {int(self.rankine)}"
                + (f" expansion {rounded(self.expansion)}" if self.expansion else ""))


@dataclass(frozen=True)
class Sinter(Law):
    """The sintering mode's necks, eqs. (43)-(44) and (50) (laws/sintering.h): the model
    (1 Parhami_Mc_Meeking, 2 Bouvard_Pan), gamma_s (J/m^2), the dihedral angle psi (deg),
    alpha, A = Omega delta_b D_0b / k (m^5 K / (J s)), Q_b / R (K), the c^2 of the first
    neck and mu of eq. (50); the pair's only law."""

    model: int
    gamma: float
    psi: float
    alpha: float
    mobility: float
    activation: float
    c2: float
    mu: float
    keeps_history = True
    is_friction = True          # its viscous forces read the velocities

    def words(self) -> str:
        return (f"sinter {self.model} {rounded(self.gamma)} {rounded(self.psi)} "
                f"{rounded(self.alpha)} {rounded(self.mobility)} {rounded(self.activation)} "
                f"{rounded(self.c2)} {rounded(self.mu)}")


@dataclass(frozen=True)
class PairLaws:
    """The laws of one material pair: Hertz (none with the stiffness bond model) and, in
    pair_coeff's order, the others."""

    hertz: Hertz | None
    others: tuple[Law, ...] = ()

    def words(self) -> str:
        laws = (self.hertz, *self.others) if self.hertz is not None else self.others
        return " ".join(law.words() for law in laws)

    @property
    def keeps_history(self) -> bool:
        return any(law.keeps_history for law in self.others)

    @property
    def has_friction(self) -> bool:
        return any(law.is_friction for law in self.others)


@dataclass(frozen=True)
class ContactModel:
    """The laws of every material pair (i <= j, dp3D's material numbers) of the scene."""

    pairs: dict[tuple[int, int], PairLaws]

    def __getitem__(self, pair: tuple[int, int]) -> PairLaws:
        return self.pairs[pair]

    @property
    def keeps_history(self) -> bool:
        """Whether pair dp3d keeps a history per contact (its init_style says the same)."""
        return any(p.keeps_history for p in self.pairs.values())

    @property
    def has_friction(self) -> bool:
        """Whether some pair has friction: the ghosts' velocities are then communicated."""
        return any(p.has_friction for p in self.pairs.values())
