"""The normal force as every LIGGGHTS normal model assembles it: ``Fn = kn delta - gamman vn``.

``normal_model_hooke.h``, ``normal_model_hooke_stiffness.h``,
``normal_model_hertz.h`` and ``normal_model_hertz_stiffness.h`` all write
``Fn = -gamman*vn + kn*deltan`` with their own ``kn`` and ``gamman``; the
models differ only in those two coefficients.  ``kn delta - gamman vn`` is
the same double (negation is exact, addition commutes), in one operation
fewer.  ``limitForce`` (``Fn < 0`` set to 0) is applied by the caller.
Both replicas, the 1-D one (:mod:`mastercurve.physics.integrator`) and the
3-D one (:mod:`mastercurve.physics.verlet3d`), form the force here.
"""

from __future__ import annotations


def spring_dashpot_force(kn, gamman, overlap, vn):
    """``Fn = kn overlap - gamman vn`` (N): spring ``kn`` (N/m), dashpot ``gamman`` (N s/m), ``vn`` LIGGGHTS'
    normal relative velocity (negative on approach)."""
    return kn * overlap - gamman * vn
