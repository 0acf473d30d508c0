"""Optional compilation of the hot numerical kernels with numba.

``njit`` compiles with numba when it is installed (a core dependency) and is the identity
otherwise, so the same source runs, slower, as plain Python. Setting the environment variable
``NUMBA_DISABLE_JIT=1`` (numba's own switch) also runs the kernels as Python, which is how the
tests check that both paths give the same numbers.
"""
from __future__ import annotations

from typing import Any, Callable

try:  # pragma: no cover - which branch runs depends on the installation
    import numba as _numba
    HAVE_NUMBA = True
except ImportError:  # pragma: no cover
    _numba = None
    HAVE_NUMBA = False


def njit(fn: Callable[..., Any]) -> Callable[..., Any]:
    """Compile ``fn`` in nopython mode (cached on disk) when numba is available."""
    if _numba is None:
        return fn
    # error_model="numpy": a division by zero gives inf/nan as in numpy instead of a Python
    # exception check on every division (the kernels guard their divisors themselves)
    return _numba.njit(cache=True, nogil=True, error_model="numpy")(fn)
