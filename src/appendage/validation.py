"""Checks of user input that raise a ``ValueError`` naming the parameter and its allowed range."""

import numbers

import numpy as np


def _real(name, value, allowed):
    """``value`` as a float, or a ValueError unless it is a real number (not a bool); ``allowed``
    completes the message "``name`` must be a real number ..."."""
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise ValueError(f"{name} must be a real number {allowed}, got {value!r}")
    return float(value)


def positive(name, value):
    """Return ``value`` as a float, or raise unless it is a finite number > 0."""
    value = _real(name, value, "> 0")
    if not (np.isfinite(value) and value > 0):
        raise ValueError(f"{name} must be a finite number > 0, got {value!r}")
    return value


def finite(name, value):
    """Return ``value`` as a float, or raise unless it is a finite real number."""
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise ValueError(f"{name} must be a finite real number, got {value!r}")
    value = float(value)
    if not np.isfinite(value):
        raise ValueError(f"{name} must be a finite real number, got {value!r}")
    return value


def nonzero(name, value, meaning):
    """Return ``value`` as a float, or raise unless it is a finite real number other than 0;
    ``meaning`` says why 0 is not allowed."""
    value = finite(name, value)
    if value == 0:
        raise ValueError(f"{name} must be a finite real number other than 0 ({meaning}), got 0")
    return value


def count(name, value, upper, lower=1):
    """Return ``value`` as an int, or raise unless it is an integer in [lower, upper]."""
    if isinstance(value, bool) or not isinstance(value, numbers.Integral):
        raise ValueError(f"{name} must be an integer in [{lower}, {upper}], got {value!r}")
    if not lower <= value <= upper:
        raise ValueError(f"{name} must be an integer in [{lower}, {upper}], got {value}")
    return int(value)


def finite_vector(name, values, bound=None):
    """Return ``values`` as a 1-D float array with at least one entry, all finite (and at most
    ``bound`` in magnitude if given)."""
    message = f"{name} must be a non-empty 1-D sequence of finite numbers, got {values!r}"
    if isinstance(values, (list, tuple)) and any(isinstance(v, (bool, np.bool_)) for v in values):
        raise ValueError(message)
    try:
        array = np.asarray(values, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(message) from None
    if (array.ndim != 1 or array.size == 0 or np.asarray(values).dtype == bool
            or not np.all(np.isfinite(array))):
        raise ValueError(message)
    if bound is not None and np.abs(array).max() > bound:
        raise ValueError(f"{name} must lie in [-{bound:g}, {bound:g}], got an entry of "
                         f"{array[np.abs(array).argmax()]:g}")
    return array


def times(t, t_end):
    """Return ``t`` as a strictly increasing 1-D array inside [0, t_end], or raise."""
    array = np.atleast_1d(finite_vector("t", np.atleast_1d(t)))
    if np.any(np.diff(array) <= 0):
        raise ValueError("t must be strictly increasing")
    if array[0] < 0 or array[-1] > t_end:
        raise ValueError(
            f"t must lie in [0, t_end] = [0, {t_end:g}] s, got [{array[0]:g}, {array[-1]:g}]"
        )
    return array


def all_finite(name, array):
    """Return ``array`` unchanged, or raise if any entry is NaN or infinite."""
    if not np.all(np.isfinite(array)):
        raise FloatingPointError(f"{name} has non-finite values; the computation broke down")
    return array


def nonnegative(name, value):
    """Return ``value`` as a float, or raise unless it is a finite number ≥ 0."""
    value = _real(name, value, ">= 0")
    if not (np.isfinite(value) and value >= 0):
        raise ValueError(f"{name} must be a finite number >= 0, got {value!r}")
    return value


def fraction(name, value):
    """Return ``value`` as a float, or raise unless it is a real number in [0, 1)."""
    value = _real(name, value, "in [0, 1)")
    if not 0 <= value < 1:
        raise ValueError(f"{name} must be a real number in [0, 1), got {value!r}")
    return value
