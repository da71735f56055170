"""Read (never run) a LIGGGHTS input script into what its normal contacts (hooke, hertz) need.

:func:`read_deck` goes through a deck once, top to bottom, as LIGGGHTS' input
parser would (``input.cpp``): physical lines ending in ``&`` are joined, ``#``
starts a comment outside quotes, ``${name}`` and ``$x`` are replaced by
variable values outside quotes, and the line is split into words.  It keeps:

* ``units``, ``timestep``, ``create_box`` (number of atom types), ``fix gravity``;
* ``variable`` definitions (``index``, ``string``, ``loop``, ``equal``; equal
  formulas go to the safe evaluator of :mod:`mastercurve.io.deckexpr`);
* ``fix property/global`` tables (``scalar``, ``vector``/``peratomtype``,
  ``peratomtypepair``/``matrix``);
* ``pair_style gran`` and ``fix wall/gran`` (model, settings, wall type);
* particles: ``fix particletemplate/sphere`` (radius and density, a range
  for distributions), ``fix particledistribution/discrete``,
  ``create_atoms`` with ``set ... diameter/density``.

Nothing of the deck is executed: ``shell``, ``python`` and the like are
reported and skipped, control flow (``jump``, ``label``, ``if``, ``next``)
is not followed, and every line that is not understood is named in
``DeckModel.issues`` with its line number, never dropped silently.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, field
from pathlib import Path

from .deckexpr import ExpressionError, evaluate

MAX_DECK_BYTES = 5_000_000  # a deck larger than this is refused unread
MAX_INCLUDE_DEPTH = 8
MAX_LINE_CHARS = 100_000  # a line growing past this while substituting is refused
MAX_SUBSTITUTIONS = 10_000  # per line
GAUSSIAN_SIGMAS = 3.0  # a gaussian radius distribution is reported over mu +- 3 sigma

# Property tables the contact analysis reads (fix property/global).
CONTACT_PROPERTIES = ("kn", "kt", "gamman", "gamman_abs", "gammat", "gammat_abs", "youngsModulus",
                      "poissonsRatio", "coefficientRestitution", "coefficientFriction", "characteristicVelocity")
LINEAR_MODELS = ("hooke", "hooke/stiffness")
HERTZ_MODELS = ("hertz", "hertz/stiffness")
SUPPORTED_MODELS = LINEAR_MODELS + HERTZ_MODELS
# Commands that do not change the normal contact, its time step or the particles.
NEUTRAL_COMMANDS = {
    "atom_style", "atom_modify", "boundary", "newton", "processors", "region", "neighbor", "neigh_modify",
    "communicate", "comm_modify", "thermo", "thermo_style", "thermo_modify", "compute", "compute_modify",
    "uncompute", "dump", "dump_modify", "undump", "unfix", "run", "write_dump", "write_restart", "write_data",
    "restart", "velocity", "group", "echo", "log", "print", "modify_timing", "run_style", "lattice", "mass",
    "reset_timestep", "fix_modify", "pair_coeff", "timer",
    "orient", "delete_atoms", "displace_atoms", "partition", "package", "suffix", "dimension",
}
CONTROL_COMMANDS = {"jump", "label", "next", "if", "loop"}
NEVER_RUN_COMMANDS = {"shell", "python"}
# fix styles that do not change the normal contact, its time step or the particle sizes
NEUTRAL_FIXES = {
    "nve/sphere", "nve", "nve/limit", "nve/asphere", "insert/pack", "insert/stream", "insert/rate/region",
    "move/mesh", "ave/time", "ave/atom", "ave/euler", "ave/histo", "ave/spatial", "ave/correlate", "print",
    "check/timestep/gran", "freeze", "enforce2d", "setforce", "addforce", "property/atom", "store/state",
    "massflow/mesh", "contactproperty/atom/wall", "heat/gran", "heat/gran/conduction", "viscous",
    "mesh/surface", "mesh/surface/stress", "mesh/surface/planar",
}
_VAR_NAME = re.compile(r"^[A-Za-z0-9_]+$")


class DeckReadError(ValueError):
    """The deck cannot be read at all (missing, too large); the message names the file."""


@dataclass
class Issue:
    """Something the report must show: ``kind`` is ``warning``, ``unsupported`` or ``info``."""

    line: int
    kind: str
    message: str
    file: str = ""


@dataclass
class Property:
    """A ``fix property/global`` table: ``style`` is ``scalar``, ``peratomtype`` or ``peratomtypepair``."""

    name: str
    style: str
    values: list
    n: int
    line: int

    def pair(self, i, j):
        """Value at atom types ``(i, j)`` (1-based) of a ``peratomtypepair`` table."""
        return self.values[(i - 1) * self.n + (j - 1)]

    def per_type(self, i):
        """Value of atom type ``i`` (1-based) of a ``peratomtype`` table."""
        return self.values[i - 1]


@dataclass
class ContactModel:
    """A granular contact law: ``pair_style gran`` or one ``fix wall/gran``."""

    source: str  # "pair_style gran" or "fix <id> wall/gran"
    line: int
    model: str
    tangential: str = ""
    settings: dict = field(default_factory=dict)  # on/off settings, as booleans
    wall_type: int | None = None
    wall_style: str = ""  # zplane, xplane, ..., or "mesh"
    group: str = "all"

    @property
    def absolute_damping(self):
        return bool(self.settings.get("absolute_damping", False))

    @property
    def limit_force(self):
        return bool(self.settings.get("limitForce", False))


@dataclass
class Species:
    """Particles of one atom type with one radius (or a range) and one density."""

    label: str
    atom_type: int
    radius_min_m: float
    radius_max_m: float
    density_kg_per_m3: float
    line: int


@dataclass
class DeckModel:
    """What :func:`read_deck` found.  Units are those of the deck (checked to be ``si``)."""

    path: str
    units: str | None = None
    timestep_s: float | None = None
    timestep_line: int = 0
    n_atom_types: int | None = None
    gravity_m_per_s2: float | None = None
    gravity_vector: tuple | None = None
    hard_particles: bool = False  # 'hard_particles yes': LIGGGHTS then allows youngsModulus > 1e9 Pa
    soft_particles: bool = False  # 'soft_particles yes': allows youngsModulus < 5e6 Pa
    properties: dict = field(default_factory=dict)
    pair: ContactModel | None = None
    walls: list = field(default_factory=list)
    species: list = field(default_factory=list)
    issues: list = field(default_factory=list)


@dataclass
class _Variable:
    style: str
    text: str  # the value (index/string/loop) or the formula (equal)
    line: int


class _Reader:
    def __init__(self, path):
        self.model = DeckModel(path=str(path))
        self.variables = {}
        self.templates = {}  # fix id -> Species
        self.created_types = []  # atom types of create_atoms, in order
        self.type_sizes = {}  # atom type -> {"diameter": (value, line), "density": ...}
        self.meshes = set()
        self.include_stack = []
        self.file = str(path)

    # ---- issues -------------------------------------------------------------------------------------
    def issue(self, line, kind, message):
        self.model.issues.append(Issue(line=line, kind=kind, message=message, file=self.file))

    # ---- lines --------------------------------------------------------------------------------------
    def read_file(self, path, line_of_include=0):
        path = Path(path)
        if len(self.include_stack) > MAX_INCLUDE_DEPTH:
            self.issue(line_of_include, "unsupported", f"include {path}: includes nested deeper than "
                                                       f"{MAX_INCLUDE_DEPTH}; not read")
            return
        size = path.stat().st_size
        if size > MAX_DECK_BYTES:
            raise DeckReadError(f"{path}: {size} bytes, larger than {MAX_DECK_BYTES}; not read")
        text = path.read_bytes().decode("utf-8", errors="replace")
        outer = self.file
        self.file = str(path)
        self.include_stack.append(path.resolve())
        for number, line in self.logical_lines(text):
            self.process(number, line, path.parent)
        self.include_stack.pop()
        self.file = outer

    def logical_lines(self, text):
        """``(first line number, text)`` of each command, continuation lines joined.

        As in LIGGGHTS' ``input.cpp``: trailing blanks are dropped, and a
        line whose last character is then ``&`` continues with the next line,
        which replaces the ``&`` (no blank is added).  Comments are stripped
        after joining, so a comment ending in ``&`` swallows the next line.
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
            self.issue(start, "warning", "the last command ends with '&' but the file ends: the continuation is "
                                         "unbalanced; the joined text is read as it stands")
            yield start, pending

    @staticmethod
    def strip_comment(line):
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
                    self.issue(number, "warning", f"unclosed '${{' in {line.strip()[:80]!r}; line not interpreted")
                    return None
                name, after = line[k + 2:end], end + 1
            elif line.startswith("$(", k):
                self.issue(number, "unsupported", "immediate '$(...)' formulas are not interpreted; "
                                                  "line not interpreted")
                return None
            elif k + 1 < len(line):
                name, after = line[k + 1], k + 2
            else:
                self.issue(number, "warning", "a '$' ends the line; line not interpreted")
                return None
            value = self.variable_text(number, name)
            if value is None:
                return None
            count += 1
            if count > MAX_SUBSTITUTIONS or len(value) + len(line) > MAX_LINE_CHARS:
                self.issue(number, "warning", f"substituting variables grows the line past {MAX_LINE_CHARS} "
                                              f"characters or {MAX_SUBSTITUTIONS} substitutions; not interpreted")
                return None
            line = line[:k] + value + line[after:]
        return line

    @staticmethod
    def split_words(line):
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

    # ---- variables ----------------------------------------------------------------------------------
    def variable_text(self, number, name):
        var = self.variables.get(name)
        if var is None:
            self.issue(number, "warning", f"variable {name!r} is not defined (LIGGGHTS would stop here); "
                                          "line not interpreted")
            return None
        if var.style != "equal":
            return var.text
        try:
            return f"{self.variable_value(name, 0):.15g}"  # LAMMPS prints equal-style values with %.15g
        except ExpressionError as err:
            self.issue(number, "unsupported", f"variable {name!r} (line {var.line}): {err}; line not interpreted")
            return None

    def variable_value(self, name, depth):
        """Numeric value of variable ``name`` (``v_name`` in a formula)."""
        var = self.variables.get(name)
        if var is None:
            raise ExpressionError(f"v_{name} is not defined")
        try:
            value = float(var.text)
        except ValueError:
            return evaluate(var.text, self.variable_value, depth)
        if not math.isfinite(value):
            raise ExpressionError(f"v_{name} = {var.text!r} is not a finite number")
        return value

    def define_variable(self, number, args):
        if len(args) < 2:
            self.issue(number, "warning", "variable: needs a name and a style; not interpreted")
            return
        name, style, rest = args[0], args[1], args[2:]
        if not _VAR_NAME.match(name):
            self.issue(number, "warning", f"variable name {name!r}: only letters, digits and _; not interpreted")
            return
        if style == "delete":
            self.variables.pop(name, None)
            return
        if style in ("index", "loop", "world", "universe", "uloop") and name in self.variables:
            self.issue(number, "info", f"variable {name!r} already defined: LIGGGHTS ignores this {style} "
                                       "definition")
            return
        if not rest:
            self.issue(number, "warning", f"variable {name} {style}: no value; not interpreted")
            return
        if style in ("index", "world", "universe", "uloop"):
            if len(rest) > 1:
                self.issue(number, "info", f"variable {name} {style}: first of {len(rest)} values used "
                                           "('next' is not followed)")
            self.variables[name] = _Variable("index", rest[0], number)
        elif style == "string":
            self.variables[name] = _Variable("string", " ".join(rest), number)
        elif style == "loop":
            start = "1" if len(rest) == 1 or rest[1] == "pad" else rest[0]
            self.issue(number, "info", f"variable {name} loop: value {start} used; loops are not followed")
            self.variables[name] = _Variable("index", start, number)
        elif style == "equal":
            self.variables[name] = _Variable("equal", " ".join(rest), number)
            try:  # LIGGGHTS evaluates lazily; a formula that fails now is reported now
                self.variable_value(name, 0)
            except ExpressionError as err:
                self.issue(number, "warning", f"variable {name} equal: cannot be evaluated here: {err}")
        else:
            self.variables.pop(name, None)
            self.issue(number, "unsupported", f"variable {name} {style}: style {style!r} is not interpreted "
                                              "(known: index, string, loop, equal)")

    # ---- numbers ------------------------------------------------------------------------------------
    def number(self, number, word, what):
        """A finite float from a deck word, or None with an issue naming ``what``."""
        try:
            value = float(word)
        except (TypeError, ValueError):
            self.issue(number, "warning", f"{what} = {word!r}: not a number; not interpreted")
            return None
        if not math.isfinite(value):
            self.issue(number, "warning", f"{what} = {word!r}: not a finite number; not interpreted")
            return None
        return value

    def integer(self, number, word, what, minimum=1):
        value = self.number(number, word, what)
        if value is None:
            return None
        if value != int(value) or value < minimum or value > 1_000_000:
            self.issue(number, "warning", f"{what} = {word!r}: must be an integer in [{minimum}, 1000000]; "
                                          "not interpreted")
            return None
        return int(value)

    # ---- commands -----------------------------------------------------------------------------------
    def process(self, number, line, directory):
        line = self.strip_comment(line)
        if not line.strip():
            return
        words0 = line.split()
        if words0 and words0[0] in ("label",):
            return  # labels are not substituted by LIGGGHTS
        line = self.substitute(number, line)
        if line is None:
            return
        try:
            words = self.split_words(line)
        except ValueError:
            self.issue(number, "warning", f"unbalanced quote in {line.strip()[:80]!r}; line not interpreted")
            return
        if not words:
            return
        command, args = words[0], words[1:]
        handler = getattr(self, "cmd_" + command, None) if _VAR_NAME.match(command) else None
        if handler is not None:
            handler(number, args, directory)
        elif command in NEVER_RUN_COMMANDS:
            self.issue(number, "warning", f"'{command}' command not executed (mastercurve never runs anything "
                                          "from a deck); what it would do is not known here")
        elif command in CONTROL_COMMANDS:
            self.issue(number, "info", f"'{command}' not followed: the deck is read once, top to bottom")
        elif command in NEUTRAL_COMMANDS:
            return
        else:
            shown = command if len(command) <= 40 else command[:40] + "..."
            self.issue(number, "unsupported", f"command {shown!r} is not interpreted")

    def cmd_variable(self, number, args, directory):
        self.define_variable(number, args)

    def cmd_units(self, number, args, directory):
        if len(args) != 1:
            self.issue(number, "warning", "units: needs one style; not interpreted")
            return
        self.model.units = args[0]
        if args[0] != "si":
            self.issue(number, "unsupported", f"units {args[0]}: only 'units si' is interpreted; the numbers of "
                                              "this deck are not in SI")

    def cmd_timestep(self, number, args, directory):
        if len(args) != 1:
            self.issue(number, "warning", "timestep: needs one value; not interpreted")
            return
        dt = self.number(number, args[0], "timestep")
        if dt is not None and not dt > 0:
            self.issue(number, "warning", f"timestep = {dt!r}: must be > 0 s; not interpreted")
            dt = None
        if dt is not None:
            if self.model.timestep_s is not None:
                self.issue(number, "info", f"timestep changes from {self.model.timestep_s:g} s (line "
                                           f"{self.model.timestep_line}) to {dt:g} s; the last one is analysed")
            self.model.timestep_s, self.model.timestep_line = dt, number

    def cmd_create_box(self, number, args, directory):
        if args:
            self.model.n_atom_types = self.integer(number, args[0], "create_box atom types")

    def cmd_hard_particles(self, number, args, directory):
        self.model.hard_particles = bool(args) and args[0] == "yes"

    def cmd_soft_particles(self, number, args, directory):
        self.model.soft_particles = bool(args) and args[0] == "yes"

    def cmd_clear(self, number, args, directory):
        self.issue(number, "info", "'clear' resets LIGGGHTS; everything read so far is kept (the analysis sees "
                                   "the deck as one)")

    def cmd_read_data(self, number, args, directory):
        self.issue(number, "unsupported", "read_data: particles from a data file are not read; their sizes "
                                          "are unknown here")

    cmd_read_restart = cmd_read_data

    def cmd_include(self, number, args, directory):
        if len(args) != 1:
            self.issue(number, "warning", "include: needs one file name; not interpreted")
            return
        target = Path(args[0])
        target = target if target.is_absolute() else Path(directory) / target
        if not target.is_file():
            self.issue(number, "warning", f"include {args[0]}: file not found (looked for {target}); not read")
            return
        if target.resolve() in self.include_stack:
            self.issue(number, "warning", f"include {args[0]}: includes itself (a cycle); not read again")
            return
        try:
            self.read_file(target, number)
        except DeckReadError as err:
            self.issue(number, "warning", f"include {args[0]}: {err}")

    def cmd_pair_style(self, number, args, directory):
        if not args:
            self.issue(number, "warning", "pair_style: needs a style; not interpreted")
            return
        if args[0] == "none":
            self.model.pair = None
            return
        if args[0] != "gran":
            self.issue(number, "unsupported", f"pair_style {args[0]}: only 'pair_style gran' is interpreted")
            return
        model = self.contact_model(number, "pair_style gran", args[1:])
        if model is not None:
            self.model.pair = model

    def cmd_fix(self, number, args, directory):
        if len(args) < 3:
            self.issue(number, "warning", "fix: needs an id, a group and a style; not interpreted")
            return
        fix_id, group, style, rest = args[0], args[1], args[2], args[3:]
        if style in ("property/global", "custom_property/global"):
            self.property_global(number, rest)
        elif style == "particletemplate/sphere":
            self.particle_template(number, fix_id, rest)
        elif style.startswith("particledistribution/discrete"):
            self.particle_distribution(number, fix_id, rest)
        elif style == "wall/gran":
            model = self.contact_model(number, f"fix {fix_id} wall/gran", rest, wall=True)
            if model is not None:
                model.group = group
                if group != "all":
                    self.issue(number, "info", f"fix {fix_id} wall/gran acts on group {group!r}; groups are not "
                                               "tracked: every particle type is analysed against it")
                self.model.walls.append(model)
        elif style == "gravity":
            self.gravity(number, fix_id, rest)
        elif style in ("mesh/surface", "mesh/surface/stress", "mesh/surface/planar"):
            self.meshes.add(fix_id)
        elif style in NEUTRAL_FIXES:
            return
        else:
            self.issue(number, "unsupported", f"fix {fix_id} {style}: fix style not interpreted")

    def property_global(self, number, args):
        if len(args) < 2:
            self.issue(number, "warning", "fix property/global: needs a name and a style; not interpreted")
            return
        name, style, rest = args[0], args[1], args[2:]
        if style in ("peratomtypepair", "atomtypepair", "matrix"):
            if not rest:
                self.issue(number, "warning", f"property/global {name} {style}: needs the number of columns")
                return
            n = self.integer(number, rest[0], f"property/global {name} columns")
            if n is None:
                return
            values = [self.number(number, w, f"property/global {name} value {k + 1}") for k, w in enumerate(rest[1:])]
            if any(v is None for v in values):
                return
            if len(values) != n * n and style != "matrix":
                self.issue(number, "warning", f"property/global {name} {style} {n}: {len(values)} values, "
                                              f"LIGGGHTS needs {n}x{n} = {n * n}; not interpreted")
                return
            if style != "matrix" and any(values[i * n + j] != values[j * n + i] for i in range(n) for j in range(n)):
                self.issue(number, "warning", f"property/global {name}: the {n}x{n} table is not symmetric "
                                              "(LIGGGHTS refuses it); not interpreted")
                return
            prop = Property(name, "peratomtypepair", values, n, number)
        elif style in ("scalar", "vector", "peratomtype", "atomtype"):
            values = [self.number(number, w, f"property/global {name} value {k + 1}") for k, w in enumerate(rest)]
            if any(v is None for v in values) or not values:
                if not values:
                    self.issue(number, "warning", f"property/global {name}: no values; not interpreted")
                return
            kind = "scalar" if style == "scalar" else "peratomtype"
            prop = Property(name, kind, values, len(values), number)
        else:
            self.issue(number, "warning", f"property/global {name}: style {style!r} is unknown (valid: scalar, "
                                          "vector, peratomtype, peratomtypepair, matrix); not interpreted")
            return
        if name in self.model.properties:
            self.issue(number, "info", f"property/global {name} defined again (first on line "
                                       f"{self.model.properties[name].line}); LIGGGHTS refuses a second fix of "
                                       "the same name; the last one is analysed")
        if name not in CONTACT_PROPERTIES:
            self.issue(number, "info", f"property/global {name}: not used by the normal-contact analysis")
        self.model.properties[name] = prop

    def contact_model(self, number, source, args, wall=False):
        """Parse ``model M tangential T [cohesion C] [rolling_friction R] [surface S] ... key on|off``."""
        words = list(args)
        found = ContactModel(source=source, line=number, model="")
        k = 0
        while k < len(words):
            key = words[k]
            if key in ("model", "tangential", "cohesion", "rolling_friction", "surface") and k + 1 < len(words):
                value = words[k + 1]
                if key == "model":
                    found.model = value
                elif key == "tangential":
                    found.tangential = value
                elif key == "cohesion" and value != "off":
                    self.issue(number, "unsupported", f"{source}: cohesion {value} changes the normal force; "
                                                      "its effect on e is not included")
                elif key == "surface" and value != "default":
                    self.issue(number, "unsupported", f"{source}: surface {value} is not interpreted")
                k += 2
            elif wall and key == "primitive" and k + 3 < len(words) and words[k + 1] == "type":
                found.wall_type = self.integer(number, words[k + 2], f"{source} primitive type")
                found.wall_style = words[k + 3]
                if found.wall_style not in ("xplane", "yplane", "zplane"):
                    self.issue(number, "unsupported", f"{source}: primitive wall {found.wall_style} (only planes "
                                                      "xplane/yplane/zplane are interpreted)")
                k += 5  # type T style offset (curved primitives take more; the rest is read as settings)
            elif wall and key == "mesh":
                found.wall_style = "mesh"
                k += 1
                while k < len(words) and words[k] not in ("absolute_damping", "limitForce", "tangential_damping"):
                    k += 1
            elif k + 1 < len(words) and words[k + 1] in ("on", "off", "yes", "no"):
                found.settings[key] = words[k + 1] in ("on", "yes")
                k += 2
            else:
                self.issue(number, "info", f"{source}: keyword {key!r} not interpreted")
                k += 1
        if not found.model:
            self.issue(number, "warning", f"{source}: no 'model' given; not interpreted")
            return None
        if found.model not in SUPPORTED_MODELS:
            self.issue(number, "unsupported", f"{source}: model {found.model} is not interpreted (only "
                                              f"{', '.join(SUPPORTED_MODELS)})")
            return None
        if found.model in HERTZ_MODELS and "absolute_damping" in found.settings:
            self.issue(number, "info", f"{source}: absolute_damping is not used by model {found.model} in the "
                                       "normal-contact analysis")
        if found.model == "hertz" and found.settings.get("viscous"):
            self.issue(number, "unsupported", f"{source}: model hertz with viscous on is not interpreted")
            return None
        if found.model == "hooke" and found.settings.get("viscous"):
            self.issue(number, "unsupported", f"{source}: model hooke with viscous on (Stokes-number damping) is "
                                              "not interpreted")
            return None
        if wall and found.wall_style == "mesh":
            self.issue(number, "unsupported", f"{source}: mesh walls are not interpreted (only primitive planes)")
            return None
        if wall and found.wall_type is None:
            self.issue(number, "warning", f"{source}: no 'primitive type T'; not interpreted")
            return None
        return found

    def particle_template(self, number, fix_id, args):
        if not args:
            self.issue(number, "warning", f"fix {fix_id} particletemplate/sphere: needs a seed; not interpreted")
            return
        atom_type, radius, density = 1, None, None
        k = 1
        while k < len(args):
            key = args[k]
            if key == "atom_type" and k + 1 < len(args):
                atom_type = self.integer(number, args[k + 1], f"fix {fix_id} atom_type")
                k += 2
            elif key == "density" and k + 2 < len(args):
                if args[k + 1] != "constant":
                    self.issue(number, "unsupported", f"fix {fix_id}: density {args[k + 1]} (only constant)")
                density = self.number(number, args[k + 2], f"fix {fix_id} density")
                k += 3
            elif key == "radius" and k + 2 < len(args):
                radius, k = self.radius_spec(number, fix_id, args, k)
            elif key in ("volume_limit", "region", "relative", "region_variable", "additional_group") \
                    and k + 1 < len(args):
                k += 2
            else:
                self.issue(number, "info", f"fix {fix_id} particletemplate/sphere: keyword {key!r} not interpreted")
                k += 1
        if atom_type is None or radius is None or density is None:
            missing = [n for n, v in (("atom_type", atom_type), ("radius", radius), ("density", density)) if v is None]
            self.issue(number, "warning", f"fix {fix_id} particletemplate/sphere: no valid {', '.join(missing)}; "
                                          "not analysed")
            return
        bad = [f"{n} = {v!r}" for n, v in (("radius", radius[0]), ("density", density)) if not v > 0]
        if bad:
            self.issue(number, "warning", f"fix {fix_id}: {', '.join(bad)} must be > 0; not analysed")
            return
        self.templates[fix_id] = Species(label=f"{fix_id}", atom_type=atom_type, radius_min_m=radius[0],
                                         radius_max_m=radius[1], density_kg_per_m3=density, line=number)

    def radius_spec(self, number, fix_id, args, k):
        style = args[k + 1]
        if style == "constant":
            r = self.number(number, args[k + 2], f"fix {fix_id} radius")
            return (None if r is None else (r, r)), k + 3
        if style in ("uniform", "gaussian", "lognormal") and k + 4 < len(args):
            a = self.number(number, args[k + 3], f"fix {fix_id} radius {style} parameter 1")
            b = self.number(number, args[k + 4], f"fix {fix_id} radius {style} parameter 2")
            self.issue(number, "warning", f"fix {fix_id}: radius {style} is refused by LIGGGHTS 3.8 PUBLIC (only "
                                          "'radius constant'; use several templates and particledistribution/"
                                          f"discrete); analysed over its range")
            if a is None or b is None:
                return None, k + 5
            if style == "uniform":
                rng = (a, b)
            elif style == "gaussian":
                rng = (max(a - GAUSSIAN_SIGMAS * b, 0.0), a + GAUSSIAN_SIGMAS * b)
                self.issue(number, "info", f"fix {fix_id}: gaussian radius analysed over mu +- "
                                           f"{GAUSSIAN_SIGMAS:g} sigma")
            else:
                rng = (math.exp(a - GAUSSIAN_SIGMAS * b), math.exp(a + GAUSSIAN_SIGMAS * b))
                self.issue(number, "info", f"fix {fix_id}: lognormal radius analysed over exp(mu +- "
                                           f"{GAUSSIAN_SIGMAS:g} sigma)")
            if not (rng[0] > 0 and rng[1] >= rng[0]):
                self.issue(number, "warning", f"fix {fix_id}: radius range {rng} is not a range of positive radii")
                return None, k + 5
            return rng, k + 5
        self.issue(number, "unsupported", f"fix {fix_id}: radius {style} not interpreted")
        return None, k + 2

    def particle_distribution(self, number, fix_id, args):
        if len(args) < 2:
            self.issue(number, "warning", f"fix {fix_id} particledistribution/discrete: too few arguments")
            return
        n = self.integer(number, args[1], f"fix {fix_id} number of templates")
        if n is None:
            return
        pairs = args[2:]
        if len(pairs) != 2 * n:
            self.issue(number, "warning", f"fix {fix_id}: {n} templates need {2 * n} arguments (id weight), got "
                                          f"{len(pairs)}; not interpreted")
            return
        for template, weight in zip(pairs[::2], pairs[1::2]):
            if template not in self.templates:
                self.issue(number, "warning", f"fix {fix_id}: template {template!r} is not a particletemplate/"
                                              "sphere defined above")
            self.number(number, weight, f"fix {fix_id} weight of {template}")

    def gravity(self, number, fix_id, args):
        if len(args) >= 5 and args[1] == "vector":
            g = self.number(number, args[0], f"fix {fix_id} gravity magnitude")
            vec = [self.number(number, w, f"fix {fix_id} gravity vector") for w in args[2:5]]
            if g is None or any(v is None for v in vec) or not any(vec):
                return
            self.model.gravity_m_per_s2 = abs(g)
            self.model.gravity_vector = tuple(vec)
        else:
            self.issue(number, "unsupported", f"fix {fix_id} gravity: only 'gravity g vector x y z' is interpreted")

    def cmd_create_atoms(self, number, args, directory):
        if not args:
            self.issue(number, "warning", "create_atoms: needs an atom type")
            return
        t = self.integer(number, args[0], "create_atoms type")
        if t is not None and t not in self.created_types:
            self.created_types.append(t)
            self.type_sizes.setdefault(t, {"line": number})

    def cmd_set(self, number, args, directory):
        if len(args) < 2:
            self.issue(number, "warning", "set: needs a target and an id")
            return
        target, ident, rest = args[0], args[1], args[2:]
        if target == "type":
            t = self.integer(number, ident, "set type")
            types = [] if t is None else [t]
        elif target == "group" and ident == "all":
            types = list(self.created_types)
        else:
            self.issue(number, "unsupported", f"set {target} {ident}: only 'set type T' and 'set group all' are "
                                              "interpreted")
            return
        for key, value in zip(rest[::2], rest[1::2]):
            if key in ("diameter", "density"):
                x = self.number(number, value, f"set {key}")
                if x is not None:
                    for t in types:
                        self.type_sizes.setdefault(t, {"line": number})[key] = x
            else:
                self.issue(number, "info", f"set {key}: not used by the contact analysis")

    def finish(self):
        m = self.model
        m.species = list(self.templates.values())
        for t in self.created_types:
            sizes = self.type_sizes.get(t, {})
            d, rho = sizes.get("diameter"), sizes.get("density")
            if d is None or rho is None:
                self.issue(sizes.get("line", 0), "warning", f"create_atoms type {t}: no 'set ... diameter' and "
                                                            "'density' found (atom_style sphere defaults are 1 "
                                                            "and 1); not analysed")
                continue
            if not (d > 0 and rho > 0):
                self.issue(sizes.get("line", 0), "warning", f"type {t}: diameter {d!r}, density {rho!r} must be > 0")
                continue
            m.species.append(Species(label="create_atoms", atom_type=t, radius_min_m=0.5 * d,
                                     radius_max_m=0.5 * d, density_kg_per_m3=rho, line=sizes["line"]))
        if m.units is None:
            self.issue(0, "warning", "no 'units' command: LIGGGHTS defaults to lj, the numbers are read as SI")
        if m.timestep_s is None:
            self.issue(0, "warning", "no 'timestep' command: steps per contact cannot be judged")
        if not m.species:
            self.issue(0, "warning", "no particles found (particletemplate/sphere or create_atoms + set)")
        if m.pair is None and not m.walls:
            self.issue(0, "warning", "no granular contact found (pair_style gran / fix wall/gran)")
        return m


def read_deck(path):
    """Read the LIGGGHTS deck at ``path`` into a :class:`DeckModel` (nothing is executed).

    Raises
    ------
    DeckReadError
        If the file does not exist, is not a file, or is larger than
        ``MAX_DECK_BYTES``.  Everything else about the deck is reported in
        ``DeckModel.issues`` with its line number.
    """
    path = Path(path)
    if not path.is_file():
        raise DeckReadError(f"{path}: no such deck file")
    reader = _Reader(path)
    reader.read_file(path)
    return reader.finish()
