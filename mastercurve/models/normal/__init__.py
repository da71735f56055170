"""The ``normal`` slot (LIGGGHTS' ``model <name>``): one module per normal contact model.

Each module declares one :class:`~mastercurve.models.base.ContactLaw` named as
LIGGGHTS names the model; ``MODELS`` maps that name to it.
"""

from __future__ import annotations

from . import hertz, hertz_stiffness, hooke, hooke_stiffness

MODELS = {law.name: law for law in (hooke_stiffness.LAW, hooke.LAW, hertz.LAW, hertz_stiffness.LAW)}
DEFAULT = "hooke/stiffness"  # a config group without `model`
