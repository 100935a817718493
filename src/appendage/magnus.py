"""A frequency-independent integrator of Eq. 7 / Eq. 35: a modified Magnus method with Filon
quadrature, in the stretched time s = ∫ L^(-p/2) dt.

Why not Runge-Kutta: the modal frequencies grow as ω_i ∝ L^(-p/2) (p = 4 beam, p = 1 tether), and
an explicit stepper must resolve the fastest period, so its cost grows with ω_n. In s every bare
frequency √k_i is constant; with q = (√k f, df/ds), df/ds = L^(p/2) ḟ, Eq. 7 becomes

    dq/ds = M(s) q,   M = S [[0, I], [L^p K, L^(p/2) (G + (p/2)(L̇/L) I)]] S⁻¹,  S = diag(√k, 1)

whose only variation comes from the slow terms (L̇/L, L̈/L and the stiffness beyond the bare law),
which change on the scale d(ln L) ≈ 1.

One step [s_a, s_a + h] (u = (s - s_a)/h):

1. M is evaluated at four Gauss-Legendre nodes in t and fitted by a cubic P(u); the frozen matrix
   M̄ = P(1/2) is diagonalised, M̄ = V diag(λ) V⁻¹ (scipy.linalg.eig).
2. In the interaction picture q = exp(u h M̄) x, dx/du = R(u) x with
   R = h exp(-u h M̄) (P(u) - M̄) exp(u h M̄): small (O(h²) integrated) but oscillatory.
3. Its Magnus series is summed to second order: Ω1 = ∫R exactly for the cubic P (Filon
   quadrature: in the eigenbasis the integrals ∫(u - 1/2)^j exp(θ u) du have closed forms), and
   Ω2 = ½∫∫[R(u1), R(u2)] likewise for the linear part of P. Then q(s_a + h) = V e^(hλ) V⁻¹ ...,
   precisely x(1) = expm(Ω1 + Ω2) x(0) (scipy.linalg.expm).

The local error is O(h⁵) with a constant set by the slow terms alone, not by ω, so the method is of
order 4 and its step count does not grow with the mode number (measured: order 4.4 on the soft
beam of ``studies.cost``; 186, 189 and 191 steps for n = 3, 10 and 20 on the paper's exponential
case at rtol 1e-8). References: Magnus 1954, Comm. Pure Appl.
Math. 7, 649; Iserles 2002, "On the global error of discretization methods for highly-oscillatory
ordinary differential equations", BIT 42, 561 (modified Magnus, Filon quadrature); Hochbruck and
Lubich 1999, "Exponential integrators for quantum-classical molecular dynamics", BIT 39, 620.

Step size: two estimates of a step's local error, both at its end, are each kept below ``rtol``
times the largest state so far, in displacement units (f and (df/ds)/√k, times (L/L0)^e where
that exceeds 1, so that a retracting beam's deflection u = L^e Σ f_i φ_i is held too), and the
step is rescaled by (rtol/estimate)^(1/4):

- Ω2's contribution, V e^(hλ) Ω2 z, the local error of the same step without it (an embedded
  pair of orders 3 and 4);
- the change to Ω1(1) z of a quintic fit of M (through the step's four nodes, the previous step's
  last node and the step's end: one evaluation more a step): the error of the cubic's Filon
  quadrature, which Ω2 does not see. Where Ω1 carries the amplitude's change over a long step
  it dominates: 15 times Ω2's on the steps of 2e4 rad of a thousandfold retraction (below).

Dense output at the requested times costs a few matrix products per step, not a step each:
x(u) = exp(Ω1(u)) x(0) + u δ with the partial Filon integrals of the quintic fit (whose error
inside the step the cubic's, exact over the whole step only, exceeded 20 times) and
δ = x(1) - exp(Ω1(1)) x(0), the dropped Ω2(u) spread linearly over the step.

Measured: the paper's four cases (n = 3, 20 001 outputs) at rtol 1e-6, 1e-8, 1e-10 within 1.05
rtol of the peak deflection against DOP853 at 1e-13 (square-linear: Eq. 29, round-off); the
randomized differential test ``appendage.fuzz`` (600 valid cases, beams and tethers, every law
and switch, n = 1 to 8, slowness 1e-4 to 10, up to 5e4 periods, rtol 1e-10 to 1e-5): error /
rtol median 0.055, 99 % 1.9, largest 6.6 (where DOP853 took over), none above 10; 92 handed to
DOP853, none warned, 18 excluded (references not confirmed).

Limits: the frozen matrix must be diagonalisable with a well-conditioned eigenbasis. Near a
defective M̄ (an eigenvalue pair crossing critical damping) the frozen point is moved inside the
step (the step is then of order 3); if no point of the step gives a condition number below
``MAX_CONDITION``, the step is halved. The method needs a monotone or constant L, and it gains
nothing where the slow terms are not slow: where the slowness abs(L̇/L)/ω_1 (``slowness``) exceeds
``MAX_SLOWNESS`` = 1, its estimates fail (805 and 220 rtol at rtol 1e-10 on deployments whose
slowness reaches 1e3 and 3.5e3) and ``integrate`` hands the case to DOP853
(``numerical.FALLBACK_RTOL``), saying so in the solution's message; if the fastest mode turns
more than ``numerical.FALLBACK_PHASE`` rad, it keeps this integrator and warns
(``ErrorControlWarning``). The round-off of the phase, ε Φ_n, bounds any double-precision
solution (1.2e-10 of the peak on a uniform beam retracted a thousandfold over 3.5e5 rad,
ε Φ_1 = 7.8e-11, at rtol 1e-12): where ε Φ_n exceeds ``rtol`` the integrator warns
(``ErrorControlWarning``).

No library provides this integrator (scipy's solve_ivp steppers are explicit or implicit
Runge-Kutta/BDF methods that resolve every period); it is written here from scipy.linalg's eig and
expm and scipy.special's Gauss-Legendre nodes.
"""

import warnings
from functools import cache
from math import factorial

import numpy as np
from scipy.integrate import quad
from scipy.linalg import eig, expm
from scipy.special import roots_legendre
from threadpoolctl import threadpool_limits

_NODES = 4
"""Gauss-Legendre nodes per step at which the coefficients are evaluated (a cubic fit of M)."""


_CLOCK_NODES = 12
"""Gauss-Legendre nodes for s = ∫ L^(-p/2) dt over a step (|Δ ln L| ≤ MAX_LOG_STEP): round-off."""

MAX_LOG_STEP = 0.5
"""Largest change of ln L in one step."""

MAX_CONDITION = 1e6
"""Largest condition number of the frozen matrix's eigenvector basis accepted."""

MAX_SLOWNESS = 1.0
"""Largest slowness abs(L̇/L)/ω_1 over the run (``slowness``) at which ``integrate`` uses this
integrator; above it, DOP853 (see ``numerical.integrate``)."""

ROUND_OFF = float(np.finfo(float).eps)
"""ε of double precision: the relative round-off of a phase."""


class ErrorControlWarning(RuntimeWarning):
    """The integrator ran where its error control does not hold: the round-off of the phase
    exceeds rtol, or the slow terms are not slow and DOP853 would take too long."""


def slowness(case, t_end):
    """The largest abs(L̇/L)/ω_1 over [0, ``t_end``] (ω_1 = √k_1 L^(-p/2), the bare frequency of
    mode 1): a power of L under each law, so the larger of its values at the two ends."""
    k, p = case.system.stiffness_law(1)
    L, rate, _ = case.schedule.relative_rates(np.array([0.0, t_end]))
    return float((np.abs(rate) * L ** (p / 2.0)).max() / np.sqrt(k[0]))


def phase(case, t_end, n):
    """Φ_n = √k_n ∫ L^(-p/2) dt over [0, ``t_end``] (rad): the bare phase of mode ``n``, by
    scipy.integrate.quad (for a cost estimate)."""
    k, p = case.system.stiffness_law(n)
    s, _ = quad(lambda t: case.schedule.relative_rates(t)[0] ** (-p / 2.0), 0.0, t_end,
                limit=200)
    return float(np.sqrt(k[-1]) * s)


_SLIVER = 1e-6
"""A step that would leave less than this fraction of itself before t_end is stretched to it."""

MAX_STEPS = 20_000
"""Accepted steps after which the integration gives up."""

_SERIES_TERMS = 14
"""Terms of the series in β of W(α, β) for |β| < 1/2 (2^-14/14! < 1e-15)."""

_CENTRES = (0.5, 0.3, 0.7, 0.15, 0.85)
"""Where the frozen matrix is taken in a step (u = 1/2 unless that is nearly defective)."""


@cache
def _gauss(count):
    x, w = roots_legendre(count)
    return (x + 1.0) / 2.0, w / 2.0


def _moments(x, top):
    """m_j(x) = ∫_0^1 u^j e^(xu) du for j = 0..top, complex x of any shape -> (top + 1,) + shape.

    Taylor series (20 terms) for |x| < 1; elsewhere the upward recursion m_j = (e^x - j m_(j-1))/x,
    which amplifies round-off by at most Π j/|x| (≤ 6 for top ≤ 3; used for larger top only where
    |x| > top); 50-node Gauss-Legendre quadrature in between."""
    x = np.asarray(x, dtype=complex)
    out = np.empty((top + 1,) + x.shape, dtype=complex)
    size = np.abs(x)
    small = size < 1.0
    upward = ~small if top <= 3 else size > top
    middle = ~(small | upward)
    if small.any():
        xs = x[small]
        term = np.ones_like(xs)
        sums = np.zeros((top + 1,) + xs.shape, dtype=complex)
        j = np.arange(top + 1).reshape((-1,) + (1,) * xs.ndim)
        for k in range(20):
            sums += term / (j + k + 1)
            term = term * xs / (k + 1)
        out[:, small] = sums
    if upward.any():
        xu = x[upward]
        ex = np.exp(xu)
        m = (ex - 1.0) / xu
        out[0, upward] = m
        for j in range(1, top + 1):
            m = (ex - j * m) / xu
            out[j, upward] = m
    if middle.any():
        nodes, weights = _gauss(50)
        values = np.exp(np.multiply.outer(x[middle], nodes)) * weights
        out[:, middle] = np.stack([values @ nodes**j for j in range(top + 1)])
    return out


def _exp_times(omega, z):
    """expm(Ω) z: for ‖Ω‖₁ ≤ 1/2 (every step but the crudest) by its Taylor series on the vector
    (terms below 1e-17 of z dropped; cheaper than forming expm), else by scipy.linalg.expm."""
    if np.linalg.norm(omega, 1) > 0.5:
        return expm(omega) @ z
    total, term = z.astype(complex), z
    for k in range(1, 30):
        term = omega @ term / k
        total += term
        if np.abs(term).max() <= 1e-17 * np.abs(z).max():
            break
    return total


def _exp_rows(apply, Y):
    """The rows exp(Ω_i) Y_i of Y (m, N), ``apply(Y)`` giving the rows Ω_i Y_i: the Taylor series,
    stopped when a term falls below 1e-17 of Y."""
    total = term = np.asarray(Y, dtype=complex)
    size = np.abs(total).max()
    for k in range(1, 30):
        term = apply(term) / k
        total = total + term
        if np.abs(term).max() <= 1e-17 * size:
            break
    return total


_BINOMIAL = np.array([[1, 0, 0, 0], [-0.5, 1, 0, 0], [0.25, -1, 1, 0], [-0.125, 0.75, -1.5, 1]])
"""(u - 1/2)^k = Σ_j _BINOMIAL[k, j] u^j, k = 0..3."""


def _centred(x, upto=1.0):
    """e_k(x) = ∫_0^upto (u - 1/2)^k e^(xu) du for k = 0..3, shape (4,) + the broadcast shape of x
    and ``upto``. With u = upto v it is upto Σ_j c_kj upto^j m_j(upto x)."""
    upto = np.asarray(upto, dtype=float)
    m = _moments(x * upto, 3)
    m = m * upto[None] ** np.arange(4.0).reshape((4,) + (1,) * (m.ndim - 1))
    return upto * np.tensordot(_BINOMIAL, m, axes=(1, 0))


def _series_table(theta):
    """S_k(α) with W(α, β) = Σ_k β^k / k! S_k(α) (see ``_omega2``), k = 0..K-1, for α = theta."""
    top = _SERIES_TERMS + 2
    m = _moments(theta, top)
    k = np.arange(_SERIES_TERMS).reshape((-1,) + (1,) * theta.ndim)
    factorial = np.cumprod(np.concatenate([[1.0], np.arange(1.0, _SERIES_TERMS)]))
    factorial = factorial.reshape(k.shape)
    table = (m[3:] / (k + 2) - m[2:-1] * (0.5 / (k + 1) + 0.5 / (k + 2))
             + m[1:-2] / (4.0 * (k + 1)))
    return table / factorial


def _omega2(theta, D1, E):
    """Ω2 = ½ ∫_0^1 du1 ∫_0^u1 du2 [R(u1), R(u2)] for R_ab(u) = D1_ab (u - 1/2) e^(θ_ab u), in the
    eigenbasis: Ω2_ac = ½ Σ_b D1_ab D1_bc [W(θ_ab, θ_bc) - W(θ_bc, θ_ab)] with
    W(α, β) = ∫∫_(u2<u1) (u1 - 1/2)(u2 - 1/2) e^(α u1 + β u2)
            = [β e_2(α + β) - e_1(α + β) + (β/2 + 1) e_1(α)] / β²     (|β| ≥ 1/2),
    W(α, 0) = [e_3(α) - e_1(α)/4] / 2 (a mode with itself), and for other |β| < 1/2 the series
    Σ_k β^k/k! ∫(u1 - 1/2) e^(α u1) P_k(u1) du1 with P_k(u) = u^(k+2)/(k+2) - u^(k+1)/(2(k+1)),
    in the moments m_j(α). Here α + β = θ_ac."""
    E1, E2, E3 = E[1], E[2], E[3]
    close = np.abs(theta) < 0.5
    safe = np.where(close, 1.0, theta)
    beta1, beta2 = safe[None, :, :], safe[:, :, None]
    # W1[a,b,c] = W(θ_ab, θ_bc), W2[a,b,c] = W(θ_bc, θ_ab)
    W1 = (beta1 * E2[:, None, :] - E1[:, None, :] + (beta1 / 2 + 1) * E1[:, :, None]) / beta1**2
    W2 = (beta2 * E2[:, None, :] - E1[:, None, :] + (beta2 / 2 + 1) * E1[None, :, :]) / beta2**2
    same = np.arange(len(theta))
    W1[:, same, same] = W2[same, same, :] = (E3 - E1 / 4.0) / 2.0
    close[same, same] = False
    if close.any():
        k = np.arange(_SERIES_TERMS)[:, None]
        b, c = np.nonzero(close)      # W1 where |θ_bc| < 1/2: Σ_k θ_bc^k S_k(θ_ab)
        W1[:, b, c] = np.einsum("kp,kap->ap", theta[b, c][None, :] ** k,
                                _series_table(theta[:, b]))
        a, b = np.nonzero(close)      # W2 where |θ_ab| < 1/2: Σ_k θ_ab^k S_k(θ_bc)
        W2[a, b, :] = np.einsum("kp,kpc->pc", theta[a, b][None, :] ** k,
                                _series_table(theta[b, :]))
    return 0.5 * np.einsum("abc,bc->ac", D1[:, :, None] * (W1 - W2), D1)


_POWER_TERMS = 16
"""Terms of the series in θ of ψ_j(θ; u) for |θ| < 1 (they fall as (|θ|/2)^k / k!)."""


def _close_weights(u, theta, D):
    """Σ_j D_j ψ_j(θ; u) e^(-θ/2) for pairs with |θ| < 1, shape (m, pairs), from
    ψ_j = e^(θ/2) Σ_k θ^k/k! [c^(j+k+1) - (-1/2)^(j+k+1)] / (j + k + 1), c = u - 1/2: a product
    of the powers of c (m × I) with coefficients (I × pairs)."""
    top = len(D) + _POWER_TERMS
    i = np.arange(1, top + 1)
    powers = (u - 0.5)[:, None] ** i - (-0.5) ** i                     # (m, I)
    k = np.arange(_POWER_TERMS)[:, None]
    series = theta[None, :] ** k / np.vectorize(factorial)(k)          # θ^k / k!, (K, pairs)
    coefficients = np.zeros((top, theta.size), dtype=complex)
    for j in range(len(D)):
        coefficients[j:j + _POWER_TERMS] += D[j] * series / (j + k + 1)
    return powers @ coefficients


class _Step:
    """One modified-Magnus step over [t_a, t_b]: its frozen eigensystem and Filon data, the state
    at its end, and dense output inside it."""

    def __init__(self, problem, t_a, t_b, q_a):
        self.t_a, self.t_b, self.q_a = t_a, t_b, q_a
        self.h = problem.stretch(t_a, np.array([t_b]))[0]
        nodes, _ = _gauss(_NODES)
        self.t_nodes = t_a + (t_b - t_a) * nodes
        self.M_nodes = problem.matrices(self.t_nodes)
        u = problem.stretch(t_a, self.t_nodes) / self.h
        N = q_a.size
        coefficients = np.linalg.solve(np.vander(u - 0.5, _NODES, increasing=True),
                                       self.M_nodes.reshape(_NODES, -1)).reshape(_NODES, N, N)
        for centre in _CENTRES:
            frozen = np.tensordot((centre - 0.5) ** np.arange(_NODES), coefficients, axes=1)
            lam, V = eig(frozen)
            Vinv = np.linalg.inv(V)
            if np.linalg.norm(V, 1) * np.linalg.norm(Vinv, 1) <= MAX_CONDITION:
                break
        else:
            self.failed = True
            return
        self.failed = False
        C = coefficients.copy()
        C[0] -= frozen
        self.D = Vinv @ C @ V                              # D_j in the eigenbasis
        self.lam, self.V, self.Vinv, self.frozen = lam, V, Vinv, frozen
        self.theta = self.h * (lam[None, :] - lam[:, None])
        E = _centred(self.theta)
        omega1 = self.h * np.einsum("jab,jab->ab", self.D, E)
        omega2 = self.h**2 * _omega2(self.theta, self.D[1], E)
        self.z_a = Vinv @ q_a
        growth = np.exp(self.h * lam)
        x_b = _exp_times(omega1 + omega2, self.z_a)
        self.q_b = (V @ (growth * x_b)).real
        self.estimate = np.abs(problem.weights(t_b) * (V @ (growth * (omega2 @ self.z_a)))).max()
        self.x_b, self.omega1 = x_b, omega1
        self.dense_D = None

    def fit_dense(self, problem, before):
        """Fit M for the dense output by a quintic through the step's four nodes, its end t_b and
        ``before``, the (time, M) of the previous step's last node, or its start t_a if None.
        Returns the evaluations of the coefficients spent (1 or 2).

        The step's own cubic integrates exactly only over the whole step (Gauss-Legendre): inside
        it its error reached 20 δ (measured on a step over 200 periods of a retraction)."""
        ends = [self.t_b] if before else [self.t_a, self.t_b]
        evaluated = problem.matrices(np.array(ends))
        if before:
            times = [before[0], *self.t_nodes, self.t_b]
            values = [before[1], *self.M_nodes, evaluated[0]]
        else:
            times = [self.t_a, *self.t_nodes, self.t_b]
            values = [evaluated[0], *self.M_nodes, evaluated[1]]
        u = problem.stretch(self.t_a, np.array(times)) / self.h
        N = len(self.q_a)
        C = np.linalg.solve(np.vander(u - 0.5, len(u), increasing=True),
                            np.array(values).reshape(len(u), -1)).reshape(len(u), N, N)
        C[0] -= self.frozen
        self.dense_D = self.Vinv @ C @ self.V
        return len(ends)

    def quadrature_error(self, problem):
        """The difference that the quintic of ``fit_dense`` makes to Ω1(1) x(0), at the step's end
        and in the weights of ``problem.weights``: an estimate of the error of the cubic's Filon
        quadrature, which the estimate from Ω2 leaves out (on a thousandfold retraction, 15 times
        that estimate, where Ω1 carried the amplitude's change over a step of 2e4 rad)."""
        grow = np.exp(self.h * self.lam)
        quintic = self._omega1_rows(np.array([1.0]), grow[None, :], self.dense_D)
        change = quintic(self.z_a[None, :])[0] - self.omega1 @ self.z_a
        return np.abs(problem.weights(self.t_b) * (self.V @ (grow * change))).max()

    def dense(self, problem, t):
        """The states at times t inside the step, x(u) = exp(Ω1(u)) x(0) + u δ with the partial
        Ω1(u) = h Σ_j D_j ∘ ψ_j(θ; u), ψ_j(θ; u) = ∫_0^u (v - 1/2)^j e^(θv) dv of the quintic
        fit of ``fit_dense`` (made here if it was not), and δ = x(1) - exp(Ω1(1)) x(0), which
        carries the dropped Ω2(u) linearly in u. (The first-order x(u) = (I + Ω1(u)) x(0)
        dropped Ω1(u)²/2, uncontrolled: measured 6e3 rtol inside the steps of a long retraction
        whose step ends were within 7 rtol.)"""
        if self.dense_D is None:
            self.fit_dense(problem, None)
        u = np.append(problem.stretch(self.t_a, t) / self.h, 1.0)
        grow = np.exp(np.outer(u * self.h, self.lam))                  # e^(u h λ_b), (m, N)
        z = _exp_rows(self._omega1_rows(u, grow, self.dense_D),
                      np.broadcast_to(self.z_a, grow.shape))
        z = z[:-1] + u[:-1, None] * (self.x_b - z[-1])[None, :]
        return (grow[:-1] * z) @ self.V.T

    def _omega1_rows(self, u, grow, D):
        """The function Y -> the rows Ω1(u_i) Y_i, Y of shape (m, N), for the partial Ω1(u).

        For |θ_ab| ≥ 1, ψ_j = e^(θu) Q_j(u) - Q_j(0), Q_j(v) = Σ_i (-1)^i j!/(j-i)! (v - 1/2)^(j-i)
        θ^(-i-1), and e^(θ_ab u) = e^(-uhλ_a) e^(uhλ_b), so Ω1(u) Y costs len(D) + 1 (m × N) by
        (N × N) products; for |θ| < 1 (a mode with itself) a series in θ (``_close_weights``)."""
        count = len(D)
        close = np.abs(self.theta) < 1.0
        with np.errstate(divide="ignore", invalid="ignore"):
            inverse = np.where(close, 0.0, 1.0 / self.theta)
        H = [sum((-1.0) ** (j - p) * factorial(j) / factorial(p) * D[j]
                 * inverse ** (j - p + 1) for j in range(p, count)) for p in range(count)]
        at_start = sum((-0.5) ** p * H[p] for p in range(count))
        powers = [(u - 0.5)[:, None] ** p for p in range(count)]
        a, b = np.nonzero(close)
        theta = self.theta[a, b]
        pairs = (_close_weights(u, theta, D[:, a, b]) * np.exp(theta / 2.0)
                 if a.size else None)

        def rows(Y):
            moved = grow * Y
            w = sum(powers[p] * (moved @ H[p].T) for p in range(count)) / grow
            w = w - Y @ at_start.T
            if pairs is not None:
                np.add.at(w.T, a, (pairs * Y[:, b]).T)
            return self.h * w

        return rows


class _Problem:
    """Eq. 7 / Eq. 35 in the stretched time s: the scaled matrix M at times t, and s increments."""

    def __init__(self, case, n):
        self.coefficients = case.system.coefficients(n, case.schedule)
        k, self.p = case.system.stiffness_law(n)
        self.root_k = np.sqrt(k)
        self.schedule = case.schedule
        self.L0 = case.schedule.L0
        self.length_exponent = case.system.length_exponent
        self.n = n

    def weights(self, t):
        """The weights of the state at time t in which the error is measured: displacement
        units, f_i and (df/ds)_i / √k_i, times (L/L0)^e where that exceeds 1 (e of u = L^e Σ f_i
        φ_i: a retracting beam), so that both f and the deflection are held to rtol."""
        L = self.schedule.relative_rates(np.asarray(t, dtype=float))[0]
        growth = max(1.0, float((L / self.L0) ** self.length_exponent))
        return np.concatenate([growth / self.root_k, growth / self.root_k])

    def stretch(self, t_a, t):
        """s(t) - s(t_a) = ∫_(t_a)^t L^(-p/2) dt by Gauss-Legendre quadrature, t an array."""
        nodes, weights = _gauss(_CLOCK_NODES)
        t = np.asarray(t, dtype=float)
        times = t_a + np.multiply.outer(t - t_a, nodes)
        L, _, _ = self.schedule.relative_rates(times)
        return (t - t_a) * (L ** (-self.p / 2.0) @ weights)

    def matrices(self, t):
        """M at each time of t, shape (len(t), 2n, 2n)."""
        n, p, w = self.n, self.p, self.root_k
        out = np.zeros((len(t), 2 * n, 2 * n))
        L, rate, _ = self.schedule.relative_rates(t)
        for index, time in enumerate(t):
            K, G = self.coefficients(time)
            out[index, :n, n:] = np.diag(w)
            out[index, n:, :n] = L[index] ** p * K / w[None, :]
            damping = G + (p / 2.0) * rate[index] * np.eye(n)
            out[index, n:, n:] = L[index] ** (p / 2.0) * damping
        return out

    def to_state(self, t, f, fdot):
        L = self.schedule.relative_rates(np.asarray(t, dtype=float))[0]
        return np.concatenate([self.root_k * f, L ** (self.p / 2.0) * fdot])

    def from_states(self, t, q):
        """(f, ḟ), shape (n, len(t)) each, from states q of shape (len(t), 2n)."""
        L = self.schedule.relative_rates(np.asarray(t, dtype=float))[0]
        n = self.n
        return q[:, :n].T / self.root_k[:, None], q[:, n:].T / L ** (self.p / 2.0)


def magnus(case, t, n, rtol, reached=None):
    """The integrator of this module on ``case`` with ``n`` modes at the output times ``t``
    (checked, t[-1] > 0). ``reached(t)``, if given, is called with the time of each accepted step
    (a progress bar).

    Returns (f, ḟ, steps, evaluations, failure): f and ḟ (shape (n, k)) at the first k output
    times, all of them unless the integration failed; the accepted steps; the evaluations of the
    coefficients (K, G), four per step attempted (rejected ones included) and one more per step
    that passes the first estimate (two for the first); and failure, None or
    the reason the step size collapsed (the solution then stops at the last accepted step).

    BLAS is held to one thread meanwhile: its matrices are at most 40 × 40, where threads only add
    overhead, and under load they made a run ten times slower (measured)."""
    with threadpool_limits(limits=1, user_api="blas"):
        return _integrate(case, t, n, rtol, reached or (lambda _t: None))


def _integrate(case, t, n, rtol, reached):

    problem = _Problem(case, n)
    f0, fdot0 = case.initial_state(n)
    q = problem.to_state(0.0, f0, fdot0)
    scale = max(np.abs(problem.weights(0.0) * q).max(), np.finfo(float).tiny)
    schedule, t_end = case.schedule, t[-1]
    L0, rate0, _ = schedule.relative_rates(np.array(0.0))
    dt = min(t_end, 0.05 / abs(rate0)) if rate0 != 0 else t_end
    t_a, steps, evaluations, failure = 0.0, [], 0, None
    while t_a < t_end:
        if dt >= (1.0 - _SLIVER) * (t_end - t_a):   # no sliver of rounding left at the end
            dt = t_end - t_a
        L_a = schedule.relative_rates(np.array(t_a))[0]
        while abs(np.log(schedule.relative_rates(np.array(t_a + dt))[0] / L_a)) > MAX_LOG_STEP:
            dt /= 2.0
        if len(steps) > MAX_STEPS or dt <= 1e-12 * t_end:
            failure = (f"method='magnus' cannot meet rtol = {rtol:g}: the step fell to "
                       f"{dt:.3g} s at t = {t_a:.6g} s after {len(steps)} steps (it needs the "
                       f"modal frequencies to be fast against L̇/L; try method='DOP853')")
            break
        evaluations += _NODES
        with np.errstate(over="ignore", invalid="ignore"):  # a trial step far too long
            step = _Step(problem, t_a, t_end if dt == t_end - t_a else t_a + dt, q)
        if step.failed or not np.isfinite(step.estimate):
            dt /= 2.0
            continue
        error = step.estimate / scale
        if error <= rtol:
            before = (steps[-1].t_nodes[-1], steps[-1].M_nodes[-1]) if steps else None
            evaluations += step.fit_dense(problem, before)
            error = max(error, step.quadrature_error(problem) / scale)
        if error <= rtol:
            steps.append(step)
            t_a, q = step.t_b, step.q_b
            scale = max(scale, np.abs(problem.weights(t_a) * q).max())
            reached(t_a)
        dt *= min(2.0, max(0.2, 0.9 * (rtol / max(error, 1e-300)) ** 0.25))
    turned = sum(step.h * np.abs(step.lam.imag).max() for step in steps)
    if ROUND_OFF * turned > rtol:
        warnings.warn(f"method='magnus' at rtol = {rtol:g}: the fastest mode turned through "
                      f"{turned:.3g} rad, whose round-off ({ROUND_OFF:.2g} times it, "
                      f"{ROUND_OFF * turned:.2g}) exceeds rtol; the error may too",
                      ErrorControlWarning, stacklevel=4)
    done = t[t <= t_a] if steps else t[t == 0.0]
    states = _dense(problem, steps, done, q_initial=problem.to_state(0.0, f0, fdot0))
    f, fdot = problem.from_states(done, states)
    return f, fdot, len(steps), evaluations, failure


def _dense(problem, steps, t, q_initial):
    """States at the output times t from the accepted steps (t = 0 only, if there are none)."""
    states = np.empty((len(t), 2 * problem.n))
    if not steps:
        states[:] = q_initial
        return states
    ends = np.array([step.t_b for step in steps])
    owner = np.minimum(np.searchsorted(ends, t, side="left"), len(steps) - 1)
    for index in np.unique(owner):
        inside = np.flatnonzero(owner == index)
        step = steps[index]
        at_start = t[inside] == step.t_a
        states[inside[at_start]] = step.q_a
        rest = inside[~at_start]
        if rest.size:
            states[rest] = step.dense(problem, t[rest]).real
    states[t == 0.0] = q_initial
    return states
