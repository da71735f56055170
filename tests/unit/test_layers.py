"""The package's layers hold: no module imports a higher layer, and no modules import each other in a cycle.

The import graph of ``mastercurve/`` is read with :mod:`ast` (every ``import``
and ``from ... import`` of a ``mastercurve`` module, relative imports
resolved, imports inside functions included), so a deferred import that dodges
a cycle at run time is still an edge here.
"""

from __future__ import annotations

import ast

from conftest import REPO

PACKAGE = "mastercurve"
ROOT = REPO / PACKAGE
# lowest first: a module may import its own layer and those before it
LAYERS = ("physics", "models", "io", "pipeline", "studies", "check", "plots", "jobs", "cli")
TOP = {PACKAGE, f"{PACKAGE}.__main__"}  # the package's entry points may import any layer
# Known upward imports, each with its reason (none: add one only with the reason it cannot go)
ALLOWED = set()


def module_name(path, root=ROOT):
    """``mastercurve.a.b`` of ``root/a/b.py`` (``mastercurve.a`` of ``root/a/__init__.py``)."""
    parts = (PACKAGE, *path.relative_to(root).with_suffix("").parts)
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def imports_of(source, module, is_package, known):
    """``[(line, imported module)]`` of the ``mastercurve`` modules that ``source`` (of ``module``) imports.

    ``from X import name`` counts as an import of ``X.name`` when that is a
    module of ``known``, else of ``X``; relative imports are resolved against
    ``module`` (a package's ``__init__`` against the package itself).
    """
    base = module.split(".") if is_package else module.split(".")[:-1]
    out = []
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, ast.Import):
            out += [(node.lineno, a.name) for a in node.names if a.name.split(".")[0] == PACKAGE]
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                anchor = base[:len(base) - node.level + 1]
                target = ".".join(anchor + ([node.module] if node.module else []))
            else:
                target = node.module or ""
            if target.split(".")[0] != PACKAGE:
                continue
            for alias in node.names:
                sub = f"{target}.{alias.name}"
                out.append((node.lineno, sub if sub in known else target))
    return sorted(set(out))


def import_graph(root=ROOT):
    """``{module: [(file:line, imported module)]}`` of every module under ``root``."""
    files = {module_name(p, root): p for p in sorted(root.rglob("*.py"))}
    graph = {}
    for module, path in files.items():
        edges = imports_of(path.read_text(), module, path.name == "__init__.py", files)
        graph[module] = [(f"{path.relative_to(root.parent)}:{line}", target) for line, target in edges
                         if target != module]
    return graph


def layer_of(module):
    """The layer (a name of ``LAYERS``) of ``mastercurve.<layer>...``; None for the entry points."""
    if module in TOP:
        return None
    return module.split(".")[1]


def upward_imports(graph, layers=LAYERS, allowed=frozenset()):
    """Messages for every import of a higher layer, and for every module of a package not in ``layers``."""
    rank = {name: k for k, name in enumerate(layers)}
    problems = []
    for module, edges in graph.items():
        here = layer_of(module)
        if here is not None and here not in rank:
            problems.append(f"{module}: package {PACKAGE}.{here} is not in the layer order {' < '.join(layers)}; "
                            "add it to LAYERS in tests/unit/test_layers.py where it belongs")
            continue
        for where, target in edges:
            there = layer_of(target)
            if here is None or there is None or there not in rank or rank[there] <= rank[here]:
                continue
            if any(module == a and (target == b or target.startswith(b + ".")) for a, b in allowed):
                continue
            problems.append(f"{where}: {module} ({here}) imports {target} ({there}), a higher layer "
                            f"(order {' < '.join(layers)})")
    return problems


def cycles(graph):
    """The strongly connected components of more than one module (Tarjan), each sorted, with one edge each."""
    index, low, stack, on_stack, out = {}, {}, [], set(), []
    succ = {m: sorted({t for _, t in edges if t in graph}) for m, edges in graph.items()}

    def visit(v):  # the graph has ~100 nodes: recursion depth is no concern
        index[v] = low[v] = len(index)
        stack.append(v)
        on_stack.add(v)
        for w in succ[v]:
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on_stack:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            component = []
            while True:
                w = stack.pop()
                on_stack.discard(w)
                component.append(w)
                if w == v:
                    break
            if len(component) > 1:
                out.append(sorted(component))

    for v in sorted(graph):
        if v not in index:
            visit(v)
    return out


def describe_cycle(graph, component):
    """Each import inside ``component``, as ``file:line: a imports b``."""
    members = set(component)
    return "; ".join(f"{where}: {m} imports {t}" for m in component for where, t in graph[m] if t in members)


def test_no_module_imports_a_higher_layer():
    problems = upward_imports(import_graph(), allowed=ALLOWED)
    assert not problems, "\n".join(problems)


def test_no_import_cycles():
    graph = import_graph()
    found = cycles(graph)
    assert not found, "\n".join(f"cycle {' <-> '.join(c)}: {describe_cycle(graph, c)}" for c in found)


def test_the_graph_sees_every_kind_of_import():
    """Relative, absolute, ``from package import module`` and function-level imports are edges."""
    known = {"mastercurve.io", "mastercurve.io.batch", "mastercurve.models", "mastercurve.physics.linear",
             "mastercurve.check.deck", "mastercurve.check.contacts"}
    source = ("import numpy\n"
              "from .contacts import deck_lookup\n"
              "from ..io import batch\n"
              "import mastercurve.physics.linear as linear\n"
              "def f():\n"
              "    from ..models import LAWS\n")
    assert imports_of(source, "mastercurve.check.deck", False, known) == [
        (2, "mastercurve.check.contacts"), (3, "mastercurve.io.batch"), (4, "mastercurve.physics.linear"),
        (6, "mastercurve.models")]
    # in a package's __init__, "." is the package itself
    assert imports_of("from . import deck\n", "mastercurve.check", True, known) == [(1, "mastercurve.check.deck")]


def test_the_checks_report_an_upward_import_a_cycle_and_an_unknown_package():
    graph = {
        "mastercurve.physics.a": [("physics/a.py:3", "mastercurve.models.b")],  # upward
        "mastercurve.models.b": [("models/b.py:5", "mastercurve.physics.a")],  # closes a cycle with the above
        "mastercurve.models.c": [("models/c.py:1", "mastercurve.physics.a")],  # downward, no cycle
        "mastercurve.extras.d": [],  # a package the order does not know
        "mastercurve": [("__init__.py:1", "mastercurve.cli.main")],  # the entry point may import anything
        "mastercurve.cli.main": [],
    }
    problems = upward_imports(graph)
    assert len(problems) == 2
    assert problems[0].startswith("physics/a.py:3: mastercurve.physics.a (physics) imports mastercurve.models.b "
                                  "(models), a higher layer")
    assert "mastercurve.extras is not in the layer order" in problems[1] and "add it to LAYERS" in problems[1]
    assert upward_imports(graph, allowed={("mastercurve.physics.a", "mastercurve.models")}) == problems[1:]
    assert cycles(graph) == [["mastercurve.models.b", "mastercurve.physics.a"]]
    assert describe_cycle(graph, cycles(graph)[0]) == ("models/b.py:5: mastercurve.models.b imports "
                                                       "mastercurve.physics.a; physics/a.py:3: mastercurve.physics.a "
                                                       "imports mastercurve.models.b")
