"""The C library's ``log`` and ``pow``, element by element, where bit-identity with LIGGGHTS needs them.

LIGGGHTS calls ``log`` and ``pow`` of the C library (glibc, correctly rounded
in practice); NumPy's ``np.log`` and ``np.power`` may use SIMD kernels that
differ in the last bit.  :mod:`math` calls the C library, so these loops give
LIGGGHTS' doubles.  They run once per case for the material coefficients, and per
step in the cohesion models' forces.

A converged reference (:mod:`mastercurve.physics.cohesion_reference`) needs the
models' formulas but not LIGGGHTS' last bits; inside :func:`numpy_ufuncs` the
same calls use NumPy's ufuncs (within a few ulp of the C library's), which cost
one call per array instead of one per element.
"""

from __future__ import annotations

import math
import threading
from contextlib import contextmanager

import numpy as np

NUMPY_TWIN = {math.log: np.log, math.pow: np.power, math.exp: np.exp, math.cbrt: np.cbrt, math.cos: np.cos,
              math.sin: np.sin}  # a math function -> the NumPy ufunc of the same function
_state = threading.local()  # use_ufuncs: per thread, so a reference never changes another thread's replica


@contextmanager
def numpy_ufuncs():
    """Within the block :func:`libm` evaluates with NumPy's ufuncs (:data:`NUMPY_TWIN`) in this thread: for
    references, never for the replicas, whose bits must be LIGGGHTS'."""
    before = getattr(_state, "use_ufuncs", False)
    _state.use_ufuncs = True
    try:
        yield
    finally:
        _state.use_ufuncs = before


def using_numpy_ufuncs():
    """Whether :func:`libm` evaluates with NumPy's ufuncs in this thread (inside :func:`numpy_ufuncs`): values
    computed one way must not stand in for the other's."""
    return getattr(_state, "use_ufuncs", False)


def libm(fn, *arrays):
    """``fn`` (a :mod:`math` function, i.e. the C library's) of the broadcast ``arrays``, element by element.

    One element (a scalar or a one-element array, as the per-step forces of the
    cohesion replicas pass thousands of times per contact) skips the broadcast:
    the same single call of ``fn``, the same double (a float for floats).  Inside :func:`numpy_ufuncs`:
    ``fn``'s NumPy twin on the whole arrays.
    """
    if using_numpy_ufuncs():
        return NUMPY_TWIN[fn](*(np.asarray(a, dtype=float) for a in arrays))
    if all(isinstance(a, float) for a in arrays):  # floats (a scalar twin's step, verlet3d_lanes): that one call
        return fn(*arrays)
    arrays = [np.asarray(a, dtype=float) for a in arrays]
    if all(a.size == 1 for a in arrays):
        shape = max((a.shape for a in arrays), key=len)
        return np.full(shape, fn(*(a.item() for a in arrays)))
    arrays = np.broadcast_arrays(*arrays)
    out = np.array([fn(*map(float, vals)) for vals in zip(*(a.ravel() for a in arrays))], dtype=float)
    return out.reshape(arrays[0].shape)
