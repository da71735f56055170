"""The liquid of LIGGGHTS' liquid-bridge models after a bridge ruptures: each sphere's ``surfaceLiquidContent``.

``cohesion easo/capillary/viscous`` and ``washino/capillary/viscous`` keep a per-atom liquid content ``c`` (the
liquid volume over the solid volume, a fraction) in the ``fix property/atom surfaceLiquidContent`` of the
``fix transportequation/scalar liquidtransfer`` they create (easo ``cohesion_model_easo_capillary_viscous.h:137-161``,
washino ``:165-189``).  The content does not change while a bridge lasts; in the step a pair's bridge breaks
(``surfacesClose``, case (iii)) the model adds a flux to each sphere (``liquidFlux``, reset to 0 in
``FixScalarTransportEquation::initial_integrate``, ``fix_scalar_transport_equation.cpp:403-408``):

* easo (``:454-468``): ``liquidFlux[i] += invdt*(split*volBond1000 - volLiBond1000) / (1333.333333*M_PI*ri^3)``,
  and ``((1-split)*volBond1000 - volLjBond1000)`` for j, with ``split = 1/(1 + (rj/ri)^3)``: the bridge liquid
  is shared by ``R^3`` and each sphere gives back the share it lent (``easo_bond_volumes_1000``);
* washino (``:508-522``): the same with ``volumeFraction*volLi1000`` (``lbVolumeFraction V_i``) lent.

``final_integrate`` then advances ``quantity[i] += (flux[i] + source[i]*nevery)*dt`` (``:473-481``, explicit,
no capacity; ``source`` 0, ``nevery`` 1).  A wall's bridge moves no liquid (``if (!scdata.is_wall)``; the binary's
primitive walls have no close path at all, docs/cohesion.md): the content stays.  Equal spheres with equal
contents get a flux of exactly 0 (``0.5 * (b + b) - b``); washino returns every sphere its own share whenever
the contents are equal, so only easo moves liquid between two spheres that start alike but differ in size.

Every operation below is the code's, in its order, so the result is LIGGGHTS' double
(``tests/e2e/test_cohesion_scenes.py``, tolerance 0).
"""

from __future__ import annotations

import numpy as np

from .cohesion import FOUR_THIRDS_1000, M_PI, easo_bond_volumes_1000, liquid_volume_1000, washino_bond_volume_1000

MODELS = ("easo/capillary/viscous", "washino/capillary/viscous")


def split_factor(radius_i_m, radius_j_m):
    """``split_factor = 1.0/(1.0+rad_ratio*rad_ratio*rad_ratio)``, ``rad_ratio = radj/radi`` (easo ``:461-462``,
    washino ``:514-515``): sphere i's share ``R_i^3 / (R_i^3 + R_j^3)`` of the bridge liquid."""
    ratio = radius_j_m / radius_i_m
    return 1.0 / (1.0 + ratio * ratio * ratio)


def lent_volumes_1000(model, radius_i_m, radius_j_m, liquid_i, liquid_j, bond_fraction):
    """``(lent_i, lent_j, volBond1000)``: what each sphere lent to the bridge and the bridge, 1000 times the volume.

    easo: ``volLiBond1000``, ``volLjBond1000`` (``:202-204``); washino: ``volumeFraction*volLi1000`` and the
    bridge ``(volLi1000+volLj1000)*volumeFraction`` (``:262-266``, ``:517``, ``:520``)."""
    vi = liquid_volume_1000(radius_i_m, liquid_i)
    vj = liquid_volume_1000(radius_j_m, liquid_j)
    if model == MODELS[0]:
        return easo_bond_volumes_1000(radius_i_m, radius_j_m, radius_i_m + radius_j_m, vi, vj)
    if model == MODELS[1]:
        return bond_fraction * vi, bond_fraction * vj, washino_bond_volume_1000(vi, vj, bond_fraction)
    raise ValueError(f"cohesion {model!r} keeps no liquid: one of {list(MODELS)}")


def liquid_flux_per_s(radius_m, share_1000, lent_1000, dt_s):
    """``liquidFlux += invdt*(share - lent) / (1333.333333*M_PI*r*r*r)`` (easo ``:464``, ``:467``; washino
    ``:517``, ``:520``) on a flux reset to 0: the content's rate in the step of the break."""
    invdt = 1.0 / dt_s
    return 0.0 + invdt * (share_1000 - lent_1000) / (FOUR_THIRDS_1000 * M_PI * radius_m * radius_m * radius_m)


def advanced_content(liquid, flux_per_s, dt_s):
    """``quantity[i] += (flux[i] + source[i]*double(nevery_)) * dt`` (``fix_scalar_transport_equation.cpp:476-479``)
    with ``source = 0``, ``nevery = 1``."""
    return liquid + (flux_per_s + 0.0 * 1.0) * dt_s


def pair_liquid_after_rupture(model, radius_i_m, radius_j_m, liquid_i, liquid_j, dt_s, bond_fraction=0.0):
    """``(c_i, c_j)`` of two spheres after their bridge ruptured, from their contents before (arrays or floats;
    ``bond_fraction`` washino's ``lbVolumeFraction``, unused by easo).  Sphere i is the contact's ``i``: in a
    ``pair_style gran`` half list with ``newton off`` the lower local index (atom 1 of our decks)."""
    ri, rj = np.asarray(radius_i_m, float), np.asarray(radius_j_m, float)
    ci, cj = np.asarray(liquid_i, float), np.asarray(liquid_j, float)
    lent_i, lent_j, bond = lent_volumes_1000(model, ri, rj, ci, cj, bond_fraction)
    split = split_factor(ri, rj)
    flux_i = liquid_flux_per_s(ri, split * bond, lent_i, dt_s)
    flux_j = liquid_flux_per_s(rj, (1.0 - split) * bond, lent_j, dt_s)
    return advanced_content(ci, flux_i, dt_s), advanced_content(cj, flux_j, dt_s)


def liquid_left(model, radius_i_m, radius_j_m, liquid_i, liquid_j, dt_s, ruptured, bond_fraction=0.0):
    """The contents after a run: :func:`pair_liquid_after_rupture` where the bridge ``ruptured`` (bool array),
    the contents before elsewhere (no bridge, one still holding, or a wall: ``radius_j_m`` NaN)."""
    ruptured = np.asarray(ruptured, bool)
    ci, cj = np.asarray(liquid_i, float), np.asarray(liquid_j, float)
    rj = np.asarray(radius_j_m, float)
    with np.errstate(invalid="ignore"):
        ai, aj = pair_liquid_after_rupture(model, radius_i_m, np.where(np.isnan(rj), 1.0, rj), ci, cj, dt_s,
                                           bond_fraction)
    pair = ruptured & ~np.isnan(rj)
    return np.where(pair, ai, ci), np.where(pair, aj, cj)
