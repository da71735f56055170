"""Config helpers applied before the JSON-schema validation."""

from __future__ import annotations

import re

# YAML 1.2 (and JSON) read 1e-4 and 1.0e3 as numbers; PyYAML (YAML 1.1) reads
# them as strings.  Numbers written either way mean the same to a user.
_YAML12_FLOAT = re.compile(r"^[-+]?(\.[0-9]+|[0-9]+(\.[0-9]*)?)([eE][-+]?[0-9]+)?$")
_TEXT_KEYS = {"name", "liggghts", "sweep_groups"}


def coerce_numbers(value, key=None):
    """Copy of a loaded config with YAML 1.2 number strings (``1e-4``, ``1.0e3``) as floats.

    Values under the text keys (``name``, ``liggghts``, ``sweep_groups``) stay strings.
    """
    if key in _TEXT_KEYS:
        return value
    if isinstance(value, dict):
        return {k: coerce_numbers(v, k) for k, v in value.items()}
    if isinstance(value, list):
        return [coerce_numbers(v, key) for v in value]
    if isinstance(value, str) and _YAML12_FLOAT.match(value.strip()):
        return float(value)
    return value
