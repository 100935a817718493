"""Length laws L(t) with their rates L̇, L̈: uniform (Eq. 9), exponential (Eqs. 17, 37) and
square-linear (Eq. 23)."""

from dataclasses import dataclass
from typing import ClassVar

import numpy as np

from . import validation

_STATIC = "a fixed length is not a deployment or a retrieval"


class Schedule:
    """A length law L(t). Subclasses give ``_length``, ``_rate`` (L̇) and ``_acceleration`` (L̈);
    the public methods check that t is before the length reaches zero. Facts (class attributes):
    ``law``, the law's name in text and case files, and ``constant``, the field of its constant
    besides L0."""

    L0: float
    law: ClassVar[str]
    constant: ClassVar[str]

    def zero_time(self):
        """The first time t > 0 at which L(t) reaches zero (s; ``inf`` if never)."""
        return np.inf

    def check_positive(self, t_end):
        """Raise (ValueError) unless L(t) > 0 for all t in [0, t_end] (s); returns None."""
        if self.zero_time() <= t_end:
            raise ValueError(
                f"{self!r} reaches zero length at t = {self.zero_time():g} s, inside "
                f"[0, t_end = {t_end:g}] s; the length must stay > 0 (choose t_end < "
                f"{self.zero_time():g} s)"
            )

    def _t(self, t):
        t = np.asarray(t, dtype=float)
        if np.any(t >= self.zero_time()):
            raise ValueError(
                f"t must be < {self.zero_time():g} s, where the length of {self!r} reaches zero"
            )
        return t

    def length(self, t):
        """L(t), m."""
        return self._length(self._t(t))

    def rate(self, t):
        """L̇(t), m/s."""
        return self._rate(self._t(t))

    def acceleration(self, t):
        """L̈(t), m/s²."""
        return self._acceleration(self._t(t))

    def relative_rates(self, t):
        """(L, L̇/L, L̈/L) in m, 1/s and 1/s² at a time t already checked to be in range (the
        integrator's fast path)."""
        L = self._length(t)
        return L, self._rate(t) / L, self._acceleration(t) / L


@dataclass(frozen=True)
class Uniform(Schedule):
    """L = L0 + V t (Eq. 9), L0 in m and V in m/s; V > 0 deploys, V < 0 retracts (V ≠ 0)."""

    L0: float
    V: float

    law: ClassVar[str] = "uniform"
    constant: ClassVar[str] = "V"

    def __post_init__(self):
        object.__setattr__(self, "L0", validation.positive("L0", self.L0))
        object.__setattr__(self, "V", validation.nonzero("V", self.V, _STATIC))

    def zero_time(self):
        return -self.L0 / self.V if self.V < 0 else np.inf

    def _length(self, t):
        return self.L0 + self.V * t

    def _rate(self, t):
        return self.V + 0.0 * t

    def _acceleration(self, t):
        return 0.0 * t


@dataclass(frozen=True)
class Exponential(Schedule):
    """L = L0 exp(rate_constant t), L0 in m and rate_constant in 1/s (≠ 0): Eq. 17 with
    b = rate_constant; Eq. 37 with c = -rate_constant (rate_constant < 0 retrieves)."""

    L0: float
    rate_constant: float

    law: ClassVar[str] = "exponential"
    constant: ClassVar[str] = "rate_constant"

    def __post_init__(self):
        object.__setattr__(self, "L0", validation.positive("L0", self.L0))
        object.__setattr__(self, "rate_constant",
                           validation.nonzero("rate_constant", self.rate_constant, _STATIC))

    def _length(self, t):
        return self.L0 * np.exp(self.rate_constant * t)

    def _rate(self, t):
        return self.rate_constant * self._length(t)

    def _acceleration(self, t):
        return self.rate_constant**2 * self._length(t)


@dataclass(frozen=True)
class SquareLinear(Schedule):
    """L² = L0² + c t (Eq. 23), L0 in m and c in m²/s; c > 0 deploys, c < 0 retracts (c ≠ 0)."""

    L0: float
    c: float

    law: ClassVar[str] = "square-linear"
    constant: ClassVar[str] = "c"

    def __post_init__(self):
        object.__setattr__(self, "L0", validation.positive("L0", self.L0))
        object.__setattr__(self, "c", validation.nonzero("c", self.c, _STATIC))

    def zero_time(self):
        return -self.L0**2 / self.c if self.c < 0 else np.inf

    def _length(self, t):
        return np.sqrt(self.L0**2 + self.c * t)

    def _rate(self, t):
        return self.c / (2.0 * self._length(t))

    def _acceleration(self, t):
        return -self.c**2 / (4.0 * self._length(t) ** 3)
