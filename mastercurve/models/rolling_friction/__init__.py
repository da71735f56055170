"""The ``rolling_friction`` slot (LIGGGHTS' ``rolling_friction <name>``): one module per rolling model.

Empty for now: no model of this slot is interpreted yet (LIGGGHTS' default,
``rolling_friction off``).  A model is a module here that declares its deck
fragment, keys and bounds, and the torque kernel the 3-D replica calls; its
entry in ``MODELS`` (LIGGGHTS' name -> model) makes it known to the planner,
the decks and ``check``.
"""

from __future__ import annotations

MODELS = {}
