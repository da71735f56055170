"""A small, safe evaluator for LIGGGHTS/LAMMPS ``equal``-style variable formulas.

Only arithmetic is understood: numbers, ``+ - * / ^``, unary minus,
parentheses, ``v_name`` references, the constant ``PI`` and the functions
``sqrt exp ln log abs sin cos tan asin acos atan``.  The formula is
tokenised and parsed by recursive descent; nothing is ever handed to
Python's ``eval``.  Anything else (thermo keywords, ``c_``/``f_`` references,
comparisons, ``step``, ``random()`` ...) raises :class:`ExpressionError`
naming what was not understood.
"""

from __future__ import annotations

import math
import re

MAX_FORMULA_CHARS = 10_000  # longer formulas are refused, not parsed
MAX_DEPTH = 64  # nesting of parentheses, unary signs and variable references

_TOKEN = re.compile(r"""
    (?P<number>(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)
  | (?P<var>v_[A-Za-z0-9_]+)
  | (?P<name>[A-Za-z_][A-Za-z0-9_]*)
  | (?P<op>[-+*/^(),])
  | (?P<space>\s+)
""", re.VERBOSE)

FUNCTIONS = {
    "sqrt": math.sqrt, "exp": math.exp, "ln": math.log, "log": math.log10, "abs": abs,
    "sin": math.sin, "cos": math.cos, "tan": math.tan, "asin": math.asin, "acos": math.acos, "atan": math.atan,
}
CONSTANTS = {"PI": math.pi}


class ExpressionError(ValueError):
    """A formula that cannot be evaluated safely; the message names the formula and the problem."""


def tokenize(formula):
    """Tokens ``(kind, text)`` of ``formula``; raises :class:`ExpressionError` on any other character."""
    if len(formula) > MAX_FORMULA_CHARS:
        raise ExpressionError(f"formula of {len(formula)} characters: longer than {MAX_FORMULA_CHARS}")
    tokens = []
    pos = 0
    while pos < len(formula):
        m = _TOKEN.match(formula, pos)
        if m is None:
            raise ExpressionError(f"formula {formula!r}: cannot read {formula[pos:pos + 20]!r} at character {pos}")
        if m.lastgroup != "space":
            tokens.append((m.lastgroup, m.group()))
        pos = m.end()
    return tokens


def evaluate(formula, lookup, depth=0):
    """Value of ``formula`` as a finite float.

    Parameters
    ----------
    formula : str
        The formula, e.g. ``"2*v_r^2 + sqrt(v_k)"``.
    lookup : callable
        ``lookup(name, depth)`` returns the value of variable ``name`` (for
        ``v_name``); it is given the current depth so that chains of
        references stay bounded.
    depth : int
        Current reference depth (callers evaluating a referenced variable pass it on).
    """
    if depth > MAX_DEPTH:
        raise ExpressionError(f"formula {formula!r}: variables refer to each other more than {MAX_DEPTH} deep")
    parser = _Parser(formula, tokenize(formula), lookup, depth)
    value = parser.expression(0)
    if parser.pos != len(parser.tokens):
        raise ExpressionError(f"formula {formula!r}: unexpected {parser.tokens[parser.pos][1]!r}")
    return _finite(formula, value)


def _finite(formula, value):
    if not math.isfinite(value):
        raise ExpressionError(f"formula {formula!r} gives {value!r}: not a finite number")
    return float(value)


class _Parser:
    """Recursive descent over the grammar (``^`` binds tightest and is right-associative)::

        expression := term (('+' | '-') term)*
        term       := unary (('*' | '/') unary)*
        unary      := ('-' | '+') unary | power
        power      := atom ('^' unary)?
        atom       := number | v_name | PI | function '(' expression ')' | '(' expression ')'
    """

    def __init__(self, formula, tokens, lookup, depth):
        self.formula, self.tokens, self.lookup, self.depth = formula, tokens, lookup, depth
        self.pos = 0

    def peek(self):
        return self.tokens[self.pos] if self.pos < len(self.tokens) else (None, None)

    def take(self, text=None):
        kind, tok = self.peek()
        if kind is None:
            raise ExpressionError(f"formula {self.formula!r}: ends early")
        if text is not None and tok != text:
            raise ExpressionError(f"formula {self.formula!r}: expected {text!r}, got {tok!r}")
        self.pos += 1
        return kind, tok

    def nest(self, level):
        if level > MAX_DEPTH:
            raise ExpressionError(f"formula {self.formula!r}: nested more than {MAX_DEPTH} deep")
        return level + 1

    def expression(self, level):
        level = self.nest(level)
        value = self.term(level)
        while self.peek()[1] in ("+", "-"):
            op = self.take()[1]
            rhs = self.term(level)
            value = value + rhs if op == "+" else value - rhs
        return value

    def term(self, level):
        value = self.unary(level)
        while self.peek()[1] in ("*", "/"):
            op = self.take()[1]
            rhs = self.unary(level)
            if op == "*":
                value = value * rhs
            else:
                if rhs == 0.0:
                    raise ExpressionError(f"formula {self.formula!r}: division by zero")
                value = value / rhs
        return value

    def unary(self, level):
        level = self.nest(level)
        if self.peek()[1] in ("-", "+"):
            op = self.take()[1]
            value = self.unary(level)
            return -value if op == "-" else value
        return self.power(level)

    def power(self, level):
        base = self.atom(level)
        if self.peek()[1] == "^":
            self.take()
            exponent = self.unary(level)
            try:
                value = math.pow(base, exponent)
            except (OverflowError, ValueError) as err:
                raise ExpressionError(f"formula {self.formula!r}: {base!r}^{exponent!r} ({err})") from None
            return _finite(self.formula, value)
        return base

    def atom(self, level):
        kind, tok = self.take()
        if kind == "number":
            return _finite(self.formula, float(tok))
        if kind == "var":
            return _finite(self.formula, float(self.lookup(tok[2:], self.depth + 1)))
        if kind == "name":
            if tok in CONSTANTS:
                return CONSTANTS[tok]
            if tok in FUNCTIONS:
                self.take("(")
                arg = self.expression(level)
                self.take(")")
                try:
                    return _finite(self.formula, FUNCTIONS[tok](arg))
                except (ValueError, OverflowError) as err:
                    raise ExpressionError(f"formula {self.formula!r}: {tok}({arg!r}) ({err})") from None
            raise ExpressionError(f"formula {self.formula!r}: {tok!r} is not understood "
                                  f"(known: numbers, v_name, PI, {', '.join(sorted(FUNCTIONS))})")
        if tok == "(":
            value = self.expression(level)
            self.take(")")
            return value
        raise ExpressionError(f"formula {self.formula!r}: unexpected {tok!r}")
