"""Argument validation shared by every public entry point of flexsym.

Each checker returns the value in its canonical type (``int``, ``float``, a
float64 array) or raises ``ValueError`` naming the argument and what was
expected; the command line turns that into exit status 2 and one line.
numpy scalars (``np.int64``, ``np.float32``) are accepted wherever the
corresponding Python number is; ``bool`` never counts as a number.
"""
from __future__ import annotations

import math
import sys
from numbers import Integral, Real
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    import numpy as np

__all__ = ["mode_number", "integer", "digits", "prec", "positive", "real", "positions", "position"]

_NUMPY_SCALARS: tuple[tuple, tuple, tuple] | None = None


def _numpy_scalars() -> tuple[tuple, tuple, tuple]:
    """NumPy's (integer, bool, floating) scalar types; three empty tuples before NumPy is loaded.

    No NumPy scalar can exist before NumPy is imported, so the checks need not import it
    (the command line's integer checks then run without NumPy: start-up time).
    """
    global _NUMPY_SCALARS
    if _NUMPY_SCALARS is not None:
        return _NUMPY_SCALARS
    np = sys.modules.get("numpy")
    if np is None or not hasattr(np, "floating"):  # not (yet completely) imported
        return (), (), ()
    _NUMPY_SCALARS = ((np.integer,), (np.bool_,), (np.floating,))
    return _NUMPY_SCALARS


def _is_int(value: Any) -> bool:
    np_int, np_bool, _ = _numpy_scalars()
    return isinstance(value, (Integral, np_int)) and not isinstance(value, (bool, np_bool))


def integer(value: Any, name: str, minimum: int | None = None, maximum: int | None = None) -> int:
    """``value`` as an int in [minimum, maximum], else ValueError naming ``name``."""
    if not _is_int(value):
        if isinstance(value, float) and math.isfinite(value) and value == int(value):
            raise ValueError(f"{name} must be an integer, got float {value!r}")
        raise ValueError(f"{name} must be an integer, got {value!r}")
    v = int(value)
    if minimum is not None and v < minimum:
        raise ValueError(f"{name} must be >= {minimum}, got {v}")
    if maximum is not None and v > maximum:
        raise ValueError(f"{name} must be <= {maximum}, got {v}")
    return v


def mode_number(i: Any, name: str = "i") -> int:
    """A mode number (or a number of modes): an integer >= 1."""
    if not _is_int(i):
        if isinstance(i, float) and math.isfinite(i) and i == int(i):
            raise ValueError(f"{name} must be an integer mode number, got float {i!r}")
        raise ValueError(f"{name} must be an integer mode number >= 1, got {i!r}")
    if i < 1:
        raise ValueError(f"{name} must be >= 1, got {i}")
    return int(i)


def digits(value: Any, name: str = "digits") -> int:
    """A number of significant decimal digits: an integer >= 1."""
    if not _is_int(value) or value < 1:
        raise ValueError(f"{name} must be an integer >= 1, got {value!r}")
    return int(value)


def prec(value: Any, name: str = "prec", minimum: int = 2) -> int:
    """A working precision in bits: an integer >= ``minimum``."""
    if not _is_int(value) or value < minimum:
        raise ValueError(f"{name} must be an integer >= {minimum} bits, got {value!r}")
    return int(value)


def real(value: Any, name: str) -> float:
    """A finite real number (a Python, numpy or mpmath real; not bool, not complex)."""
    import mpmath

    np_int, np_bool, np_float = _numpy_scalars()
    if isinstance(value, (bool, np_bool)) or not isinstance(value, (Real, np_float,
                                                                     np_int, mpmath.mpf)):
        raise ValueError(f"{name} must be a real number, got {value!r}")
    v = float(value)
    if not math.isfinite(v):
        raise ValueError(f"{name} must be finite, got {value!r}")
    return v


def positive(value: Any, name: str) -> float:
    """A positive finite real number."""
    import mpmath

    np_int, np_bool, np_float = _numpy_scalars()
    if isinstance(value, (bool, np_bool)) or not isinstance(value, (Real, np_float,
                                                                     np_int, mpmath.mpf)):
        raise ValueError(f"{name} must be a positive real number, got {value!r}")
    v = float(value)
    if not math.isfinite(v) or v <= 0:
        raise ValueError(f"{name} must be a positive finite number, got {value!r}")
    return v


def positions(x: Any, L: float, name: str = "x") -> np.ndarray:
    """Positions on a beam of length ``L``: a real array with every entry in [0, L]."""
    import numpy as np

    try:
        arr = np.asarray(x)
    except Exception as exc:  # ragged input and the like
        raise ValueError(f"{name} must be a real number or an array of them, got {x!r}") from exc
    if arr.dtype == object or np.iscomplexobj(arr) or arr.dtype.kind not in "biuf":
        raise ValueError(f"{name} must be a real number or an array of them, got {x!r}")
    arr = arr.astype(float)
    if np.isnan(arr).any():
        raise ValueError(f"{name} contains NaN")
    if ((arr < 0) | (arr > L)).any():
        bad = arr[(arr < 0) | (arr > L)].ravel()[0]
        raise ValueError(f"{name} must lie in [0, L] = [0, {L}], got {bad!r}")
    return arr


def position(x: Any, L: float, name: str = "x") -> float:
    """One position on a beam of length ``L``: a real number in [0, L]."""
    v = real(x, name)
    if v < 0 or v > L:
        raise ValueError(f"{name} must lie in [0, L] = [0, {L}], got {x!r}")
    return v
