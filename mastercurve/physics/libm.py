"""The C library's ``log`` and ``pow``, element by element, where bit-identity with LIGGGHTS needs them.

LIGGGHTS calls ``log`` and ``pow`` of the C library (glibc, correctly rounded
in practice); NumPy's ``np.log`` and ``np.power`` may use SIMD kernels that
differ in the last bit.  :mod:`math` calls the C library, so these loops give
LIGGGHTS' doubles.  They run once per case (material coefficients), never per
step.
"""

from __future__ import annotations

import numpy as np


def libm(fn, *arrays):
    """``fn`` (a :mod:`math` function, i.e. the C library's) of the broadcast ``arrays``, element by element."""
    arrays = np.broadcast_arrays(*(np.asarray(a, dtype=float) for a in arrays))
    out = np.array([fn(*map(float, vals)) for vals in zip(*(a.ravel() for a in arrays))], dtype=float)
    return out.reshape(arrays[0].shape)
