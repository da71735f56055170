"""The ``cohesion`` slot (LIGGGHTS' ``cohesion <name>``): one module per cohesion model.

Empty for now: no model of this slot is interpreted yet (LIGGGHTS' default,
``cohesion off``).  A model is a module here that declares its deck fragment,
keys and bounds, and the force kernel both replicas call; its entry in
``MODELS`` (LIGGGHTS' name -> model) makes it known to the planner, the decks
and ``check``.
"""

from __future__ import annotations

MODELS = {}
