"""Normal contact laws of a sphere on a wall, as used by the accurate integrator.

A law gives the normal force ``F(x, v)`` (positive pushes the sphere out of
the wall) from the overlap ``x >= 0`` and its rate ``v = dx/dt``, and the
elastic potential ``U(x)`` of its spring.  Parameters are arrays, one element
per case; ``take`` keeps a subset of cases.  A new law (Hertz) is one more
class with these three methods.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np


class LinearSpringDashpot(NamedTuple):
    """Linear spring and dashpot: ``F = kappa x + eta v`` (Lim 2008, eqs 3 and 5).

    ``kappa_N_per_m`` and ``eta_N_s_per_m`` are arrays of shape ``(n,)``; this
    is LIGGGHTS' ``hooke/stiffness`` with ``absolute_damping on``.
    """

    kappa_N_per_m: np.ndarray
    eta_N_s_per_m: np.ndarray

    def force(self, x, v):
        """Normal force in N at overlap ``x`` (m) and overlap rate ``v`` (m/s)."""
        return self.kappa_N_per_m * x + self.eta_N_s_per_m * v

    def elastic_potential(self, x):
        """Energy stored in the spring, ``kappa x^2 / 2`` (J)."""
        return 0.5 * self.kappa_N_per_m * x * x

    def take(self, index):
        """The law of the cases ``index``."""
        return LinearSpringDashpot(self.kappa_N_per_m[index], self.eta_N_s_per_m[index])

    @classmethod
    def of(cls, kappa_N_per_m, eta_N_s_per_m, n):
        """Law with both parameters broadcast to ``n`` cases."""
        return cls(np.broadcast_to(np.asarray(kappa_N_per_m, dtype=float), (n,)).copy(),
                   np.broadcast_to(np.asarray(eta_N_s_per_m, dtype=float), (n,)).copy())


class HertzDamped(NamedTuple):
    """Hertzian spring with a power-law dashpot: ``F = k x^(3/2) + c x^a v``.

    ``k_N_per_m1_5`` (N/m^1.5), ``c`` (N s/m^(1 + a)) and the exponent
    ``a`` are arrays of shape ``(n,)``.  With ``a = 1/4`` this is LIGGGHTS'
    ``model hertz`` (Tsuji et al. 1992 damping, ``gamma_n ~ delta^(1/4)``),
    with ``a = 1/2`` its ``model hertz/stiffness`` (viscoelastic damping,
    Brilliantov et al. 1996); :mod:`mastercurve.physics.hertz` turns material
    or deck values into ``k`` and ``c``.  Overlaps ``x < 0`` (RK4 stages past
    the contact end) give zero force.
    """

    k_N_per_m1_5: np.ndarray
    c: np.ndarray
    a: np.ndarray

    def force(self, x, v):
        """Normal force in N at overlap ``x`` (m) and overlap rate ``v`` (m/s)."""
        xp = np.maximum(x, 0.0)
        return self.k_N_per_m1_5 * xp * np.sqrt(xp) + self.c * xp ** self.a * v

    def elastic_potential(self, x):
        """Energy stored in the spring, ``2/5 k x^(5/2)`` (J)."""
        xp = np.maximum(x, 0.0)
        return 0.4 * self.k_N_per_m1_5 * xp * xp * np.sqrt(xp)

    def take(self, index):
        """The law of the cases ``index``."""
        return HertzDamped(self.k_N_per_m1_5[index], self.c[index], self.a[index])

    @classmethod
    def of(cls, k_N_per_m1_5, c, a, n):
        """Law with all parameters broadcast to ``n`` cases."""
        return cls(*(np.broadcast_to(np.asarray(p, dtype=float), (n,)).copy() for p in (k_N_per_m1_5, c, a)))
