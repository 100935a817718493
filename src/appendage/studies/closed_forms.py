"""The uncoupled closed forms checked against the equations they claim to solve.

Without the coupling, mode i of Eq. 7 (beam) or Eq. 35 (tether) obeys
f̈ + 2 (L̇/L) A_ii ḟ + [(L̈/L) A_ii - (L̇/L)² B_ii + k_i / L^p] f = 0 (with a system's switches,
the diagonals of ``system.axial_force_terms`` as well). In the paper's variable x it takes the form
of Eq. 13 with b = 0,

    y'' + (a/x) y' + (c + d x^(2q)) y / x² = 0,

whose solution Eq. 14 gives: y = x^α Z_ν(β x^q), α = (1 - a)/2, β = d^(1/2)/|q|,
ν = [(1 - a)² - 4c]^(1/2) / (2|q|), Z_ν any solution of Bessel's equation. ``uncoupled_equation``
derives (a, c, d, q) from the system and the length law:

- uniform law (Eqs. 9-12): x = τ = L (Eq. 11), a = 2A_ii, c = -B_ii, d = k_i/V², q = 1 - p/2;
  the beam's Eq. 12 (q = -1, d = β_i²) and the Bessel form Eq. 15;
- exponential law L = L0 e^(r t) (Eqs. 17-20, 37-40): x = (L0/L)^(p/2), so that q = 1;
  a = 1 - 4A_ii/p, c = 4(A_ii - E_ii - B_ii)/p² + 4 K0_ii/(p r)²,
  d = 4(k_i - r² j_i)/(p r L0^(p/2))²;
  the beam's Eq. 19 (x = τ_e = (L_i/L)², Eq. 18; d = β_ie², Eq. 20) and Eq. 21, the tether's
  Eq. 40a (x = τ = (L_o/L)^(1/2), Eq. 38; a = -1, c = -4h_i, d = λ_i², Eq. 40b) and Eq. 41.

``eq13_residual`` is the SymPy form of that check (the pages' rederivation of Eqs. 14, 15 and 21),
``residual`` measures, in mpmath, how well x^α [C_1 J_ν(βx^q) + C_2 Y_ν(βx^q)] solves that
equation (a wrong order shows: Eq. 21b's misprint), ``bessel_solution`` builds the uncoupled
solution from Eq. 14 by a route independent of ``analytical.uncoupled`` (and with any orders),
``scaled_wronskian`` tells the Bessel pairs J_ν, Y_ν and J_ν, J_(-ν) of Eqs. 14a, 15, 21a, 41
apart (DLMF 10.5.1, 10.5.2), and ``pair_fits`` measures what the paper's pair J_ν, J_(-ν) costs in
double precision.
"""

from dataclasses import dataclass
from typing import NamedTuple

import mpmath
import numpy as np
from scipy.special import jv, jvp, yv, yvp

from ..analytical import bessel_arguments
from ..cases import Solution
from ..display import markdown_table
from ..figures import below
from ..schedules import Exponential, Schedule, Uniform

SECOND_SOLUTIONS = ("Y", "J-nu")
"""The second solution paired with J_ν: Y_ν (the package's) or J_(-ν) (the paper's)."""


@dataclass(frozen=True)
class UncoupledEquation:
    """Mode ``mode`` of a case without coupling, as Eq. 13 with b = 0 in the paper's variable
    x = ``scale`` L^``power`` (dimensionless for the exponential law, in m for the uniform one):
    y'' + (a/x) y' + (c + d x^(2q)) y / x² = 0. ``alpha``, ``beta``, ``nu`` are Eq. 14's."""

    mode: int
    a: float
    c: float
    d: float
    q: float
    power: float
    scale: float
    schedule: Schedule

    def x(self, t):
        """The variable x at times ``t`` (s)."""
        return self.scale * self.schedule.length(t) ** self.power

    def xdot(self, t):
        """dx/dt at times ``t`` (s): power x L̇/L."""
        L = self.schedule.length(t)
        return self.power * self.x(t) * self.schedule.rate(t) / L

    @property
    def alpha(self):
        """α = (1 - a)/2 (Eq. 14b): the power of the prefactor x^α, dimensionless."""
        return (1.0 - self.a) / 2.0

    @property
    def beta(self):
        """β = d^(1/2)/|q| (Eq. 14c): the Bessel argument is β x^q (in x's units to the -q)."""
        return np.sqrt(self.d) / abs(self.q)

    @property
    def nu(self):
        """ν = [(1 - a)² - 4c]^(1/2) / (2|q|) (Eq. 14c): the Bessel order, dimensionless."""
        return np.sqrt((1.0 - self.a) ** 2 - 4.0 * self.c) / (2.0 * abs(self.q))


def _mode(case, mode):
    if isinstance(mode, bool) or not isinstance(mode, (int, np.integer)) \
            or not 1 <= mode <= case.n:
        raise ValueError(f"mode must be an integer in [1, {case.n}], got {mode!r}")
    return int(mode) - 1


def uncoupled_equation(case, mode):
    """The uncoupled equation of ``mode`` (1, 2, ...) of ``case`` as Eq. 13 (module docstring):
    an ``UncoupledEquation``. Raises ValueError for a length law without such a form (the
    square-linear Eq. 30, constant-coefficient in ln L²) or a uniform law with a
    length-independent stiffness (``Tether(tether_weight=True)``)."""
    i = _mode(case, mode)
    A, B = (np.diag(m)[i] for m in case.system.matrices(case.n))
    E, j, K0 = case.system.axial_force_terms(case.n)
    E, j, K0 = E[i, i], j[i], K0[i, i]
    k, p = case.system.stiffness_law(case.n)
    k, s = k[i], case.schedule
    if isinstance(s, Uniform):
        # x = L: d/dt = V d/dx, and L̈ = 0 removes the E, j terms
        if K0 != 0:
            raise ValueError("a uniform law with a length-independent stiffness K0 (the tether's "
                             "weight) has no equation of the form of Eq. 13")
        return UncoupledEquation(mode, 2.0 * A, -B, k / s.V**2, 1.0 - p / 2.0, 1.0, 1.0, s)
    if isinstance(s, Exponential):
        # x = (L0/L)^(p/2): ẋ = -(p/2) r x, ẍ = (p/2)² r² x, and k/L^p / ẋ² is constant
        r, power = s.rate_constant, -p / 2.0
        return UncoupledEquation(mode, 1.0 + 2.0 * A / power,
                                 (A - E - B) / power**2 + K0 / (power * r) ** 2,
                                 (k - r**2 * j) / (power * r) ** 2 / s.L0**p, 1.0, power,
                                 s.L0 ** (-power), s)
    raise ValueError(f"the uncoupled equation of a {s!r} is not of the form of Eq. 13 (the "
                     f"square-linear law has the constant-coefficient Eq. 30); Eq. 13 forms exist "
                     f"for the Uniform and Exponential laws")


def eq13_residual(y, x, s, Z, nu, a, b, c, d, p, q):
    """SymPy: the left side of Eq. 13,
    y'' + (a + 2b x^p) y'/x + [c + d x^(2q) + b(a + p - 1) x^p + b² x^(2p)] y / x²,
    for ``y``, an expression in ``x`` and ``Z`` = (Z0, Z1, Z2), symbols for Z_ν(s), Z_ν'(s) and
    Z_ν''(s) at ``s`` (an expression in x, β x^q for Eq. 14), with d/dx by the chain rule through s
    and Z'' eliminated by Bessel's equation, Z'' = -Z'/s - (1 - ν²/s²) Z. For the y of Eq. 14 with
    its α, β, γ, ν the result is 0 (``sympy.simplify``); a wrong order leaves a multiple of Z0."""
    import sympy as sp

    Z0, Z1, Z2 = Z
    ds = sp.diff(s, x)

    def D(e):
        return sp.diff(e, x) + sp.diff(e, Z0) * Z1 * ds + sp.diff(e, Z1) * Z2 * ds

    ode = (D(D(y)) + (a + 2 * b * x**p) / x * D(y)
           + (c + d * x ** (2 * q) + b * (a + p - 1) * x**p + b**2 * x ** (2 * p)) / x**2 * y)
    return ode.subs(Z2, -Z1 / s - (1 - nu**2 / s**2) * Z0)


def _bessel_pair(nu, z, second):
    if second == "Y":
        return mpmath.besselj(nu, z), mpmath.bessely(nu, z)
    return mpmath.besselj(nu, z), mpmath.besselj(-nu, z)


def residual(case, mode, t, order=None, power=None, constants=(1, 0.6), dps=30):
    """How well y = x^α [C_1 J_ν(βx^q) + C_2 Y_ν(βx^q)] solves the uncoupled equation of ``mode``
    of ``case`` (``uncoupled_equation``) at time(s) ``t`` (s): |sum of the four terms of Eq. 13|
    divided by the sum of their magnitudes, with y', y'' by ``mpmath.diffs`` at ``dps`` digits.

    α and ν are Eq. 14's unless ``power`` (α) or ``order`` (ν) replace them; (C_1, C_2) =
    ``constants``. With Eq. 14's the residual is round-off of ``dps`` digits (below 1e-16 at 30);
    an order off by 0.01 leaves ~1e-4 where z = βx^q is of order 10. Returns a float, or an array
    for an array of times."""
    i = _mode(case, mode)
    times = np.atleast_1d(np.asarray(t, dtype=float))
    case.times(np.unique(times))
    eq = uncoupled_equation(case, i + 1)
    result = np.empty(times.shape)
    with mpmath.workdps(dps):
        a, c, d, q = (mpmath.mpf(float(v)) for v in (eq.a, eq.c, eq.d, eq.q))
        alpha = (1 - a) / 2 if power is None else mpmath.mpf(float(power))
        nu = (mpmath.sqrt((1 - a) ** 2 - 4 * c) / (2 * abs(q)) if order is None
              else mpmath.mpf(float(order)))
        beta = mpmath.sqrt(d) / abs(q)
        C1, C2 = (mpmath.mpf(float(v)) for v in constants)

        def y(x):
            J, Y = _bessel_pair(nu, beta * x**q, "Y")
            return x**alpha * (C1 * J + C2 * Y)

        for k, x0 in enumerate(eq.x(times)):
            x0 = mpmath.mpf(float(x0))
            y0, y1, y2 = mpmath.diffs(y, x0, 2)  # y, y', y'' from one set of points
            terms = [y2, a / x0 * y1, c / x0**2 * y0, d * x0 ** (2 * q - 2) * y0]
            result[k] = float(abs(sum(terms)) / sum(abs(term) for term in terms))
    return float(result[0]) if np.ndim(t) == 0 else result


def _basis(x, nu, alpha, beta, q):
    """(y_1, y_2) = x^α (J_ν, Y_ν)(βx^q) and their x-derivatives, in mpmath (Z' = Z_(ν-1) -
    (ν/z) Z_ν, DLMF 10.6.2: half the cost of mpmath's derivative)."""
    x = mpmath.mpf(float(x))
    z, dz = beta * x**q, beta * q * x ** (q - 1)
    values, slopes = [], []
    for bessel in (mpmath.besselj, mpmath.bessely):
        Z = bessel(nu, z)
        dZ = bessel(nu - 1, z) - nu / z * Z
        values.append(x**alpha * Z)
        slopes.append(alpha * x ** (alpha - 1) * Z + x**alpha * dZ * dz)
    return values, slopes


def bessel_solution(case, t, orders=None, dps=30):
    """The uncoupled solution of ``case`` at times ``t`` built from Eqs. 13-14 (module docstring):
    f_i = x^α [C_1 J_ν(βx^q) + C_2 Y_ν(βx^q)] with C_1, C_2 fitted to f_i(0), ḟ_i(0), in mpmath
    at ``dps`` digits. With Eq. 14's orders it is ``uncoupled(case, t, form="bessel")`` reached by
    another route; ``orders`` (one per mode) replace them, to show what a wrong order (Eq. 21b's
    B_ii/4) would do. Returns a ``Solution``."""
    t = case.times(t)
    if orders is not None:
        orders = np.asarray(orders, dtype=float)
        if orders.shape != (case.n,) or not np.all(np.isfinite(orders)):
            raise ValueError(f"orders must be {case.n} finite numbers, one per mode; got "
                             f"{orders!r}")
    f, fdot = np.empty((case.n, len(t))), np.empty((case.n, len(t)))
    for i in range(case.n):
        eq = uncoupled_equation(case, i + 1)
        x, xdot = eq.x(t), eq.xdot(t)
        with mpmath.workdps(dps):
            form = [mpmath.mpf(float(v)) for v in
                    (eq.nu if orders is None else orders[i], eq.alpha, eq.beta, eq.q)]
            (y1, y2), (d1, d2) = _basis(eq.x(0.0), *form)
            xdot0 = mpmath.mpf(float(eq.xdot(0.0)))
            C = mpmath.lu_solve(mpmath.matrix([[y1, y2], [xdot0 * d1, xdot0 * d2]]),
                                mpmath.matrix([case.f0[i], case.fdot0[i]]))
            for k in range(len(t)):
                (y1, y2), (d1, d2) = _basis(x[k], *form)
                f[i, k] = float(C[0] * y1 + C[1] * y2)
                fdot[i, k] = float(xdot[k] * (C[0] * d1 + C[1] * d2))
    return Solution.of(case, t, f, fdot)


def scaled_wronskian(order, second="Y", x=10.0, dps=30):
    """π x W[J_ν, Z](x) / 2 for Z = Y_ν (``second="Y"``: 1 for every ν, DLMF 10.5.2) or J_(-ν)
    (``"J-nu"``: -sin νπ, DLMF 10.5.1, so 0 at an integer ν: the pair is then dependent), with
    the derivatives by ``mpmath.diff`` at ``dps`` digits. ``order`` ν is a real number."""
    if second not in SECOND_SOLUTIONS:
        raise ValueError(f"second must be one of {', '.join(map(repr, SECOND_SOLUTIONS))}; "
                         f"got {second!r}")
    with mpmath.workdps(dps):
        nu, x0 = mpmath.mpf(float(order)), mpmath.mpf(float(x))

        def f1(s):
            return _bessel_pair(nu, s, second)[0]

        def f2(s):
            return _bessel_pair(nu, s, second)[1]

        w = f1(x0) * mpmath.diff(f2, x0) - mpmath.diff(f1, x0) * f2(x0)
        return float(mpmath.pi * x0 * w / 2)


class PairFit(NamedTuple):
    """A Bessel pair fitted in double precision: the condition number of the fitting matrix
    [[J, Z], [J', Z']] at the start, scaled by (π z/2)^(1/2) (1 for a pair as independent as
    cos, sin), and the error at the end relative to the 40-digit solution's envelope."""

    condition: float
    error: float


@dataclass(frozen=True)
class PairRow:
    """``pair_fits`` for one mode of a case: its order and the fits of J_ν, Y_ν (``Y``) and
    J_ν, J_(-ν) (``J_minus_nu``)."""

    case: str
    mode: int
    order: float
    Y: PairFit
    J_minus_nu: PairFit


def pair_fit(order, z_start, z_end, data=(1.0, 0.5), dps=40):
    """Fit C_1 J_ν + C_2 Z_ν to (f, df/dz) = ``data`` at ``z_start`` with scipy.special in double
    precision, for Z = Y_ν and Z = J_(-ν), and compare the value at ``z_end`` with the same fit done
    by mpmath at ``dps`` digits (J_ν, Y_ν). Returns {"Y": PairFit, "J-nu": PairFit}."""
    with mpmath.workdps(dps):
        nu, z0, z1 = (mpmath.mpf(float(v)) for v in (order, z_start, z_end))
        M = mpmath.matrix([[mpmath.besselj(nu, z0), mpmath.bessely(nu, z0)],
                           [mpmath.besselj(nu, z0, 1), mpmath.bessely(nu, z0, 1)]])
        C = mpmath.lu_solve(M, mpmath.matrix([mpmath.mpf(float(v)) for v in data]))
        J1, Y1 = mpmath.besselj(nu, z1), mpmath.bessely(nu, z1)
        exact = float(C[0] * J1 + C[1] * Y1)
        envelope = float(mpmath.norm(C) * mpmath.sqrt(J1**2 + Y1**2))
    seconds = {"Y": (lambda x: yv(order, x), lambda x: yvp(order, x)),
               "J-nu": (lambda x: jv(-order, x), lambda x: jvp(-order, x))}
    fits = {}
    for label, (second, slope) in seconds.items():
        matrix = np.array([[jv(order, z_start), second(z_start)],
                           [jvp(order, z_start), slope(z_start)]])
        constants = np.linalg.solve(matrix, np.asarray(data, dtype=float))
        end = constants[0] * jv(order, z_end) + constants[1] * second(z_end)
        fits[label] = PairFit(float(np.linalg.cond(matrix * np.sqrt(np.pi * z_start / 2))),
                              float(abs(end - exact) / envelope))
    return fits


def pair_fits(case, data=(1.0, 0.5), dps=40):
    """``pair_fit`` for every mode of ``case``, from the Bessel argument at t = 0 to that at
    t_end (``bessel_arguments``): a list of ``PairRow``."""
    orders, z = bessel_arguments(case, [0.0, case.t_end])
    rows = []
    for i, order in enumerate(orders):
        fits = pair_fit(float(order), z[i, 0], z[i, 1], data, dps)
        rows.append(PairRow(case.name, i + 1, float(order), fits["Y"], fits["J-nu"]))
    return rows


def pair_table(rows):
    """The table of ``pair_fits`` rows (of one or more cases): each mode's order, |sin νπ|, and for
    J_ν, J_(-ν) and J_ν, Y_ν the condition number of the fit and the error at the end. The errors
    are round-off, shown as the bound 10⁻¹² they must meet (``figures.below`` raises otherwise):
    a fit of condition number κ loses about κ eps, 1.3e-14 for the paper's worst κ = 60, so the
    bound leaves a margin of 75. Returns an ``IPython.display.Markdown``."""

    def bound(error):
        return below(error, 1e-12).replace("1e-12", "10⁻¹²")

    return markdown_table(
        ["case", "i", "$\\nu_i$", "$\\lvert\\sin\\nu_i\\pi\\rvert$",
         "condition, $J_\\nu, J_{-\\nu}$", "condition, $J_\\nu, Y_\\nu$",
         "end error, $J_\\nu, J_{-\\nu}$", "end error, $J_\\nu, Y_\\nu$"],
        [[r.case, r.mode, f"{r.order:.5f}", f"{abs(np.sin(np.pi * r.order)):.4f}",
          f"{r.J_minus_nu.condition:.1f}", f"{r.Y.condition:.3f}", bound(r.J_minus_nu.error),
          bound(r.Y.error)] for r in rows])
