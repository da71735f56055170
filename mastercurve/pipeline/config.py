"""The config before planning: YAML 1.2 numbers, then the JSON schema with readable messages."""

from __future__ import annotations

import math
import re

import jsonschema
import yaml

from ..models import DEFAULT_LAW, OLD_SPELLINGS
from .errors import ConfigError  # noqa: F401 (raised here, and part of this module's interface)

# YAML 1.2 (and JSON) read 1e-4 and 1.0e3 as numbers; PyYAML (YAML 1.1) reads
# them as strings.  Numbers written either way mean the same to a user.
_YAML12_FLOAT = re.compile(r"^[-+]?(\.[0-9]+|[0-9]+(\.[0-9]*)?)([eE][-+]?[0-9]+)?$")
_TEXT_KEYS = {"name", "liggghts", "sweep_groups", "model"}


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


# --- validation: the schema's verdict as one readable line per problem -------------

def key_path(path):
    """``groups[0].kappa`` from a jsonschema path such as ``deque(['groups', 0, 'kappa'])``."""
    text = ""
    for part in path:
        text += f"[{part}]" if isinstance(part, int) else (f".{part}" if text else str(part))
    return text or "(top level)"


_TYPE_NAMES = {"number": "a number", "integer": "an integer", "string": "a string", "boolean": "true or false",
               "array": "a list", "object": "a mapping"}


def _leaf_errors(error):
    """The errors that say what is wrong: inside ``oneOf``/``anyOf``, those of the branches whose type matched."""
    if error.validator in ("oneOf", "anyOf") and error.context:
        kept = [e for e in error.context if not (e.validator == "type" and not e.relative_path)]
        if kept:
            return [leaf for e in kept for leaf in _leaf_errors(e)]
    return [error]


def _description(error, root):
    """The schema's ``description`` nearest to ``error`` (the root schema's own is not repeated).

    First the schema nodes from ``error`` up through its parents (the branches
    of a ``oneOf`` and the ``oneOf`` itself), then the nodes along its schema
    path from the root (which finds a description written beside a ``$ref``).
    """
    node = error
    while node is not None:
        if isinstance(node.schema, dict) and node.schema is not root and "description" in node.schema:
            return node.schema["description"]
        node = node.parent
    found, node = None, root
    for part in error.absolute_schema_path:
        try:
            node = node[part]
        except (KeyError, IndexError, TypeError):
            break
        if isinstance(node, dict) and "description" in node:
            found = node["description"]
    return found


def _exactly_one_of(schema, instance=None):
    """Keys of which a ``oneOf`` of ``required`` branches wants exactly one, or None.

    Branches may also pin a ``model`` (``properties: {model: {const: ...}}``);
    only those of the instance's model (default ``DEFAULT_LAW``) count, and
    the keys they all require (``kappa``) are left out: ``['eta', 'Pi']``.
    """
    branches = schema.get("oneOf", []) if isinstance(schema, dict) else []
    if not branches or not all("required" in b and set(b) <= {"required", "properties"} for b in branches):
        return None
    model = instance.get("model", DEFAULT_LAW) if isinstance(instance, dict) else DEFAULT_LAW
    same = [b for b in branches if b.get("properties", {}).get("model", {}).get("const", model) == model]
    if len(same) < 2:
        return None
    common = set.intersection(*(set(b["required"]) for b in same))
    return [k for b in same for k in b["required"] if k not in common]


def _problem(error):
    """What is wrong with the value of one leaf error, and what would be valid."""
    v, limit = error.instance, error.validator_value
    if error.validator == "exclusiveMinimum":
        return f"{v!r} is not > {limit}"
    if error.validator == "minimum":
        return f"{v!r} is not >= {limit}"
    if error.validator == "type":
        wanted = limit if isinstance(limit, list) else [limit]
        return f"{v!r} is not {' or '.join(_TYPE_NAMES.get(t, t) for t in wanted)}"
    if error.validator == "enum":
        return f"{v!r} is not one of {', '.join(map(str, limit))}"
    if error.validator == "pattern":
        shown = limit.replace("$(?!\\n)", "$")  # the look-ahead only refuses a final newline
        return f"{v!r} does not match {shown} (one line of the characters shown)"
    if error.validator == "additionalProperties":
        extra = sorted(set(v) - set(error.schema.get("properties", {})))
        return (f"unknown key{'s' if len(extra) > 1 else ''} {', '.join(map(repr, extra))}; "
                f"valid keys: {', '.join(error.schema.get('properties', {}))}")
    if error.validator == "required":
        return f"missing key {error.message.split()[0]}"
    if error.validator == "minItems":
        return f"{v!r} needs at least {limit} item(s)"
    if error.validator in ("minProperties", "maxProperties"):
        return f"{v!r}: give exactly one of {', '.join(error.schema.get('properties', {}))}"
    one_of = _exactly_one_of(error.schema, v) if error.validator == "oneOf" else None
    if one_of:
        given = [k for k in one_of if isinstance(v, dict) and k in v]
        return f"give exactly one of {' or '.join(map(repr, one_of))} (given: {', '.join(given) or 'neither'})"
    if error.validator in ("oneOf", "anyOf") and error.context:
        types = [t for e in error.context if e.validator == "type"
                 for t in (e.validator_value if isinstance(e.validator_value, list) else [e.validator_value])]
        return f"{v!r} is not {', '.join(_TYPE_NAMES.get(t, t) for t in dict.fromkeys(types))}"
    return error.message


def format_validation_error(error, root=None):
    """Readable lines for one ``jsonschema.ValidationError``: ``config key <path>: <problem> (valid: ...)``.

    ``root`` is the whole schema (for descriptions written beside a ``$ref``).
    """
    root = error.schema if root is None else root
    lines = []
    for leaf in _leaf_errors(error):
        line = f"config key {key_path(leaf.absolute_path)}: {_problem(leaf)}"
        description = _description(leaf, root)
        if description:
            line += f" (valid: {' '.join(description.split())})"
        lines.append(line)
    return lines


def _non_finite(value, path=()):
    """Paths and values of the infinite or NaN numbers in a config (the schema lets ``.inf`` pass ``> 0``)."""
    if isinstance(value, dict):
        return [bad for k, v in value.items() for bad in _non_finite(v, path + (k,))]
    if isinstance(value, list):
        return [bad for i, v in enumerate(value) for bad in _non_finite(v, path + (i,))]
    if isinstance(value, float) and not math.isfinite(value):
        return [(path, value)]
    return []


def _groups(config):
    groups = config.get("groups") if isinstance(config, dict) else None
    return groups if isinstance(groups, list) else []


def config_errors(config, schema):
    """Every problem the schema (and the checks it cannot express) finds in ``config``, one line each.

    Returns an empty list for a valid config.  Each line names the key, the
    value and what would be valid, e.g.
    ``config key groups[0].kappa: -1 is not > 0 (valid: a number, a list ...)``.
    """
    old = [f"config key groups[{i}].model: {g['model']!r} is the old spelling; write {OLD_SPELLINGS[g['model']]!r} "
           "(LIGGGHTS' own model name)" for i, g in enumerate(_groups(config))
           if isinstance(g, dict) and isinstance(g.get("model"), str) and g["model"] in OLD_SPELLINGS]
    if old:
        return old
    validator = jsonschema.Draft202012Validator(schema)
    errors = sorted(validator.iter_errors(config), key=lambda e: [str(p) for p in e.absolute_path])
    lines = [line for e in errors for line in format_validation_error(e, schema)]
    lines += [f"config key {key_path(p)}: {v!r} is not a finite number" for p, v in _non_finite(config)]
    names = [g.get("name") for g in config.get("groups", []) if isinstance(g, dict)]
    for i, name in enumerate(names):
        if name is not None and name in names[:i]:
            lines.append(f"config key groups[{i}].name: {name!r} is already the name of groups[{names.index(name)}]; "
                         "group names must be unique")
    return list(dict.fromkeys(lines))


def load_schema(path):
    """The config's JSON schema from the YAML file at ``path``."""
    with open(path) as f:
        return yaml.safe_load(f)


def validated_config(config, schema):
    """``config`` with YAML 1.2 number strings as numbers, checked against ``schema``.

    Raises
    ------
    ConfigError
        Listing every problem, one line each (see :func:`config_errors`).
    """
    config = coerce_numbers(dict(config))
    lines = config_errors(config, schema)
    if lines:
        raise ConfigError(f"{len(lines)} problem(s):\n  " + "\n  ".join(lines))
    return config
