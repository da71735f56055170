"""The ``tangential`` slot (LIGGGHTS' ``tangential <name>``): one module per tangential model.

Each module declares one :class:`~mastercurve.models.base.TangentialLaw`;
``MODELS`` maps LIGGGHTS' name to it.  Without a model in this slot a contact
is frictionless (LIGGGHTS' ``tangential no_history`` with friction 0, as the
normal laws' fragments set it).
"""

from __future__ import annotations

from . import history

MODELS = {law.name: law for law in (history.LAW,)}
