"""Lines, words and variables of a LIGGGHTS input script, as LIGGGHTS' parser (``input.cpp``) reads them.

A deck is read command by command: physical lines ending in ``&`` are joined
(:func:`logical_lines`), ``#`` starts a comment outside quotes
(:func:`strip_comment`), ``${name}`` and ``$x`` are replaced by variable
values outside quotes (:meth:`Variables.substitute`), and the line is split
into words, quotes grouping (:func:`split_words`).  :class:`Variables` keeps
the ``variable`` definitions (``index``, ``string``, ``loop``, ``equal``);
``equal`` formulas go to the safe evaluator of :mod:`mastercurve.io.deckexpr`.

What cannot be read is handed to an ``issue(line, kind, message)`` callable
(``kind`` an :class:`~mastercurve.io.deckmodel.IssueKind`); nothing here
raises on a bad deck.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass

from .deckexpr import ExpressionError, evaluate
from .deckmodel import IssueKind

MAX_LINE_CHARS = 100_000  # a line growing past this while substituting is refused
MAX_SUBSTITUTIONS = 10_000  # per line
NAME = re.compile(r"^[A-Za-z0-9_]+$")  # what LIGGGHTS accepts as a variable name


def logical_lines(text, issue):
    """``(first line number, text)`` of each command, continuation lines joined.

    As in LIGGGHTS' ``input.cpp``: trailing blanks are dropped, and a
    line whose last character is then ``&`` continues with the next line,
    which replaces the ``&`` (no blank is added).  Comments are stripped
    after joining, so a comment ending in ``&`` swallows the next line.
    A file ending on a continuation is reported to ``issue``.
    """
    pending, start = None, 0
    for number, raw in enumerate(text.splitlines(), start=1):
        line = raw.rstrip()
        if pending is not None:
            line = pending + line  # LIGGGHTS overwrites the '&' with the next line (input.cpp)
        else:
            start = number
        if line.endswith("&"):
            pending = line[:-1]
            continue
        pending = None
        yield start, line
    if pending is not None:
        issue(start, IssueKind.WARNING, "the last command ends with '&' but the file ends: the continuation is "
                                        "unbalanced; the joined text is read as it stands")
        yield start, pending


def strip_comment(line):
    """``line`` up to its first ``#`` outside quotes."""
    quote = None
    for k, ch in enumerate(line):
        if quote:
            if ch == quote:
                quote = None
        elif ch in "\"'":
            quote = ch
        elif ch == "#":
            return line[:k]
    return line


def split_words(line):
    """The words of ``line``: split at blanks, quotes group and are removed.

    Raises
    ------
    ValueError
        If a quote is not closed.
    """
    words, current, quote, has = [], [], None, False
    for ch in line:
        if quote:
            if ch == quote:
                quote = None
            else:
                current.append(ch)
        elif ch in "\"'":
            quote, has = ch, True
        elif ch.isspace():
            if current or has:
                words.append("".join(current))
            current, has = [], False
        else:
            current.append(ch)
    if quote:
        raise ValueError("unbalanced quote")
    if current or has:
        words.append("".join(current))
    return words


@dataclass
class Variable:
    """One ``variable``: ``style`` is ``index`` (also for loop, world, ...), ``string`` or ``equal``."""

    style: str
    text: str  # the value (index/string/loop) or the formula (equal)
    line: int


class Variables:
    """The variables of a deck read top to bottom; what cannot be done goes to ``issue(line, kind, message)``."""

    def __init__(self, issue):
        self.issue = issue
        self.table = {}  # name -> Variable

    def define(self, number, args):
        """``variable NAME STYLE ARGS`` at line ``number`` (``args`` are the words after ``variable``)."""
        if len(args) < 2:
            self.issue(number, IssueKind.WARNING, "variable: needs a name and a style; not interpreted")
            return
        name, style, rest = args[0], args[1], args[2:]
        if not NAME.match(name):
            self.issue(number, IssueKind.WARNING, f"variable name {name!r}: only letters, digits and _; not "
                                                  "interpreted")
            return
        if style == "delete":
            self.table.pop(name, None)
            return
        if style in ("index", "loop", "world", "universe", "uloop") and name in self.table:
            self.issue(number, IssueKind.INFO, f"variable {name!r} already defined: LIGGGHTS ignores this {style} "
                                               "definition")
            return
        if not rest:
            self.issue(number, IssueKind.WARNING, f"variable {name} {style}: no value; not interpreted")
            return
        if style in ("index", "world", "universe", "uloop"):
            if len(rest) > 1:
                self.issue(number, IssueKind.INFO, f"variable {name} {style}: first of {len(rest)} values used "
                                                   "('next' is not followed)")
            self.table[name] = Variable("index", rest[0], number)
        elif style == "string":
            self.table[name] = Variable("string", " ".join(rest), number)
        elif style == "loop":
            start = "1" if len(rest) == 1 or rest[1] == "pad" else rest[0]
            self.issue(number, IssueKind.INFO, f"variable {name} loop: value {start} used; loops are not followed")
            self.table[name] = Variable("index", start, number)
        elif style == "equal":
            self.table[name] = Variable("equal", " ".join(rest), number)
            try:  # LIGGGHTS evaluates lazily; a formula that fails now is reported now
                self.value(name, 0)
            except ExpressionError as err:
                self.issue(number, IssueKind.WARNING, f"variable {name} equal: cannot be evaluated here: {err}")
        else:
            self.table.pop(name, None)
            self.issue(number, IssueKind.UNSUPPORTED, f"variable {name} {style}: style {style!r} is not interpreted "
                                                      "(known: index, string, loop, equal)")

    def text(self, number, name):
        """The text that ``${name}`` stands for at line ``number``; None (with an issue) if there is none."""
        var = self.table.get(name)
        if var is None:
            self.issue(number, IssueKind.WARNING, f"variable {name!r} is not defined (LIGGGHTS would stop here); "
                                                  "line not interpreted")
            return None
        if var.style != "equal":
            return var.text
        try:
            return f"{self.value(name, 0):.15g}"  # LAMMPS prints equal-style values with %.15g
        except ExpressionError as err:
            self.issue(number, IssueKind.UNSUPPORTED, f"variable {name!r} (line {var.line}): {err}; line not "
                                                      "interpreted")
            return None

    def value(self, name, depth):
        """Numeric value of variable ``name`` (``v_name`` in a formula); raises :class:`ExpressionError`."""
        var = self.table.get(name)
        if var is None:
            raise ExpressionError(f"v_{name} is not defined")
        try:
            value = float(var.text)
        except ValueError:
            return evaluate(var.text, self.value, depth)
        if not math.isfinite(value):
            raise ExpressionError(f"v_{name} = {var.text!r} is not a finite number")
        return value

    def substitute(self, number, line):
        """Replace ``${name}`` and ``$x`` outside quotes; None (with an issue) if a name is unknown.

        Substituted text is scanned again, as LIGGGHTS does (nested references).
        """
        k, quote, count = 0, None, 0
        while k < len(line):
            ch = line[k]
            if quote:
                quote = None if ch == quote else quote
                k += 1
                continue
            if ch in "\"'":
                quote = ch
                k += 1
                continue
            if ch != "$":
                k += 1
                continue
            if line.startswith("${", k):
                end = line.find("}", k)
                if end < 0:
                    self.issue(number, IssueKind.WARNING, f"unclosed '${{' in {line.strip()[:80]!r}; line not "
                                                          "interpreted")
                    return None
                name, after = line[k + 2:end], end + 1
            elif line.startswith("$(", k):
                self.issue(number, IssueKind.UNSUPPORTED, "immediate '$(...)' formulas are not interpreted; "
                                                          "line not interpreted")
                return None
            elif k + 1 < len(line):
                name, after = line[k + 1], k + 2
            else:
                self.issue(number, IssueKind.WARNING, "a '$' ends the line; line not interpreted")
                return None
            value = self.text(number, name)
            if value is None:
                return None
            count += 1
            if count > MAX_SUBSTITUTIONS or len(value) + len(line) > MAX_LINE_CHARS:
                self.issue(number, IssueKind.WARNING, f"substituting variables grows the line past "
                                                      f"{MAX_LINE_CHARS} characters or {MAX_SUBSTITUTIONS} "
                                                      "substitutions; not interpreted")
                return None
            line = line[:k] + value + line[after:]
        return line
