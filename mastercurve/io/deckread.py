"""Read (never run) a LIGGGHTS input script into what its granular contacts need: the command semantics.

:func:`read_deck` goes through a deck once, top to bottom, as LIGGGHTS' input
parser would: lines, comments, variables and words come from
:mod:`mastercurve.io.liggghts_input`, each command then goes to its ``cmd_``
handler here, and a ``fix`` to the handler of its style (``FIX_STYLES``).  What
is read lands in the data model of :mod:`mastercurve.io.deckmodel`:

* ``units``, ``timestep``, ``create_box`` (number of atom types), ``fix gravity``;
* ``fix property/global`` tables (``scalar``, ``vector``/``peratomtype``,
  ``peratomtypepair``/``matrix``);
* ``pair_style gran`` and ``fix wall/gran`` (model, settings, cohesion, wall
  type; every primitive of LIGGGHTS 3.8 and mesh walls), ``fix mesh/surface``
  (its STL file, read by :mod:`mastercurve.io.stl`, and ``move``/``rotate``/
  ``scale``);
* particles: ``fix particletemplate/sphere``, ``fix particledistribution/discrete``,
  ``create_atoms`` with ``set ... diameter/density``, and ``read_data`` files
  (:mod:`mastercurve.io.datafile`);
* ``fix check/timestep/gran`` (its limits, for the time-step fractions of
  :mod:`mastercurve.physics.timestep_criteria`);
* decks as people write them (``docs/decks.md``): LIGGGHTS 2.x pair and wall
  styles and ``/omp`` variants (tables of :mod:`mastercurve.io.deckcompat`),
  ``set atom``/``set group``, ``fix pour`` (:mod:`mastercurve.io.deckparticles`),
  ``read_restart`` (read by LIGGGHTS through a ``restart_reader``,
  :mod:`mastercurve.io.restart`), and fork models and non-spherical or bonded
  particles named in one line.

What LIGGGHTS computes for a wall contact (primitives, mesh faces, the force
code they share) and what the reader does not cover is in ``docs/walls.md``.

Every number the reader returns is finite and inside a sane range
(``MAX_ABS_VALUE`` and the per-quantity ``SANE_RANGES``); anything else is an
issue naming the line and the value, and the value is not used.  Nothing of
the deck is executed: ``shell``, ``python`` and the like are reported and
skipped, control flow (``jump``, ``label``, ``if``, ``next``) is not followed,
and every line that is not understood is named in ``DeckModel.issues`` with
its line number, never dropped silently.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from ..models import LAWS
from ..models.slots import SURFACE, slot_of_keyword
from ..physics.wall_geometry import transform_triangles
from . import deckcompat as compat
from .datafile import DataFileError, read_data_file
from .deckmodel import ContactModel, DeckModel, Issue, IssueKind, MeshSurface, Property, Species, TimestepCheck
from .deckparticles import MAX_DATA_DENSITIES, ParticleBook, species_of_atoms  # noqa: F401
from .liggghts_input import NAME, Variables, logical_lines, split_words, strip_comment
from .restart import RestartError
from .stl import StlError, read_stl, triangle_normals

MAX_DECK_BYTES = 5_000_000  # a deck larger than this is refused unread
MAX_INCLUDE_DEPTH = 8
GAUSSIAN_SIGMAS = 3.0  # a gaussian radius distribution is reported over mu +- 3 sigma
MAX_ABS_VALUE = 1e100  # any number read beyond this is refused as absurd
# SI ranges outside which a value is refused as absurd (not a physical particle, time step, ...)
SANE_RANGES = {
    "radius": (1e-9, 1e3),  # m
    "diameter": (2e-9, 2e3),  # m
    "density": (1e-3, 1e6),  # kg/m^3
    "timestep": (1e-15, 1e3),  # s
    "gravity": (0.0, 1e6),  # m/s^2
    "property": (0.0, 1e30),  # |value| of any property/global entry
}
# property/global entries with a narrower sane range (SI, inclusive): a faster "characteristic" speed is no
# granular impact, no material is stiffer than 1e14 Pa, a zero or negative spring or modulus is no contact,
# a negative dashpot gains energy, and LIGGGHTS takes 0 <= nu <= 0.5 only
PROPERTY_RANGES = {"characteristicVelocity": (1e-6, 1e4), "youngsModulus": (1.0, 1e14), "kn": (1e-6, 1e15),
                   "kt": (0.0, 1e15), "gamman": (0.0, 1e15), "gamman_abs": (0.0, 1e15), "gammat": (0.0, 1e15),
                   "gammat_abs": (0.0, 1e15), "poissonsRatio": (0.0, 0.5)}
# fix wall/gran primitive styles and their numbers of arguments (primitive_wall_definitions.h lines 75-93)
PRIMITIVE_WALL_ARGS = {"xplane": 1, "yplane": 1, "zplane": 1, "xcylinder": 3, "ycylinder": 3, "zcylinder": 3}
# fix wall/gran keywords that do not change the normal contact, and how many words follow them
# (fix_wall_gran.cpp lines 184-365)
WALL_KEYWORD_ARGS = {"track_energy": 0, "store_force": 1, "store_force_contact": 1, "store_force_contact_every": 1,
                     "store_force_contact_stress": 1, "allow_special_domain_periodic": 1, "shear": 2,
                     "temperature": 1}
# wall/gran keywords that LIGGGHTS reads before handing the rest to the model's settings (fix_wall_gran.cpp
# lines 184-365): after an on/off setting such as absolute_damping they stop LIGGGHTS
WALL_ORDER_KEYWORDS = {"primitive", "mesh", "n_meshes", "meshes", "contact_area", *WALL_KEYWORD_ARGS}
# fix mesh/surface keywords not used by the contact analysis and their number of values (fix_mesh.cpp lines
# 131-270, fix_mesh_surface.cpp lines 118-215, mesh_module_stress*.cpp)
MESH_KEYWORD_ARGS = {"verbose": 1, "region": 1, "heal": 1, "precision": 1, "min_feature_length": 1,
                     "element_exclusion_list": 2, "temperature": 1, "mass_temperature": 1, "surface_vel": 3,
                     "surface_ang_vel": 10, "curvature": 1, "curvature_tolerant": 1, "extrude_planar": 1,
                     "stress": 1, "reference_point": 3, "wear": 1, "com": 3, "ctrlPV": 1, "axis": 3,
                     "target_val": 1, "vel_max": 1, "kp": 1, "ki": 1, "kd": 1, "mode": 1, "ratio": 1}
ROTATE_AXIS_MIN = 1e-5  # fix_mesh.cpp line 658
MESH_STYLES_DEBIAN = ("mesh/surface", "mesh/surface/planar")  # what Debian's LIGGGHTS 3.8.0 has

# Property tables the contact analysis reads (fix property/global).
CONTACT_PROPERTIES = ("kn", "kt", "gamman", "gamman_abs", "gammat", "gammat_abs", "youngsModulus",
                      "poissonsRatio", "coefficientRestitution", "coefficientFriction", "characteristicVelocity")
# read and kept, used by cohesion models (cohesion sjkr: cohesionEnergyDensity) or rolling friction
MODEL_PROPERTIES = ("cohesionEnergyDensity", "coefficientRollingFriction", "coefficientRollingViscousDamping",
                    "surfaceTension", "contactAngle", "surfaceLiquidContentInitial", "fluidViscosity",
                    "minSeparationDistanceRatio", "maxSeparationDistanceRatio")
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
    "freeze", "enforce2d", "setforce", "addforce", "property/atom", "store/state",
    "massflow/mesh", "contactproperty/atom/wall", "heat/gran", "heat/gran/conduction", "viscous",
}


class DeckReadError(ValueError):
    """The deck cannot be read at all (missing, too large); the message names the file."""


class _Reader:
    """One pass over a deck and its includes: ``process`` sends each command to its ``cmd_`` method."""

    def __init__(self, path, restart_reader=None):
        self.model = DeckModel(path=str(path))
        self.restart_reader = restart_reader  # path -> RestartParticles (raises RestartError), or None
        self.book = ParticleBook(self)  # atoms of create_atoms single, groups, set atom/group, fix pour
        self.outside_templates = set()  # fix ids of multisphere/superquadric templates (named once, outside check)
        self.variables = Variables(self.issue)  # the deck's 'variable' table, for substitution
        self.templates = {}  # fix id -> Species
        self.created_types = []  # atom types of create_atoms, in order
        self.type_sizes = {}  # atom type -> {"line": its first line, "diameter": d, "density": rho}
        self.wall_fixes_of_mesh_style = []  # fix ids of mesh wall/gran fixes
        self.data_species = []  # Species from read_data files
        self.include_stack = []
        self.file = str(path)

    def issue(self, line, kind, message):
        """Record an :class:`Issue` of ``kind`` (an :class:`IssueKind`) at ``line`` of the file being read."""
        self.model.issues.append(Issue(line=line, kind=kind, message=message, file=self.file))

    # ---- files --------------------------------------------------------------------------------------
    def read_file(self, path, line_of_include=0):
        path = Path(path)
        if len(self.include_stack) > MAX_INCLUDE_DEPTH:
            self.issue(line_of_include, IssueKind.UNSUPPORTED, f"include {path}: includes nested deeper than "
                                                               f"{MAX_INCLUDE_DEPTH}; not read")
            return
        size = path.stat().st_size
        if size > MAX_DECK_BYTES:
            raise DeckReadError(f"{path}: {size} bytes, larger than {MAX_DECK_BYTES}; not read")
        text = path.read_bytes().decode("utf-8", errors="replace")
        outer = self.file
        self.file = str(path)
        self.include_stack.append(path.resolve())
        for number, line in logical_lines(text, self.issue):
            self.process(number, line, path.parent)
        self.include_stack.pop()
        self.file = outer

    # ---- numbers ------------------------------------------------------------------------------------
    def number(self, number, word, what, sane=None):
        """A finite float from a deck word, or None with an issue naming ``what``, the line and the value.

        Refused: text that is not a number, NaN and inf, ``|x| > MAX_ABS_VALUE``,
        and, with ``sane`` (a key of ``SANE_RANGES``), a non-zero value whose
        magnitude is outside that range (zero and negative values are left to the caller).
        """
        try:
            value = float(word)
        except (TypeError, ValueError):
            self.issue(number, IssueKind.WARNING, f"{what} = {word!r}: not a number; not interpreted")
            return None
        if not math.isfinite(value):
            self.issue(number, IssueKind.WARNING, f"{what} = {word!r}: not a finite number; not interpreted")
            return None
        if abs(value) > MAX_ABS_VALUE:
            self.issue(number, IssueKind.WARNING, f"{what} = {word!r}: absurd (|x| > {MAX_ABS_VALUE:g}); not "
                                                  "interpreted")
            return None
        if sane is not None and value != 0.0:  # zero and the sign are judged by the caller
            lo, hi = SANE_RANGES[sane]
            if not lo <= abs(value) <= hi:
                self.issue(number, IssueKind.WARNING, f"{what} = {word!r}: outside the sane range [{lo:g}, {hi:g}] "
                                                      f"(SI) for a {sane}; not interpreted")
                return None
        return value

    def integer(self, number, word, what, minimum=1):
        value = self.number(number, word, what)
        if value is None:
            return None
        if value != int(value) or value < minimum or value > 1_000_000:
            self.issue(number, IssueKind.WARNING, f"{what} = {word!r}: must be an integer in [{minimum}, 1000000]; "
                                                  "not interpreted")
            return None
        return int(value)

    # ---- commands -----------------------------------------------------------------------------------
    def process(self, number, line, directory):
        line = strip_comment(line)
        if not line.strip():
            return
        words0 = line.split()
        if words0 and words0[0] in ("label",):
            return  # labels are not substituted by LIGGGHTS
        line = self.variables.substitute(number, line)
        if line is None:
            return
        try:
            words = split_words(line)
        except ValueError:
            self.issue(number, IssueKind.WARNING, f"unbalanced quote in {line.strip()[:80]!r}; line not interpreted")
            return
        if not words:
            return
        command, args = words[0], words[1:]
        handler = getattr(self, "cmd_" + command, None) if NAME.match(command) else None
        if handler is not None:
            handler(number, args, directory)
        elif command in compat.OUTSIDE_COMMANDS:
            self.issue(number, IssueKind.UNSUPPORTED, compat.outside_message(command, compat.OUTSIDE_COMMANDS[command]))
        elif command in NEVER_RUN_COMMANDS:
            self.issue(number, IssueKind.WARNING, f"'{command}' command not executed (mastercurve never runs anything "
                                                  "from a deck); what it would do is not known here")
        elif command in CONTROL_COMMANDS:
            self.issue(number, IssueKind.INFO, f"'{command}' not followed: the deck is read once, top to bottom")
        elif command in NEUTRAL_COMMANDS:
            return
        else:
            shown = command if len(command) <= 40 else command[:40] + "..."
            self.issue(number, IssueKind.UNSUPPORTED, f"command {shown!r} is not interpreted")

    def cmd_variable(self, number, args, directory):
        self.variables.define(number, args)

    def cmd_units(self, number, args, directory):
        if len(args) != 1:
            self.issue(number, IssueKind.WARNING, "units: needs one style; not interpreted")
            return
        self.model.units = args[0]
        if args[0] != "si":
            self.issue(number, IssueKind.UNSUPPORTED, f"units {args[0]}: only 'units si' is interpreted; the numbers "
                                                      "of this deck are not in SI")

    def cmd_neighbor(self, number, args, directory):
        """``neighbor skin style``: the skin (what a wall's neighbour list and a liquid bridge reach)."""
        if args:
            self.model.neighbor_skin_m = self.number(number, args[0], "neighbor skin")

    def cmd_neigh_modify(self, number, args, directory):
        """``neigh_modify ... contact_distance_factor f`` (neighbor.cpp:1917-1920); the rest is neutral."""
        if "contact_distance_factor" in args[:-1]:
            word = args[args.index("contact_distance_factor") + 1]
            self.model.contact_distance_factor = self.number(number, word, "neigh_modify contact_distance_factor")

    def cmd_timestep(self, number, args, directory):
        if len(args) != 1:
            self.issue(number, IssueKind.WARNING, "timestep: needs one value; not interpreted")
            return
        dt = self.number(number, args[0], "timestep", sane="timestep")
        if dt is not None and not dt > 0:
            self.issue(number, IssueKind.WARNING, f"timestep = {dt!r}: must be > 0 s; not interpreted")
            dt = None
        if dt is not None:
            if self.model.timestep_s is not None:
                self.issue(number, IssueKind.INFO, f"timestep changes from {self.model.timestep_s:g} s (line "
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
        self.issue(number, IssueKind.INFO, "'clear' resets LIGGGHTS; everything read so far is kept (the analysis sees "
                                           "the deck as one)")

    def cmd_atom_style(self, number, args, directory):
        if args:
            self.model.atom_style = args[0]
        kinds = dict.fromkeys(compat.OUTSIDE_ATOM_STYLES[w] for w in args if w in compat.OUTSIDE_ATOM_STYLES)
        for kind in kinds:
            self.issue(number, IssueKind.UNSUPPORTED, compat.outside_message(f"atom_style {' '.join(args)}", kind))

    def cmd_read_data(self, number, args, directory):
        """``read_data FILE [keywords]``: the sizes, densities and types of its atoms become species.

        One :class:`Species` per atom type (``source = "read_data"``, ``count`` atoms,
        the radius range of that type), or per (type, density) if a type has
        several densities (at most ``MAX_DATA_DENSITIES`` per type: then its
        lightest and heaviest).
        """
        if not args:
            self.issue(number, IssueKind.WARNING, "read_data: needs a file name; not interpreted")
            return
        target = Path(args[0])
        target = target if target.is_absolute() else Path(directory) / target
        if len(args) > 1:
            self.issue(number, IssueKind.INFO, f"read_data {args[0]}: keywords {' '.join(args[1:])[:60]!r} are not "
                                               "interpreted (the atoms are read as in the file)")
        style = self.model.atom_style or "atomic"
        try:
            data = read_data_file(target, atom_style=style)
        except DataFileError as err:
            self.issue(number, IssueKind.WARNING, f"read_data {args[0]}: {err}; its particles are not analysed")
            return
        self.model.data_files.append(data)
        if self.model.n_atom_types is None:
            self.model.n_atom_types = data.n_atom_types
        label = f"read_data {Path(args[0]).name}"
        self.data_species += species_of_atoms(self, number, label, "read_data", data.types, 0.5 * data.diameters_m,
                                              data.densities_kg_per_m3)
        if not data.n_atoms:
            self.issue(number, IssueKind.WARNING, f"{label}: the file has no atoms")

    def cmd_read_restart(self, number, args, directory):
        """``read_restart FILE``: its particles, read by LIGGGHTS (``restart_reader``), become species.

        Without a ``restart_reader`` (``check --no-liggghts``, or :func:`read_deck`
        called alone) the file is not read and one line says so; a missing file or
        one LIGGGHTS cannot read (another version) is one line too.
        """
        if not args:
            self.issue(number, IssueKind.WARNING, "read_restart: needs a file name; not interpreted")
            return
        if self.restart_reader is None:
            self.issue(number, IssueKind.UNSUPPORTED, "read_restart: particles from a restart file are not read "
                                                      "without LIGGGHTS (check reads them with LIGGGHTS, not with "
                                                      "--no-liggghts); their sizes are unknown here")
            return
        target = Path(args[0])
        target = target if target.is_absolute() else Path(directory) / target
        if "*" in args[0] or "%" in args[0]:
            self.issue(number, IssueKind.UNSUPPORTED, f"read_restart {args[0]}: restarts with '*' or '%' in the name "
                                                      "are not read; their particles are not analysed")
            return
        if not target.is_file():
            self.issue(number, IssueKind.WARNING, f"read_restart {args[0]}: file not found (looked for {target}); its "
                                                  "particles are not analysed, the rest of the deck is")
            return
        try:
            atoms = self.restart_reader(target)
        except RestartError as err:
            self.issue(number, IssueKind.WARNING, f"read_restart {args[0]}: {err}; its particles are not analysed")
            return
        label = f"read_restart {Path(args[0]).name}"
        self.issue(number, IssueKind.INFO, f"{label}: {len(atoms.types)} particles read by LIGGGHTS"
                                           + (f"; {atoms.note}" if atoms.note else ""))
        if self.model.n_atom_types is None and len(atoms.types):
            self.model.n_atom_types = int(atoms.types.max())
        self.data_species += species_of_atoms(self, number, label, "read_restart", atoms.types, atoms.radii_m,
                                              atoms.densities_kg_per_m3)
        if not len(atoms.types):
            self.issue(number, IssueKind.WARNING, f"{label}: the restart has no atoms")

    def cmd_include(self, number, args, directory):
        if len(args) != 1:
            self.issue(number, IssueKind.WARNING, "include: needs one file name; not interpreted")
            return
        target = Path(args[0])
        target = target if target.is_absolute() else Path(directory) / target
        if not target.is_file():
            self.issue(number, IssueKind.WARNING, f"include {args[0]}: file not found (looked for {target}); not read")
            return
        if target.resolve() in self.include_stack:
            self.issue(number, IssueKind.WARNING, f"include {args[0]}: includes itself (a cycle); not read again")
            return
        try:
            self.read_file(target, number)
        except DeckReadError as err:
            self.issue(number, IssueKind.WARNING, f"include {args[0]}: {err}")

    def cmd_pair_style(self, number, args, directory):
        if not args:
            self.issue(number, IssueKind.WARNING, "pair_style: needs a style; not interpreted")
            return
        if args[0] == "none":
            self.model.pair = None
            return
        style, omp = compat.serial_style(args[0])
        if omp:
            self.issue(number, IssueKind.INFO, compat.omp_message(f"pair_style {args[0]}", f"pair_style {style}"))
        if style in compat.LEGACY_PAIR_STYLES:
            args = self.legacy_style(number, f"pair_style {style}", compat.LEGACY_PAIR_STYLES[style], args[1:])
            if args is None:
                return
            style = "gran"
        else:
            args = [style, *args[1:]]
        if style != "gran":
            self.issue(number, IssueKind.UNSUPPORTED, f"pair_style {args[0]}: only 'pair_style gran' is interpreted")
            return
        model = self.contact_model(number, "pair_style gran", args[1:])
        if model is not None:
            self.model.pair = model

    def cmd_create_atoms(self, number, args, directory):
        if not args:
            self.issue(number, IssueKind.WARNING, "create_atoms: needs an atom type")
            return
        t = self.integer(number, args[0], "create_atoms type")
        if t is not None and t not in self.created_types:
            self.created_types.append(t)
            self.type_sizes.setdefault(t, {"line": number})
        self.book.create_atoms(number, t, args[1:])

    def cmd_velocity(self, number, args, directory):
        self.book.velocity(number, args)

    def cmd_group(self, number, args, directory):
        self.book.group(number, args)

    def cmd_set(self, number, args, directory):
        if len(args) < 2:
            self.issue(number, IssueKind.WARNING, "set: needs a target and an id")
            return
        target, ident, rest = args[0], args[1], args[2:]
        if target == "type":
            t = self.integer(number, ident, "set type")
            types = [] if t is None else [t]
        elif target == "group" and ident == "all":
            types = list(self.created_types)
        elif target in ("atom", "group") and self.book.handles_set(target, ident):
            self.book.set_atoms(number, target, ident, rest)
            return
        else:
            self.issue(number, IssueKind.UNSUPPORTED, f"set {target} {ident}: only 'set type T' and 'set group all' "
                                                      "are interpreted")
            return
        for key, value in zip(rest[::2], rest[1::2]):
            if key in ("diameter", "density"):
                x = self.number(number, value, f"set {key}", sane=key)
                if x is not None:
                    for t in types:
                        self.type_sizes.setdefault(t, {"line": number})[key] = x
                    self.book.type_set(types, key)
            elif key in ("vx", "vy", "vz"):
                v = self.number(number, value, f"set {key}", sane="property")
                if v is not None:
                    self.book.type_velocity(number, f"set {target} {ident}", types, "xyz".index(key[1]), v)
            else:
                self.issue(number, IssueKind.INFO, f"set {key}: not used by the contact analysis")

    def cmd_fix(self, number, args, directory):
        """``fix ID group style args``: to the handler of ``style`` in ``FIX_STYLES`` (or ``FIX_STYLE_PREFIXES``)."""
        if len(args) < 3:
            self.issue(number, IssueKind.WARNING, "fix: needs an id, a group and a style; not interpreted")
            return
        fix_id, group, style, rest = args[0], args[1], args[2], args[3:]
        serial, omp = compat.serial_style(style)
        if omp and (serial in FIX_STYLES or serial in compat.LEGACY_WALL_STYLES):
            self.issue(number, IssueKind.INFO, compat.omp_message(f"fix {fix_id} {style}", serial))
            style = serial
        if style in compat.LEGACY_WALL_STYLES:
            walls = self.legacy_style(number, f"fix {fix_id} {style}", compat.LEGACY_WALL_STYLES[style], rest,
                                      wall=True)
            for words in walls or ():  # a 1.x 'zplane lo hi' is two walls
                self.fix_wall_gran(number, fix_id, group, "wall/gran", words, directory)
            return
        elif style in compat.LEGACY_FIX_STYLES:
            new, version = compat.LEGACY_FIX_STYLES[style]
            if style == "mesh/gran" and rest and rest[0] not in ("file", "fix", "generate"):
                rest, notes = compat.legacy_1x_mesh(rest)  # LIGGGHTS 1.x: filename walltype scale offsets angles
                for kind, text in notes:
                    self.issue(number, IssueKind.WARNING if kind == "warning" else IssueKind.INFO,
                               f"fix {fix_id} {style}: {text}")
                if rest is None:
                    return
                version = f"{compat.LEGACY_1X_VERSION} positional form, fix_meshGran.cpp lines 60-72 of 1.1.7"
                self.issue(number, IssueKind.INFO, f"fix {fix_id} {style} ({version}) read as {new} "
                                                   f"'{' '.join(rest)}'")
            else:
                self.issue(number, IssueKind.INFO, f"fix {fix_id} {style} ({version}) read as {new}")
            style = new
        if style == "wall/gran" and rest and (rest[0] in compat.LAMMPS_WALL_STYLES or _is_number(rest[0])):
            self.issue(number, IssueKind.UNSUPPORTED, f"fix {fix_id} wall/gran {' '.join(rest)[:48]}: LAMMPS' form "
                                                      "'wall/gran [hooke|hooke/history|hertz/history] Kn Kt gamma_n "
                                                      "gamma_t xmu dampflag wallstyle ...' (LAMMPS src/GRANULAR/"
                                                      "fix_wall_gran.cpp), not LIGGGHTS'; not interpreted")
            return
        outside = compat.outside_of(compat.OUTSIDE_FIX_STYLES, style)
        if outside is not None:
            self.issue(number, IssueKind.UNSUPPORTED, compat.outside_message(f"fix {fix_id} {style}", outside))
            if style.startswith("particletemplate/"):
                self.outside_templates.add(fix_id)
            return
        handler = FIX_STYLES.get(style)
        if handler is None:
            handler = next((h for prefix, h in FIX_STYLE_PREFIXES.items() if style.startswith(prefix)), None)
        if handler is None:
            self.issue(number, IssueKind.UNSUPPORTED, f"fix {fix_id} {style}: fix style not interpreted")
            return
        handler(self, number, fix_id, group, style, rest, directory)

    def legacy_style(self, number, where, law, args, wall=False):
        """The 3.x arguments of a LIGGGHTS 1.x or 2.x pair or wall style (one INFO line naming the mapping).

        A pair style gives its ``pair_style gran`` words, a wall style a list of
        the words of each of its walls (a 1.x ``zplane lo hi`` gives two); None
        (or no walls) if not interpreted.
        """
        model, tangential = law
        if args and _is_number(args[0]):
            return self.legacy_1x_style(number, where, law, args, wall)
        self.issue(number, IssueKind.INFO, compat.legacy_message(where, model, tangential))
        words, notes = compat.legacy_arguments(where, model, tangential, args, wall=wall)
        for kind, text in notes:
            self.issue(number, IssueKind.UNSUPPORTED if kind == "unsupported" else IssueKind.INFO, f"{where}: {text}")
        if any(kind == "unsupported" for kind, _ in notes):
            return None
        return [words] if wall else ["gran", *words]

    def legacy_1x_style(self, number, where, law, args, wall):
        """The positional forms: LIGGGHTS 1.x ``dampflag cohesionflag [wall args]`` (read), LAMMPS' ``Kn Kt ...``
        (named, not read); see :func:`mastercurve.io.deckcompat.legacy_1x_flags`."""
        model, tangential = law
        shown = f"{where} {' '.join(args)[:48]}"
        if compat.is_lammps_form(args):
            self.issue(number, IssueKind.UNSUPPORTED, f"{shown}: LAMMPS' positional form 'Kn Kt gamma_n gamma_t xmu "
                                                      "dampflag' (explicit coefficients, LAMMPS src/GRANULAR/"
                                                      "pair_gran_hooke_history.cpp settings()), neither LIGGGHTS 1.x "
                                                      "('dampflag cohesionflag') nor 3.x; not interpreted")
            return None
        flags = compat.legacy_1x_flags(args)
        if flags is None or (not wall and len(args) != 2):
            self.issue(number, IssueKind.WARNING, f"{shown}: LIGGGHTS 1.x takes 'dampflag cohesionflag' (dampflag "
                                                  "0..3, cohesionflag 0 or 1: 'Illegal pair_style command' "
                                                  "otherwise); not interpreted")
            return None
        words, settings = compat.legacy_1x_model_words(model, tangential, flags)
        if flags[1] and not wall:
            self.issue(number, IssueKind.INFO, f"{where}: 1.2's pair rolling torque is mu_r kn delta R_i along "
                                               "(R_i w_i + R_j w_j)/r, 3.x cdt's mu_r kn delta R* along w_i - w_j "
                                               "(rolling_model_cdt.h lines 135-145); analysed as 3.x cdt")
        if not wall:
            self.issue(number, IssueKind.INFO, compat.legacy_1x_message(where, model, tangential, flags,
                                                                        ["gran", *words, *settings]))
            return ["gran", *words, *settings]
        walls, notes = compat.legacy_1x_wall(args[2:])
        kinds = {"info": IssueKind.INFO, "unsupported": IssueKind.UNSUPPORTED, "warning": IssueKind.WARNING}
        for kind, text in notes:
            self.issue(number, kinds[kind], f"{where}: {text}")
        if any(kind != "info" for kind, _ in notes):
            return None
        out = [[*words, *w, *settings] for w in walls]
        for w in out:
            self.issue(number, IssueKind.INFO, compat.legacy_1x_message(where, model, tangential, flags, w))
        return out

    # ---- fix styles: handler(number, fix id, group, style, the words after the style, the deck's folder) ------
    def fix_neutral(self, number, fix_id, group, style, args, directory):
        """A fix that does not change the normal contact, its time step or the particle sizes."""

    def fix_insert(self, number, fix_id, group, style, args, directory):
        """``fix ID G insert/pack|stream|rate/region ... vel constant vx vy vz`` (``vel uniform|gaussian vx vy vz
        ...``: its mean): the velocity of the inserted particles (fix_insert.cpp lines 222-250 of 3.8.0)."""
        for k, key in enumerate(args):
            if key == "vel" and k + 4 < len(args) and args[k + 1] in ("constant", "uniform", "gaussian"):
                vals = [self.number(number, w, f"fix {fix_id} {style} vel", sane="property") for w in args[k + 2:k + 5]]
                if None not in vals:
                    self.book.insertion_velocity(number, fix_id, style, vals)
                return

    def fix_wall_gran(self, number, fix_id, group, style, args, directory):
        """One :class:`ContactModel` per primitive, or per mesh of ``meshes id ...``, into ``DeckModel.walls``."""
        source = f"fix {fix_id} wall/gran"
        model = self.contact_model(number, source, args, wall=True)
        if model is None:
            return
        model.group, model.fix_id = group, fix_id
        if group != "all":
            self.issue(number, IssueKind.INFO, f"{source} acts on group {group!r}; groups are not tracked: every "
                                               "particle type is analysed against it")
        if model.wall_style != "mesh":
            self.model.walls.append(model)
            return
        if self.wall_fixes_of_mesh_style:
            self.issue(number, IssueKind.WARNING, f"{source}: a second wall/gran of mesh style (the first is fix "
                                                  f"{self.wall_fixes_of_mesh_style[0]}); LIGGGHTS 3.8 stops: 'More "
                                                  "than one wall of type 'mesh' is not supported' (fix_wall_gran.cpp "
                                                  "line 634)")
        self.wall_fixes_of_mesh_style.append(fix_id)
        for mesh_id in model.mesh_id.split():
            mesh = self.model.meshes.get(mesh_id)
            if mesh is None:
                self.issue(number, IssueKind.WARNING, f"{source}: mesh {mesh_id!r} is not a fix mesh/surface defined "
                                                      "above (LIGGGHTS: 'could not find fix mesh id you provided'); "
                                                      "not analysed")
                continue
            if mesh.atom_type is None:
                self.issue(number, IssueKind.WARNING, f"{source}: mesh {mesh_id} (line {mesh.line}) has no valid "
                                                      "'type'; its contact is not analysed")
                continue
            if mesh.error:
                self.issue(number, IssueKind.INFO, f"{source}: mesh {mesh_id} (line {mesh.line}): its file could not "
                                                   "be read, so its geometry is unknown; its face contact (material "
                                                   f"type {mesh.atom_type}) is analysed")
            entry = ContactModel(source=f"{source} mesh {mesh_id}", line=number, model=model.model,
                                 tangential=model.tangential, settings=dict(model.settings),
                                 wall_type=mesh.atom_type, wall_style="mesh", group=group, fix_id=fix_id,
                                 mesh_id=mesh_id, mesh=mesh, cohesion=model.cohesion,
                                 rolling_friction=model.rolling_friction)
            self.model.walls.append(entry)

    def fix_mesh_surface(self, number, fix_id, group, style, args, directory):
        """``fix ID group mesh/surface file F [type T] [...] [move ...] [rotate ...] [scale s] [...]``."""
        where = f"fix {fix_id} {style}"
        if style not in MESH_STYLES_DEBIAN:
            self.issue(number, IssueKind.INFO, f"{where}: style {style} is not in Debian's LIGGGHTS 3.8.0 (it has "
                                               f"{', '.join(MESH_STYLES_DEBIAN)}); read as mesh/surface")
        if len(args) < 2 or args[0] not in ("file", "fix", "generate"):
            self.issue(number, IssueKind.WARNING, f"{where}: expects 'file NAME' (LIGGGHTS: expecting keyword 'file', "
                                                  "'generate' or 'fix'); not interpreted")
            return
        if args[0] != "file":
            self.issue(number, IssueKind.UNSUPPORTED, f"{where}: meshes from '{args[0]}' are not read (only 'file')")
            return
        mesh = MeshSurface(fix_id=fix_id, style=style, line=number, file=args[1])
        k = 2
        while k < len(args):
            key = args[k]
            if key == "type" and k + 1 < len(args):
                mesh.atom_type = self.integer(number, args[k + 1], f"{where} type")
                k += 2
            elif key == "move" and k + 3 < len(args):
                vals = [self.number(number, w, f"{where} move", sane="property") for w in args[k + 1:k + 4]]
                if None not in vals:
                    mesh.transforms.append(("move", tuple(vals)))
                k += 4
            elif key == "rotate" and k + 6 < len(args) and args[k + 1] == "axis" and args[k + 5] == "angle":
                vals = [self.number(number, w, f"{where} rotate", sane="property")
                        for w in args[k + 2:k + 5] + [args[k + 6]]]
                if None not in vals:
                    if math.hypot(*vals[:3]) < ROTATE_AXIS_MIN:
                        self.issue(number, IssueKind.WARNING, f"{where}: rotate axis of magnitude < "
                                                              f"{ROTATE_AXIS_MIN:g} (LIGGGHTS: 'illegal magnitude of "
                                                              "rotation axis'); ignored")
                    else:
                        mesh.transforms.append(("rotate", tuple(vals)))
                k += 7
            elif key == "scale" and k + 1 < len(args):
                factor = self.number(number, args[k + 1], f"{where} scale", sane="property")
                if factor is not None:
                    if factor == 0.0:
                        self.issue(number, IssueKind.WARNING, f"{where}: scale 0 collapses the mesh; ignored")
                    else:
                        mesh.transforms.append(("scale", (factor,)))
                k += 2
            elif key in MESH_KEYWORD_ARGS:
                n = MESH_KEYWORD_ARGS[key]
                if k + n >= len(args):
                    self.issue(number, IssueKind.WARNING, f"{where}: keyword {key!r} needs {n} value(s)")
                    break
                self.issue(number, IssueKind.INFO, f"{where}: {key} {' '.join(args[k + 1:k + 1 + n])} is not used by "
                                                   "the normal-contact analysis")
                k += 1 + n
            else:
                self.issue(number, IssueKind.INFO, f"{where}: keyword {key!r} not interpreted")
                k += 1
        if mesh.atom_type is None and "type" not in args[2:]:
            self.issue(number, IssueKind.WARNING, f"{where}: no 'type T' (the mesh's material); its contact cannot be "
                                                  "analysed")
        target = Path(mesh.file)
        target = target if target.is_absolute() else Path(directory) / target
        mesh.path = str(target)
        try:
            stl = read_stl(target)
        except StlError as err:
            mesh.error = str(err)
            self.issue(number, IssueKind.WARNING, f"{where}: mesh file {mesh.file!r}: {err}; LIGGGHTS would stop here. "
                                                  "The rest of the deck is still read")
        else:
            mesh.format, mesh.triangles = stl.format, transform_triangles(stl.triangles, mesh.transforms)
            if not np.isfinite(mesh.triangles).all():
                mesh.error = "the transforms give non-finite coordinates"
                mesh.triangles = None
                self.issue(number, IssueKind.WARNING, f"{where}: move/rotate/scale give non-finite coordinates; "
                                                      "geometry not used")
            elif not np.isfinite(triangle_normals(mesh.triangles)).all():
                self.issue(number, IssueKind.INFO, f"{where}: {mesh.file} has facets without area (LIGGGHTS may refuse "
                                                   "them)")
        if fix_id in self.model.meshes:
            self.issue(number, IssueKind.INFO, f"{where}: fix id {fix_id} defined again (line "
                                               f"{self.model.meshes[fix_id].line}); the last one is used")
        self.model.meshes[fix_id] = mesh

    def fix_check_timestep(self, number, fix_id, group, style, args, directory):
        """``fix ID group check/timestep/gran [check_every_time] N f_rayleigh f_hertz [warn ..] [vmax v]``."""
        where = f"fix {fix_id} check/timestep/gran"
        k = 1 if args[:1] == ["check_every_time"] else 0
        if len(args) < k + 3:
            self.issue(number, IssueKind.WARNING, f"{where}: needs N, the Rayleigh and the Hertz fraction; not "
                                                  "interpreted")
            return
        every = self.integer(number, args[k], f"{where} N")
        fr = self.number(number, args[k + 1], f"{where} Rayleigh fraction", sane="property")
        fh = self.number(number, args[k + 2], f"{where} Hertz fraction", sane="property")
        vmax = 0.0
        j = k + 3
        while j < len(args):
            if args[j] in ("warn", "error") and j + 1 < len(args):
                j += 2
            elif args[j] == "vmax" and j + 1 < len(args):
                vmax = self.number(number, args[j + 1], f"{where} vmax", sane="property")
                j += 2
            else:
                self.issue(number, IssueKind.INFO, f"{where}: keyword {args[j]!r} not interpreted")
                j += 1
        if None in (every, fr, fh, vmax):
            return
        self.model.timestep_checks.append(TimestepCheck(fix_id=fix_id, line=number, every=every,
                                                        fraction_rayleigh_limit=fr, fraction_hertz_limit=fh,
                                                        vmax_m_per_s=abs(vmax)))

    def fix_property_global(self, number, fix_id, group, style, args, directory):
        if len(args) < 2:
            self.issue(number, IssueKind.WARNING, "fix property/global: needs a name and a style; not interpreted")
            return
        name, style, rest = args[0], args[1], args[2:]
        if style in ("peratomtypepair", "atomtypepair", "matrix"):
            if not rest:
                self.issue(number, IssueKind.WARNING, f"property/global {name} {style}: needs the number of columns")
                return
            n = self.integer(number, rest[0], f"property/global {name} columns")
            if n is None:
                return
            values = [self.number(number, w, f"property/global {name} value {k + 1}", sane="property")
                      for k, w in enumerate(rest[1:])]
            if any(v is None for v in values):
                return
            if len(values) != n * n and style != "matrix":
                self.issue(number, IssueKind.WARNING, f"property/global {name} {style} {n}: {len(values)} values, "
                                                      f"LIGGGHTS needs {n}x{n} = {n * n}; not interpreted")
                return
            if style != "matrix" and any(values[i * n + j] != values[j * n + i] for i in range(n) for j in range(n)):
                self.issue(number, IssueKind.WARNING, f"property/global {name}: the {n}x{n} table is not symmetric "
                                                      "(LIGGGHTS refuses it); not interpreted")
                return
            prop = Property(name, "peratomtypepair", values, n, number)
        elif style in ("scalar", "vector", "peratomtype", "atomtype"):
            values = [self.number(number, w, f"property/global {name} value {k + 1}", sane="property")
                      for k, w in enumerate(rest)]
            if any(v is None for v in values) or not values:
                if not values:
                    self.issue(number, IssueKind.WARNING, f"property/global {name}: no values; not interpreted")
                return
            kind = "scalar" if style == "scalar" else "peratomtype"
            prop = Property(name, kind, values, len(values), number)
        else:
            self.issue(number, IssueKind.WARNING, f"property/global {name}: style {style!r} is unknown (valid: scalar, "
                                                  "vector, peratomtype, peratomtypepair, matrix); not interpreted")
            return
        if name in PROPERTY_RANGES:
            lo, hi = PROPERTY_RANGES[name]
            bad = [v for v in prop.values if not lo <= v <= hi]
            if bad:
                self.issue(number, IssueKind.WARNING, f"property/global {name} = {bad[0]!r}: outside the sane range "
                                                      f"[{lo:g}, {hi:g}] (SI); not interpreted")
                return
        if name in self.model.properties:
            self.issue(number, IssueKind.INFO, f"property/global {name} defined again (first on line "
                                               f"{self.model.properties[name].line}); LIGGGHTS refuses a second fix of "
                                               "the same name; the last one is analysed")
        if name in MODEL_PROPERTIES:
            self.issue(number, IssueKind.INFO, f"property/global {name}: read (cohesion / rolling-friction models); "
                                               "not used by the normal-contact analysis")
        elif name not in CONTACT_PROPERTIES:
            self.issue(number, IssueKind.INFO, f"property/global {name}: not used by the normal-contact analysis")
        self.model.properties[name] = prop

    def fix_particle_template(self, number, fix_id, group, style, args, directory):
        if not args:
            self.issue(number, IssueKind.WARNING, f"fix {fix_id} particletemplate/sphere: needs a seed; not "
                                                  "interpreted")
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
                    self.issue(number, IssueKind.UNSUPPORTED, f"fix {fix_id}: density {args[k + 1]} (only constant)")
                density = self.number(number, args[k + 2], f"fix {fix_id} density", sane="density")
                k += 3
            elif key == "radius" and k + 2 < len(args):
                radius, k = self.radius_spec(number, fix_id, args, k)
            elif key in ("volume_limit", "region", "relative", "region_variable", "additional_group") \
                    and k + 1 < len(args):
                k += 2
            else:
                self.issue(number, IssueKind.INFO, f"fix {fix_id} particletemplate/sphere: keyword {key!r} not "
                                                   "interpreted")
                k += 1
        if atom_type is None or radius is None or density is None:
            missing = [n for n, v in (("atom_type", atom_type), ("radius", radius), ("density", density)) if v is None]
            self.issue(number, IssueKind.WARNING, f"fix {fix_id} particletemplate/sphere: no valid "
                                                  f"{', '.join(missing)}; not analysed")
            return
        bad = [f"{n} = {v!r}" for n, v in (("radius", radius[0]), ("density", density)) if not v > 0]
        if bad:
            self.issue(number, IssueKind.WARNING, f"fix {fix_id}: {', '.join(bad)} must be > 0; not analysed")
            return
        self.templates[fix_id] = Species(label=f"{fix_id}", atom_type=atom_type, radius_min_m=radius[0],
                                         radius_max_m=radius[1], density_kg_per_m3=density, line=number,
                                         source="particletemplate/sphere")

    def radius_spec(self, number, fix_id, args, k):
        style = args[k + 1]
        if style == "constant":
            r = self.number(number, args[k + 2], f"fix {fix_id} radius", sane="radius")
            return (None if r is None else (r, r)), k + 3
        if style in ("uniform", "gaussian", "lognormal") and k + 4 < len(args):
            a = self.number(number, args[k + 3], f"fix {fix_id} radius {style} parameter 1")
            b = self.number(number, args[k + 4], f"fix {fix_id} radius {style} parameter 2")
            self.issue(number, IssueKind.WARNING, f"fix {fix_id}: radius {style} is refused by LIGGGHTS 3.8 PUBLIC "
                                                  "(only 'radius constant'; use several templates and "
                                                  "particledistribution/discrete); analysed over its range")
            if a is None or b is None:
                return None, k + 5
            if style == "uniform":
                rng = (a, b)
            elif style == "gaussian":
                rng = (max(a - GAUSSIAN_SIGMAS * b, 0.0), a + GAUSSIAN_SIGMAS * b)
                self.issue(number, IssueKind.INFO, f"fix {fix_id}: gaussian radius analysed over mu +- "
                                                   f"{GAUSSIAN_SIGMAS:g} sigma")
            else:
                lo_exp, hi_exp = a - GAUSSIAN_SIGMAS * b, a + GAUSSIAN_SIGMAS * b
                rng = (math.exp(min(lo_exp, 700.0)), math.exp(min(hi_exp, 700.0)))  # exp(700) is finite
                self.issue(number, IssueKind.INFO, f"fix {fix_id}: lognormal radius analysed over exp(mu +- "
                                                   f"{GAUSSIAN_SIGMAS:g} sigma)")
            if not (rng[0] > 0 and rng[1] >= rng[0]):
                self.issue(number, IssueKind.WARNING, f"fix {fix_id}: radius range {rng} is not a range of positive "
                                                      "radii")
                return None, k + 5
            lo, hi = SANE_RANGES["radius"]
            if not (lo <= rng[0] and rng[1] <= hi):
                self.issue(number, IssueKind.WARNING, f"fix {fix_id}: radius range ({rng[0]:g}, {rng[1]:g}) m is "
                                                      f"outside the sane range [{lo:g}, {hi:g}] m; not analysed")
                return None, k + 5
            return rng, k + 5
        self.issue(number, IssueKind.UNSUPPORTED, f"fix {fix_id}: radius {style} not interpreted")
        return None, k + 2

    def fix_particle_distribution(self, number, fix_id, group, style, args, directory):
        if len(args) < 2:
            self.issue(number, IssueKind.WARNING, f"fix {fix_id} particledistribution/discrete: too few arguments")
            return
        n = self.integer(number, args[1], f"fix {fix_id} number of templates")
        if n is None:
            return
        pairs = args[2:]
        if len(pairs) != 2 * n:
            self.issue(number, IssueKind.WARNING, f"fix {fix_id}: {n} templates need {2 * n} arguments (id weight), "
                                                  f"got {len(pairs)}; not interpreted")
            return
        for template, weight in zip(pairs[::2], pairs[1::2]):
            if template not in self.templates and template not in self.outside_templates:
                self.issue(number, IssueKind.WARNING, f"fix {fix_id}: template {template!r} is not a particletemplate/"
                                                      "sphere defined above")
            self.number(number, weight, f"fix {fix_id} weight of {template}")

    def fix_pour(self, number, fix_id, group, style, args, directory):
        """``fix pour`` / ``pour/legacy``: a particle source (:meth:`ParticleBook.fix_pour`)."""
        self.book.fix_pour(number, fix_id, style, args)

    def fix_gravity(self, number, fix_id, group, style, args, directory):
        if len(args) >= 5 and args[1] == "vector":
            g = self.number(number, args[0], f"fix {fix_id} gravity magnitude", sane="gravity")
            vec = [self.number(number, w, f"fix {fix_id} gravity vector") for w in args[2:5]]
            if g is None or any(v is None for v in vec) or not any(vec):
                return
            self.model.gravity_m_per_s2 = abs(g)
            self.model.gravity_vector = tuple(vec)
        else:
            self.issue(number, IssueKind.UNSUPPORTED, f"fix {fix_id} gravity: only 'gravity g vector x y z' is "
                                                      "interpreted")

    # ---- contact models ------------------------------------------------------------------------------
    def contact_model(self, number, source, args, wall=False):
        """Parse ``model M tangential T [cohesion C] [rolling_friction R] [surface S] ... key on|off``."""
        words = list(args)
        found = ContactModel(source=source, line=number, model="")
        k, n_meshes, first_setting, order_warned, fork = 0, None, None, False, False
        while k < len(words):
            key = words[k]
            if wall and first_setting and not order_warned and key in WALL_ORDER_KEYWORDS:
                self.issue(number, IssueKind.WARNING, f"{source}: {key!r} comes after the model setting "
                                                      f"{first_setting!r}; LIGGGHTS 3.8 stops ('Unknown argument or "
                                                      "wrong keyword order', fix_wall_gran_base.h line 131): wall "
                                                      "keywords go before the model's on/off settings")
                order_warned = True
            slot = slot_of_keyword(key)
            if (slot is not None or key == SURFACE[0]) and k + 1 < len(words):
                value = words[k + 1]
                if compat.fork_of(key, value) is not None:
                    self.issue(number, IssueKind.UNSUPPORTED, f"{source}: {compat.fork_message(key, value)}")
                    fork = True
                elif slot is None and value in compat.OUTSIDE_SURFACES:
                    self.issue(number, IssueKind.UNSUPPORTED,
                               compat.outside_message(f"{source}: surface {value}", compat.OUTSIDE_SURFACES[value]))
                elif slot is None:
                    if value != SURFACE[1]:
                        self.issue(number, IssueKind.UNSUPPORTED, f"{source}: {key} {value} is not interpreted")
                elif not slot.unread:
                    setattr(found, slot.column, value)
                elif value != slot.off:  # a slot whose models check does not measure yet: named, not measured
                    setattr(found, slot.column, value)
                    self.issue(number, IssueKind.UNSUPPORTED, f"{source}: {key} {value} {slot.unread}")
                k += 2
            elif wall and key == "primitive":
                k = self.primitive(number, source, words, k, found)
                if k is None:
                    return None
            elif wall and key == "mesh":
                found.wall_style = "mesh"
                k += 1
            elif wall and key == "n_meshes" and k + 1 < len(words):
                n_meshes = self.integer(number, words[k + 1], f"{source} n_meshes")
                if n_meshes is None:
                    return None
                k += 2
            elif wall and key == "meshes":
                if found.wall_style != "mesh" or n_meshes is None:
                    self.issue(number, IssueKind.WARNING, f"{source}: 'meshes' needs 'mesh' and 'n_meshes N' before it "
                                                          "(LIGGGHTS stops); not interpreted")
                    return None
                ids = words[k + 1:k + 1 + n_meshes]
                if len(ids) < n_meshes:
                    self.issue(number, IssueKind.WARNING, f"{source}: n_meshes {n_meshes} but {len(ids)} mesh ids "
                                                          "follow 'meshes'; not interpreted")
                    return None
                found.mesh_id = " ".join(ids)  # all ids of the fix; wall_gran() makes one entry per id
                k += 1 + n_meshes
            elif wall and key in WALL_KEYWORD_ARGS and k + WALL_KEYWORD_ARGS[key] < len(words):
                n = WALL_KEYWORD_ARGS[key]
                if key != "track_energy":
                    self.issue(number, IssueKind.INFO, f"{source}: {key} {' '.join(words[k + 1:k + 1 + n])} is not "
                                                       "used by the normal-contact analysis")
                k += 1 + n
            elif wall and key == "contact_area" and k + 1 < len(words):
                k += 3 if words[k + 1] == "constant" and k + 2 < len(words) else 2
                self.issue(number, IssueKind.INFO, f"{source}: contact_area is not used by the normal-contact analysis")
            elif k + 1 < len(words) and words[k + 1] in ("on", "off", "yes", "no"):
                found.settings[key] = words[k + 1] in ("on", "yes")
                first_setting = first_setting or key
                k += 2
            else:
                self.issue(number, IssueKind.INFO, f"{source}: keyword {key!r} not interpreted")
                k += 1
        if fork:
            return None
        if not found.model:
            self.issue(number, IssueKind.WARNING, f"{source}: no 'model' given; not interpreted")
            return None
        law = LAWS.get(found.model)  # the laws of the registry: what the analysis can interpret
        if law is None:
            self.issue(number, IssueKind.UNSUPPORTED, f"{source}: model {found.model} is not interpreted (only "
                                                      f"{', '.join(LAWS)})")
            return None
        refused = [k for k in law.settings_refused if found.settings.get(k)]
        if refused:
            self.issue(number, IssueKind.UNSUPPORTED, f"{source}: model {law.name} with {refused[0]} on is not "
                                                      "interpreted")
            return None
        others = {k for other in LAWS.values() for k in other.settings_used} - set(law.settings_used)
        for key in sorted(others & set(found.settings)):
            self.issue(number, IssueKind.INFO, f"{source}: {key} is not used by model {law.name} in the normal-contact "
                                               "analysis")
        if wall and found.wall_style == "mesh":
            if not found.mesh_id:
                self.issue(number, IssueKind.WARNING, f"{source}: mesh wall without 'n_meshes N meshes id ...' "
                                                      "(LIGGGHTS stops); not interpreted")
                return None
            return found
        if wall and found.wall_type is None:
            self.issue(number, IssueKind.WARNING, f"{source}: no 'primitive type T ...' and no 'mesh'; not interpreted")
            return None
        return found

    def primitive(self, number, source, words, k, found):
        """Parse ``primitive type T style args...`` at ``words[k]``; the next index, or None (with an issue).

        The number of arguments of each style is LIGGGHTS' (``PRIMITIVE_WALL_ARGS``,
        ``primitive_wall_definitions.h`` lines 85-93); all are numbers (``force->numeric``).
        """
        if found.wall_style == "mesh":
            self.issue(number, IssueKind.WARNING, f"{source}: 'mesh' and 'primitive' are incompatible (LIGGGHTS stops)")
            return None
        if k + 3 >= len(words) or words[k + 1] != "type":
            self.issue(number, IssueKind.WARNING, f"{source}: expects 'primitive type T style args'; not interpreted")
            return None
        found.wall_type = self.integer(number, words[k + 2], f"{source} primitive type")
        style = words[k + 3]
        if style not in PRIMITIVE_WALL_ARGS:
            self.issue(number, IssueKind.UNSUPPORTED, f"{source}: primitive wall {style!r} is not a LIGGGHTS 3.8 "
                                                      f"primitive ({', '.join(PRIMITIVE_WALL_ARGS)}; LIGGGHTS stops: "
                                                      "'unknown primitive wall style')")
            return None
        n = PRIMITIVE_WALL_ARGS[style]
        given = words[k + 4:k + 4 + n]
        if len(given) < n:
            self.issue(number, IssueKind.WARNING, f"{source}: primitive {style} needs {n} argument(s), got "
                                                  f"{len(given)} (LIGGGHTS: 'not enough arguments for primitive wall')")
            return None
        names = ("offset",) if n == 1 else ("radius", "centre c1", "centre c2")
        values = [self.number(number, w, f"{source} {style} {name}", sane="property") for w, name in zip(given, names)]
        if None in values or found.wall_type is None:
            return None
        if n == 3 and not values[0] > 0:
            self.issue(number, IssueKind.WARNING, f"{source}: {style} radius {given[0]} must be > 0; not interpreted")
            return None
        found.wall_style, found.primitive_args = style, tuple(values)
        return k + 4 + n

    def finish(self):
        """The :class:`DeckModel`: species of ``create_atoms`` types completed, what is missing reported."""
        m = self.model
        m.species = list(self.templates.values()) + list(self.data_species)
        for t in self.created_types:
            if self.book.all_atoms_set(t):
                continue  # every atom of type t has its own size and density (set atom / set group)
            sizes = self.type_sizes.get(t, {})
            d, rho = sizes.get("diameter"), sizes.get("density")
            if d is None or rho is None:
                self.issue(sizes.get("line", 0), IssueKind.WARNING, f"create_atoms type {t}: no 'set ... diameter' "
                                                                    "and 'density' found (atom_style sphere defaults "
                                                                    "are 1 and 1); not analysed")
                continue
            if not (d > 0 and rho > 0):
                self.issue(sizes.get("line", 0), IssueKind.WARNING, f"type {t}: diameter {d!r}, density {rho!r} "
                                                                    "must be > 0")
                continue
            m.species.append(Species(label="create_atoms", atom_type=t, radius_min_m=0.5 * d,
                                     radius_max_m=0.5 * d, density_kg_per_m3=rho, line=sizes["line"],
                                     source="create_atoms"))
        m.species += self.book.species(self.type_sizes)
        m.motions = self.book.atom_motions(self.type_sizes)
        if m.units is None:
            self.issue(0, IssueKind.WARNING, "no 'units' command: LIGGGHTS defaults to lj, the numbers are read as SI")
        if m.timestep_s is None:
            self.issue(0, IssueKind.WARNING, "no 'timestep' command: steps per contact cannot be judged")
        if not m.species:
            self.issue(0, IssueKind.WARNING, "no particles found (particletemplate/sphere, create_atoms + set, or "
                                             "read_data)")
        if m.pair is None and not m.walls:
            self.issue(0, IssueKind.WARNING, "no granular contact found (pair_style gran / fix wall/gran)")
        return m


# fix style -> its handler (a method of _Reader)
FIX_STYLES = {
    "property/global": _Reader.fix_property_global,
    "custom_property/global": _Reader.fix_property_global,
    "particletemplate/sphere": _Reader.fix_particle_template,
    "wall/gran": _Reader.fix_wall_gran,
    "gravity": _Reader.fix_gravity,
    "check/timestep/gran": _Reader.fix_check_timestep,
    "pour": _Reader.fix_pour,
    "pour/legacy": _Reader.fix_pour,
    **dict.fromkeys(sorted(NEUTRAL_FIXES), _Reader.fix_neutral),
    **dict.fromkeys(("insert/pack", "insert/stream", "insert/rate/region"), _Reader.fix_insert),
}
# families of fix styles, by the start of the style: other LIGGGHTS versions add suffixes
# (mesh/surface/stress, mesh/surface/stress/servo, particledistribution/discrete/massbased)
FIX_STYLE_PREFIXES = {
    "particledistribution/discrete": _Reader.fix_particle_distribution,
    "mesh/surface": _Reader.fix_mesh_surface,
}


def _is_number(word):
    try:
        float(word)
    except ValueError:
        return False
    return True


def read_deck(path, restart_reader=None):
    """Read the LIGGGHTS deck at ``path`` into a :class:`DeckModel` (nothing of the deck is executed).

    ``restart_reader``: a callable ``path -> RestartParticles`` that reads the
    particles of a ``read_restart`` file (e.g. :func:`mastercurve.io.restart.read_restart_particles`,
    which runs LIGGGHTS on the restart alone); None: restart files are not read
    and the deck says so.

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
    reader = _Reader(path, restart_reader)
    reader.read_file(path)
    return reader.finish()
