"""LIGGGHTS' own limits on material values (``global_properties.cpp``, its sanity checks in SI units).

One home for each: the contact laws' bounds (:mod:`mastercurve.models.base`)
and the physics that must stay inside them import these numbers.
"""

POISSON_RATIO_RANGE = (0.0, 0.5)  # createPoissonsRatio: "0 <= poissonsRatio <= 0.5 required"
MIN_COEFFICIENT_RESTITUTION = 0.05  # createCoeffRest: "0.05 < coefficientRestitution <= 1 required"
YOUNGS_MODULUS_SI_RANGE_PA = (5e6, 1e9)  # outside: 'soft_particles yes' / 'hard_particles yes' needed
MIN_CHARACTERISTIC_VELOCITY_SI = 1e-2  # createCharacteristicVelocity: ">= 1e-2 required for SI units"
