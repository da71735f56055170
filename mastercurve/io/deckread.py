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
* ``pair_style gran`` and ``fix wall/gran`` (model, settings, cohesion, wall
  type): every primitive LIGGGHTS 3.8 has (``xplane yplane zplane`` with one
  argument, ``xcylinder ycylinder zcylinder`` with three) and mesh walls
  (``mesh n_meshes N meshes id ...``), one :class:`ContactModel` per
  primitive and per mesh, each keeping the id of its ``wall/gran`` fix;
* ``fix mesh/surface`` (and ``mesh/surface/planar``, ``/stress``,
  ``/stress/servo`` of other LIGGGHTS versions): id, material ``type``, the STL
  file (read and checked by :mod:`mastercurve.io.stl`) and ``move``/``rotate``/
  ``scale``, applied in order as LIGGGHTS does (:class:`MeshSurface`);
* particles: ``fix particletemplate/sphere`` (radius and density, a range
  for distributions), ``fix particledistribution/discrete``,
  ``create_atoms`` with ``set ... diameter/density``, and ``read_data`` files
  (:mod:`mastercurve.io.datafile`);
* ``fix check/timestep/gran`` (its limits, for the time-step fractions of
  :mod:`mastercurve.physics.timestep_criteria`).

Every number the reader returns is finite and inside a sane range
(``MAX_ABS_VALUE`` and the per-quantity ``SANE_RANGES``); anything else is an
issue naming the line and the value, and the value is not used.

What LIGGGHTS computes for a wall contact
-----------------------------------------
Read in LIGGGHTS-PUBLIC 3.8 (``src/``):

* **Primitive walls** (``primitive_wall_definitions.h``): a plane
  (``Plane<dim>::resolveContact``, lines 133-142) returns the gap
  ``|x_dim - offset| - r`` and ``delta = offset - x_dim`` along the axis; a
  cylinder (``Cylinder<dim>::resolveContact``, lines 172-194) with ``param =
  (R, c1, c2)`` measures the radial distance ``d`` from its axis and returns
  ``d - R - r`` outside and ``R - d - r`` inside, the normal radial.  The
  centre coordinates are those of ``Dim<dim>`` (line 126): ``c1`` along axis
  ``(dim + 1) % 3``, ``c2`` along ``(dim + 2) % 3`` -- for ``ycylinder`` that is
  ``(z, x)``, not ``(x, z)``.  No wall radius or curvature enters anywhere.
* **Mesh walls, face contact**: ``FixWallGran::post_force_mesh``
  (``fix_wall_gran.cpp`` lines 943-952) passes the particle radius
  ``sidata.radi = radius[i]`` to ``TriMesh::resolveTriSphereContactBary``
  (``tri_mesh_I.h`` lines 65-114); inside the triangle (all barycentric
  coordinates positive, ``barySign == 7``) ``resolveFaceContactBary``
  (lines 244-251) projects the centre on the face plane and returns the
  centre-plane distance minus the radius, ``delta`` along the face normal,
  exactly as a primitive plane does.  The mesh's material is its ``type``
  (``fix_wall_gran.cpp`` line 888: ``atom_type_wall_ =
  FixMesh_list_[iMesh]->atomTypeWall()``).
* **The force is the same code for both**: ``FixWallGranBase::compute_force``
  (``fix_wall_gran_base.h`` lines 148-252) sets ``r = radi - deltan``,
  ``meff = mi = rmass[i]`` (the particle's mass, line 195), ``radsum = radi``
  (line 252), ``jtype = atom_type_wall`` (line 200), and the normal models
  take ``reff = radi`` for a wall (``normal_model_hooke.h`` line 236:
  ``sidata.is_wall ? radi : radi*radj/(radi+radj)``; ``normal_model_hertz.h``
  line 211 and ``normal_model_hertz_stiffness.h`` line 111 the same;
  ``hooke/stiffness`` uses no radius).
  So a sphere on a mesh face meets the same normal law, with its own radius
  and mass, as on a primitive plane of the same material (the e2e test
  ``tests/e2e/test_mesh_wall.py`` finds the rebound identical to 17 digits).
* **Not covered**: edge and corner contacts of a mesh (``barySign`` 1-6:
  ``resolveEdgeContactBary``, ``resolveCornerContactBary``, whose normal
  points from the edge or node to the centre), the ``contactDistanceMultiplier``
  band, moving meshes (``v_wall`` from ``move/mesh``), and a sphere whose
  centre reaches a face; one ``fix wall/gran`` of mesh style per deck is
  allowed (``fix_wall_gran.cpp`` line 634).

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

import numpy as np

from ..models import LAWS
from .datafile import DataFileError, read_data_file
from .deckexpr import ExpressionError, evaluate
from .stl import StlError, read_stl, triangle_normals

MAX_DECK_BYTES = 5_000_000  # a deck larger than this is refused unread
MAX_INCLUDE_DEPTH = 8
MAX_LINE_CHARS = 100_000  # a line growing past this while substituting is refused
MAX_SUBSTITUTIONS = 10_000  # per line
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
PARALLEL_TOLERANCE = 1e-12  # faces whose unit normals differ by less than this share one normal
# fix wall/gran primitive styles and their numbers of arguments (primitive_wall_definitions.h lines 75-93)
PRIMITIVE_WALL_ARGS = {"xplane": 1, "yplane": 1, "zplane": 1, "xcylinder": 3, "ycylinder": 3, "zcylinder": 3}
PRIMITIVE_AXIS = {"xplane": 0, "yplane": 1, "zplane": 2, "xcylinder": 0, "ycylinder": 1, "zcylinder": 2}
# fix wall/gran keywords that do not change the normal contact, and how many words follow them
# (fix_wall_gran.cpp lines 184-365)
WALL_KEYWORD_ARGS = {"track_energy": 0, "store_force": 1, "store_force_contact": 1, "store_force_contact_every": 1,
                     "store_force_contact_stress": 1, "allow_special_domain_periodic": 1, "shear": 2,
                     "temperature": 1}
# fix mesh/surface keywords not used by the contact analysis and their number of values (fix_mesh.cpp lines
# 131-270, fix_mesh_surface.cpp lines 118-215, mesh_module_stress*.cpp)
# wall/gran keywords that LIGGGHTS reads before handing the rest to the model's settings (fix_wall_gran.cpp
# lines 184-365): after an on/off setting such as absolute_damping they stop LIGGGHTS
WALL_ORDER_KEYWORDS = {"primitive", "mesh", "n_meshes", "meshes", "contact_area", *WALL_KEYWORD_ARGS}
MESH_KEYWORD_ARGS = {"verbose": 1, "region": 1, "heal": 1, "precision": 1, "min_feature_length": 1,
                     "element_exclusion_list": 2, "temperature": 1, "mass_temperature": 1, "surface_vel": 3,
                     "surface_ang_vel": 10, "curvature": 1, "curvature_tolerant": 1, "extrude_planar": 1,
                     "stress": 1, "reference_point": 3, "wear": 1, "com": 3, "ctrlPV": 1, "axis": 3,
                     "target_val": 1, "vel_max": 1, "kp": 1, "ki": 1, "kd": 1, "mode": 1, "ratio": 1}
ROTATE_AXIS_MIN = 1e-5  # fix_mesh.cpp line 658
ROTATE_PI = 3.14159265  # fix_mesh.cpp line 667: phi * 3.14159265 / 180
MAX_DATA_DENSITIES = 8  # a data-file type with more distinct densities is analysed at its extremes
MESH_STYLES_DEBIAN = ("mesh/surface", "mesh/surface/planar")  # what Debian's LIGGGHTS 3.8.0 has

# Property tables the contact analysis reads (fix property/global).
CONTACT_PROPERTIES = ("kn", "kt", "gamman", "gamman_abs", "gammat", "gammat_abs", "youngsModulus",
                      "poissonsRatio", "coefficientRestitution", "coefficientFriction", "characteristicVelocity")
# read and kept, used by cohesion models (cohesion sjkr: cohesionEnergyDensity) or rolling friction
MODEL_PROPERTIES = ("cohesionEnergyDensity", "coefficientRollingFriction", "coefficientRollingViscousDamping")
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
class MeshSurface:
    """A ``fix mesh/surface`` (or ``mesh/surface/planar``, ``/stress``, ...): a triangle mesh wall's geometry.

    Attributes
    ----------
    fix_id, style : str
        The fix id and style, as in the deck.
    line : int
        Its line (of ``file``).
    file : str
        The mesh file as written in the deck; ``path`` is where it was looked
        for (relative names against the deck's folder).
    atom_type : int or None
        The material ``type`` (the wall's atom type in the property tables);
        None if missing or invalid (an issue says so).
    transforms : list of (str, tuple)
        ``("move", (dx, dy, dz))``, ``("rotate", (ax, ay, az, angle_deg))``,
        ``("scale", (s,))`` in deck order (LIGGGHTS applies them in that order).
    format : str
        ``"ascii"`` or ``"binary"``; ``""`` if the file could not be read.
    triangles : numpy.ndarray or None, shape (n, 3, 3)
        Vertices after the transforms; None if the file could not be read.
    error : str
        Why the file could not be read (``""`` if it was).
    """

    fix_id: str
    style: str
    line: int
    file: str
    path: str = ""
    atom_type: int | None = None
    transforms: list = field(default_factory=list)
    format: str = ""
    triangles: object = field(default=None, repr=False)
    error: str = ""

    @property
    def n_triangles(self):
        return 0 if self.triangles is None else int(self.triangles.shape[0])

    def face_normals(self):
        """Unit normals ``(n, 3)`` of the (transformed) faces; empty if the file was not read."""
        return np.zeros((0, 3)) if self.triangles is None else triangle_normals(self.triangles)

    def common_normal(self):
        """The unit normal all faces share (up to sign, the first face's sign), or None."""
        normals = self.face_normals()
        if not len(normals) or not np.isfinite(normals).all():
            return None
        ref = normals[0]
        same = np.minimum(np.abs(normals - ref).max(axis=1), np.abs(normals + ref).max(axis=1))
        return tuple(float(c) for c in ref) if (same < PARALLEL_TOLERANCE).all() else None


@dataclass
class ContactModel:
    """A granular contact law: ``pair_style gran`` or one wall of a ``fix wall/gran``.

    A ``fix wall/gran`` with ``mesh n_meshes N meshes id1 ... idN`` gives one
    ``ContactModel`` per mesh (``mesh_id``, ``mesh``, ``wall_type`` = the mesh's
    ``type``); a primitive gives one.

    Attributes added for mesh and curved walls (all optional, defaults keep the
    old meaning):

    fix_id : str
        Id of the ``fix wall/gran`` (``""`` for ``pair_style gran``).
    primitive_args : tuple of float
        The primitive's arguments as LIGGGHTS reads them: ``(offset,)`` for a
        plane, ``(R, c1, c2)`` for a cylinder (see :attr:`cylinder_centre`).
    mesh_id : str
        For a mesh wall: the ``fix mesh/surface`` id of this entry.
    mesh : MeshSurface or None
        For a mesh wall: its geometry and material.
    cohesion : str
        The ``cohesion`` model (``"sjkr"``, ...; ``""`` if none or ``off``).
    """

    source: str  # "pair_style gran" or "fix <id> wall/gran" (a mesh wall: "fix <id> wall/gran mesh <mesh id>")
    line: int
    model: str
    tangential: str = ""
    settings: dict = field(default_factory=dict)  # on/off settings, as booleans
    wall_type: int | None = None
    wall_style: str = ""  # xplane, yplane, zplane, xcylinder, ycylinder, zcylinder, or "mesh"
    group: str = "all"
    fix_id: str = ""
    primitive_args: tuple = ()
    mesh_id: str = ""
    mesh: MeshSurface | None = None
    cohesion: str = ""

    @property
    def absolute_damping(self):
        return bool(self.settings.get("absolute_damping", False))

    @property
    def limit_force(self):
        return bool(self.settings.get("limitForce", False))

    @property
    def axis(self):
        """0, 1, 2: a plane's normal axis or a cylinder's axis; None for a mesh."""
        return PRIMITIVE_AXIS.get(self.wall_style)

    @property
    def is_cylinder(self):
        return self.wall_style.endswith("cylinder")

    @property
    def cylinder_radius_m(self):
        """A cylinder's radius (``param[0]``), else None."""
        return self.primitive_args[0] if self.is_cylinder and self.primitive_args else None

    @property
    def cylinder_centre(self):
        """A cylinder's axis point ``(x, y, z)`` with NaN along its axis (c1 on ``(dim+1)%3``, c2 on ``(dim+2)%3``)."""
        if not (self.is_cylinder and len(self.primitive_args) == 3):
            return None
        dim = self.axis
        out = [math.nan] * 3
        out[(dim + 1) % 3], out[(dim + 2) % 3] = self.primitive_args[1], self.primitive_args[2]
        return tuple(out)

    @property
    def normal(self):
        """Unit normal of a plane or of a mesh whose faces are all parallel; None otherwise (cylinders)."""
        if self.wall_style in ("xplane", "yplane", "zplane"):
            n = [0.0, 0.0, 0.0]
            n[self.axis] = 1.0
            return tuple(n)
        if self.mesh is not None:
            return self.mesh.common_normal()
        return None

    def gravity_normal_m_per_s2(self, g, vector):
        """Gravity's component towards the wall where a falling sphere meets it (m/s^2), or None if unknown.

        Plane, or mesh with one normal ``n``: ``g |v . n| / |v|``.  Cylinder:
        the component perpendicular to the axis (the sphere meets the wall
        head-on where the radial normal is along it).  Mesh with faces of
        several orientations: the largest over its faces.  None for a mesh
        that could not be read, or no gravity.
        """
        if not g or vector is None:
            return None
        v = np.asarray(vector, dtype=float)
        norm = float(np.linalg.norm(v))
        if not (norm > 0 and math.isfinite(norm)):
            return None
        if self.wall_style in ("xplane", "yplane", "zplane"):
            return float(g * abs(v[self.axis]) / norm)  # the expression check.py always used
        if self.is_cylinder:
            return float(g * math.sqrt(max(0.0, 1.0 - (v[self.axis] / norm) ** 2)))
        n = self.normal
        if n is not None:
            return float(g * abs(float(np.dot(v, n))) / norm)
        if self.mesh is not None and self.mesh.n_triangles:
            normals = self.mesh.face_normals()
            normals = normals[np.isfinite(normals).all(axis=1)]
            return float(g * np.abs(normals @ v).max() / norm) if len(normals) else None
        return None


@dataclass
class Species:
    """Particles of one atom type with one radius (or a range) and one density."""

    label: str
    atom_type: int
    radius_min_m: float
    radius_max_m: float
    density_kg_per_m3: float
    line: int
    source: str = ""  # "particletemplate/sphere", "create_atoms" or "read_data" (added field)
    count: int | None = None  # read_data: number of atoms of this species (added field)


@dataclass
class TimestepCheck:
    """A ``fix check/timestep/gran ID group N fraction_rayleigh fraction_hertz [warn ..] [error ..] [vmax v]``."""

    fix_id: str
    line: int
    every: int
    fraction_rayleigh_limit: float
    fraction_hertz_limit: float
    vmax_m_per_s: float = 0.0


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
    walls: list = field(default_factory=list)  # ContactModel per primitive and per mesh of each fix wall/gran
    species: list = field(default_factory=list)
    issues: list = field(default_factory=list)
    # added fields (mesh walls, data files, time-step checks)
    atom_style: str | None = None
    meshes: dict = field(default_factory=dict)  # fix id -> MeshSurface
    data_files: list = field(default_factory=list)  # DataFile of each read_data that could be read
    timestep_checks: list = field(default_factory=list)  # TimestepCheck of each fix check/timestep/gran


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
        self.wall_fixes_of_mesh_style = []  # fix ids of mesh wall/gran fixes
        self.data_species = []  # Species from read_data files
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
    def number(self, number, word, what, sane=None):
        """A finite float from a deck word, or None with an issue naming ``what``, the line and the value.

        Refused: text that is not a number, NaN and inf, ``|x| > MAX_ABS_VALUE``,
        and, with ``sane`` (a key of ``SANE_RANGES``), a non-zero value whose
        magnitude is outside that range (zero and negative values are left to the caller).
        """
        try:
            value = float(word)
        except (TypeError, ValueError):
            self.issue(number, "warning", f"{what} = {word!r}: not a number; not interpreted")
            return None
        if not math.isfinite(value):
            self.issue(number, "warning", f"{what} = {word!r}: not a finite number; not interpreted")
            return None
        if abs(value) > MAX_ABS_VALUE:
            self.issue(number, "warning", f"{what} = {word!r}: absurd (|x| > {MAX_ABS_VALUE:g}); not interpreted")
            return None
        if sane is not None and value != 0.0:  # zero and the sign are judged by the caller
            lo, hi = SANE_RANGES[sane]
            if not lo <= abs(value) <= hi:
                self.issue(number, "warning", f"{what} = {word!r}: outside the sane range [{lo:g}, {hi:g}] "
                                              f"(SI) for a {sane}; not interpreted")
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
        dt = self.number(number, args[0], "timestep", sane="timestep")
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

    def cmd_atom_style(self, number, args, directory):
        if args:
            self.model.atom_style = args[0]

    def cmd_read_data(self, number, args, directory):
        """``read_data FILE [keywords]``: the sizes, densities and types of its atoms become species.

        One :class:`Species` per atom type (``source = "read_data"``, ``count`` atoms,
        the radius range of that type), or per (type, density) if a type has
        several densities (at most ``MAX_DATA_DENSITIES`` per type: then its
        lightest and heaviest).
        """
        if not args:
            self.issue(number, "warning", "read_data: needs a file name; not interpreted")
            return
        target = Path(args[0])
        target = target if target.is_absolute() else Path(directory) / target
        if len(args) > 1:
            self.issue(number, "info", f"read_data {args[0]}: keywords {' '.join(args[1:])[:60]!r} are not "
                                       "interpreted (the atoms are read as in the file)")
        style = self.model.atom_style or "atomic"
        try:
            data = read_data_file(target, atom_style=style)
        except DataFileError as err:
            self.issue(number, "warning", f"read_data {args[0]}: {err}; its particles are not analysed")
            return
        self.model.data_files.append(data)
        if self.model.n_atom_types is None:
            self.model.n_atom_types = data.n_atom_types
        label = f"read_data {Path(args[0]).name}"
        for t in np.unique(data.types):
            sel = data.types == t
            radii = 0.5 * data.diameters_m[sel]
            densities = np.unique(data.densities_kg_per_m3[sel])
            if len(densities) > MAX_DATA_DENSITIES:
                self.issue(number, "info", f"{label}: type {t} has {len(densities)} densities; analysed at the "
                                           "lightest and the heaviest")
                densities = densities[[0, -1]]
            for rho in densities:
                of_rho = radii[data.densities_kg_per_m3[sel] == rho] if len(densities) > 1 else radii
                self.data_species.append(Species(
                    label=label if len(densities) == 1 else f"{label} rho {rho:g}", atom_type=int(t),
                    radius_min_m=float(of_rho.min()) if of_rho.size else float(radii.min()),
                    radius_max_m=float(of_rho.max()) if of_rho.size else float(radii.max()),
                    density_kg_per_m3=float(rho), line=number, source="read_data",
                    count=int(of_rho.size) if of_rho.size else int(sel.sum())))
        if not data.n_atoms:
            self.issue(number, "warning", f"{label}: the file has no atoms")

    def cmd_read_restart(self, number, args, directory):
        self.issue(number, "unsupported", "read_restart: particles from a restart file are not read; their sizes "
                                          "are unknown here")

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
            self.wall_gran(number, fix_id, group, rest)
        elif style == "gravity":
            self.gravity(number, fix_id, rest)
        elif style.startswith("mesh/surface"):
            self.mesh_surface(number, fix_id, style, rest, directory)
        elif style == "check/timestep/gran":
            self.check_timestep(number, fix_id, rest)
        elif style in NEUTRAL_FIXES:
            return
        else:
            self.issue(number, "unsupported", f"fix {fix_id} {style}: fix style not interpreted")

    def wall_gran(self, number, fix_id, group, args):
        """One :class:`ContactModel` per primitive, or per mesh of ``meshes id ...``, into ``DeckModel.walls``."""
        source = f"fix {fix_id} wall/gran"
        model = self.contact_model(number, source, args, wall=True)
        if model is None:
            return
        model.group, model.fix_id = group, fix_id
        if group != "all":
            self.issue(number, "info", f"{source} acts on group {group!r}; groups are not tracked: every particle "
                                       "type is analysed against it")
        if model.wall_style != "mesh":
            self.model.walls.append(model)
            return
        if self.wall_fixes_of_mesh_style:
            self.issue(number, "warning", f"{source}: a second wall/gran of mesh style (the first is fix "
                                          f"{self.wall_fixes_of_mesh_style[0]}); LIGGGHTS 3.8 stops: 'More than one "
                                          "wall of type 'mesh' is not supported' (fix_wall_gran.cpp line 634)")
        self.wall_fixes_of_mesh_style.append(fix_id)
        for mesh_id in model.mesh_id.split():
            mesh = self.model.meshes.get(mesh_id)
            if mesh is None:
                self.issue(number, "warning", f"{source}: mesh {mesh_id!r} is not a fix mesh/surface defined above "
                                              "(LIGGGHTS: 'could not find fix mesh id you provided'); not analysed")
                continue
            if mesh.atom_type is None:
                self.issue(number, "warning", f"{source}: mesh {mesh_id} (line {mesh.line}) has no valid 'type'; "
                                              "its contact is not analysed")
                continue
            if mesh.error:
                self.issue(number, "info", f"{source}: mesh {mesh_id} (line {mesh.line}): its file could not be "
                                           f"read, so its geometry is unknown; its face contact (material type "
                                           f"{mesh.atom_type}) is analysed")
            entry = ContactModel(source=f"{source} mesh {mesh_id}", line=number, model=model.model,
                                 tangential=model.tangential, settings=dict(model.settings),
                                 wall_type=mesh.atom_type, wall_style="mesh", group=group, fix_id=fix_id,
                                 mesh_id=mesh_id, mesh=mesh, cohesion=model.cohesion)
            self.model.walls.append(entry)

    def mesh_surface(self, number, fix_id, style, args, directory):
        """``fix ID group mesh/surface file F [type T] [...] [move ...] [rotate ...] [scale s] [...]``."""
        where = f"fix {fix_id} {style}"
        if style not in MESH_STYLES_DEBIAN:
            self.issue(number, "info", f"{where}: style {style} is not in Debian's LIGGGHTS 3.8.0 (it has "
                                       f"{', '.join(MESH_STYLES_DEBIAN)}); read as mesh/surface")
        if len(args) < 2 or args[0] not in ("file", "fix", "generate"):
            self.issue(number, "warning", f"{where}: expects 'file NAME' (LIGGGHTS: expecting keyword 'file', "
                                          "'generate' or 'fix'); not interpreted")
            return
        if args[0] != "file":
            self.issue(number, "unsupported", f"{where}: meshes from '{args[0]}' are not read (only 'file')")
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
                        self.issue(number, "warning", f"{where}: rotate axis of magnitude < {ROTATE_AXIS_MIN:g} "
                                                      "(LIGGGHTS: 'illegal magnitude of rotation axis'); ignored")
                    else:
                        mesh.transforms.append(("rotate", tuple(vals)))
                k += 7
            elif key == "scale" and k + 1 < len(args):
                factor = self.number(number, args[k + 1], f"{where} scale", sane="property")
                if factor is not None:
                    if factor == 0.0:
                        self.issue(number, "warning", f"{where}: scale 0 collapses the mesh; ignored")
                    else:
                        mesh.transforms.append(("scale", (factor,)))
                k += 2
            elif key in MESH_KEYWORD_ARGS:
                n = MESH_KEYWORD_ARGS[key]
                if k + n >= len(args):
                    self.issue(number, "warning", f"{where}: keyword {key!r} needs {n} value(s)")
                    break
                self.issue(number, "info", f"{where}: {key} {' '.join(args[k + 1:k + 1 + n])} is not used by the "
                                           "normal-contact analysis")
                k += 1 + n
            else:
                self.issue(number, "info", f"{where}: keyword {key!r} not interpreted")
                k += 1
        if mesh.atom_type is None and "type" not in args[2:]:
            self.issue(number, "warning", f"{where}: no 'type T' (the mesh's material); its contact cannot be "
                                          "analysed")
        target = Path(mesh.file)
        target = target if target.is_absolute() else Path(directory) / target
        mesh.path = str(target)
        try:
            stl = read_stl(target)
        except StlError as err:
            mesh.error = str(err)
            self.issue(number, "warning", f"{where}: mesh file {mesh.file!r}: {err}; LIGGGHTS would stop here. "
                                          "The rest of the deck is still read")
        else:
            mesh.format, mesh.triangles = stl.format, _transformed(stl.triangles, mesh.transforms)
            if not np.isfinite(mesh.triangles).all():
                mesh.error = "the transforms give non-finite coordinates"
                mesh.triangles = None
                self.issue(number, "warning", f"{where}: move/rotate/scale give non-finite coordinates; geometry "
                                              "not used")
            elif not np.isfinite(triangle_normals(mesh.triangles)).all():
                self.issue(number, "info", f"{where}: {mesh.file} has facets without area (LIGGGHTS may refuse them)")
        if fix_id in self.model.meshes:
            self.issue(number, "info", f"{where}: fix id {fix_id} defined again (line "
                                       f"{self.model.meshes[fix_id].line}); the last one is used")
        self.model.meshes[fix_id] = mesh

    def check_timestep(self, number, fix_id, args):
        """``fix ID group check/timestep/gran [check_every_time] N f_rayleigh f_hertz [warn ..] [vmax v]``."""
        where = f"fix {fix_id} check/timestep/gran"
        k = 1 if args[:1] == ["check_every_time"] else 0
        if len(args) < k + 3:
            self.issue(number, "warning", f"{where}: needs N, the Rayleigh and the Hertz fraction; not interpreted")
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
                self.issue(number, "info", f"{where}: keyword {args[j]!r} not interpreted")
                j += 1
        if None in (every, fr, fh, vmax):
            return
        self.model.timestep_checks.append(TimestepCheck(fix_id=fix_id, line=number, every=every,
                                                        fraction_rayleigh_limit=fr, fraction_hertz_limit=fh,
                                                        vmax_m_per_s=abs(vmax)))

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
            values = [self.number(number, w, f"property/global {name} value {k + 1}", sane="property")
                      for k, w in enumerate(rest[1:])]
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
            values = [self.number(number, w, f"property/global {name} value {k + 1}", sane="property")
                      for k, w in enumerate(rest)]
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
        if name in PROPERTY_RANGES:
            lo, hi = PROPERTY_RANGES[name]
            bad = [v for v in prop.values if not lo <= v <= hi]
            if bad:
                self.issue(number, "warning", f"property/global {name} = {bad[0]!r}: outside the sane range "
                                              f"[{lo:g}, {hi:g}] (SI); not interpreted")
                return
        if name in self.model.properties:
            self.issue(number, "info", f"property/global {name} defined again (first on line "
                                       f"{self.model.properties[name].line}); LIGGGHTS refuses a second fix of "
                                       "the same name; the last one is analysed")
        if name in MODEL_PROPERTIES:
            self.issue(number, "info", f"property/global {name}: read (cohesion / rolling-friction models); not "
                                       "used by the normal-contact analysis")
        elif name not in CONTACT_PROPERTIES:
            self.issue(number, "info", f"property/global {name}: not used by the normal-contact analysis")
        self.model.properties[name] = prop

    def contact_model(self, number, source, args, wall=False):
        """Parse ``model M tangential T [cohesion C] [rolling_friction R] [surface S] ... key on|off``."""
        words = list(args)
        found = ContactModel(source=source, line=number, model="")
        k, n_meshes, first_setting, order_warned = 0, None, None, False
        while k < len(words):
            key = words[k]
            if wall and first_setting and not order_warned and key in WALL_ORDER_KEYWORDS:
                self.issue(number, "warning", f"{source}: {key!r} comes after the model setting {first_setting!r}; "
                                              "LIGGGHTS 3.8 stops ('Unknown argument or wrong keyword order', "
                                              "fix_wall_gran_base.h line 131): wall keywords go before the model's "
                                              "on/off settings")
                order_warned = True
            if key in ("model", "tangential", "cohesion", "rolling_friction", "surface") and k + 1 < len(words):
                value = words[k + 1]
                if key == "model":
                    found.model = value
                elif key == "tangential":
                    found.tangential = value
                elif key == "cohesion" and value != "off":
                    found.cohesion = value
                    self.issue(number, "unsupported", f"{source}: cohesion {value} changes the normal force; "
                                                      "its effect on e is not included")
                elif key == "rolling_friction" and value != "off":
                    self.issue(number, "unsupported", f"{source}: rolling_friction {value} is not interpreted (its "
                                                      "torque changes the rebound spin, not e)")
                elif key == "surface" and value != "default":
                    self.issue(number, "unsupported", f"{source}: surface {value} is not interpreted")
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
                    self.issue(number, "warning", f"{source}: 'meshes' needs 'mesh' and 'n_meshes N' before it "
                                                  "(LIGGGHTS stops); not interpreted")
                    return None
                ids = words[k + 1:k + 1 + n_meshes]
                if len(ids) < n_meshes:
                    self.issue(number, "warning", f"{source}: n_meshes {n_meshes} but {len(ids)} mesh ids follow "
                                                  "'meshes'; not interpreted")
                    return None
                found.mesh_id = " ".join(ids)  # all ids of the fix; wall_gran() makes one entry per id
                k += 1 + n_meshes
            elif wall and key in WALL_KEYWORD_ARGS and k + WALL_KEYWORD_ARGS[key] < len(words):
                n = WALL_KEYWORD_ARGS[key]
                if key != "track_energy":
                    self.issue(number, "info", f"{source}: {key} {' '.join(words[k + 1:k + 1 + n])} is not used by "
                                               "the normal-contact analysis")
                k += 1 + n
            elif wall and key == "contact_area" and k + 1 < len(words):
                k += 3 if words[k + 1] == "constant" and k + 2 < len(words) else 2
                self.issue(number, "info", f"{source}: contact_area is not used by the normal-contact analysis")
            elif k + 1 < len(words) and words[k + 1] in ("on", "off", "yes", "no"):
                found.settings[key] = words[k + 1] in ("on", "yes")
                first_setting = first_setting or key
                k += 2
            else:
                self.issue(number, "info", f"{source}: keyword {key!r} not interpreted")
                k += 1
        if not found.model:
            self.issue(number, "warning", f"{source}: no 'model' given; not interpreted")
            return None
        law = LAWS.get(found.model)  # the laws of the registry: what the analysis can interpret
        if law is None:
            self.issue(number, "unsupported", f"{source}: model {found.model} is not interpreted (only "
                                              f"{', '.join(LAWS)})")
            return None
        refused = [k for k in law.settings_refused if found.settings.get(k)]
        if refused:
            self.issue(number, "unsupported", f"{source}: model {law.name} with {refused[0]} on is not interpreted")
            return None
        others = {k for other in LAWS.values() for k in other.settings_used} - set(law.settings_used)
        for key in sorted(others & set(found.settings)):
            self.issue(number, "info", f"{source}: {key} is not used by model {law.name} in the normal-contact "
                                       "analysis")
        if wall and found.wall_style == "mesh":
            if not found.mesh_id:
                self.issue(number, "warning", f"{source}: mesh wall without 'n_meshes N meshes id ...' (LIGGGHTS "
                                              "stops); not interpreted")
                return None
            return found
        if wall and found.wall_type is None:
            self.issue(number, "warning", f"{source}: no 'primitive type T ...' and no 'mesh'; not interpreted")
            return None
        return found

    def primitive(self, number, source, words, k, found):
        """Parse ``primitive type T style args...`` at ``words[k]``; the next index, or None (with an issue).

        The number of arguments of each style is LIGGGHTS' (``PRIMITIVE_WALL_ARGS``,
        ``primitive_wall_definitions.h`` lines 85-93); all are numbers (``force->numeric``).
        """
        if found.wall_style == "mesh":
            self.issue(number, "warning", f"{source}: 'mesh' and 'primitive' are incompatible (LIGGGHTS stops)")
            return None
        if k + 3 >= len(words) or words[k + 1] != "type":
            self.issue(number, "warning", f"{source}: expects 'primitive type T style args'; not interpreted")
            return None
        found.wall_type = self.integer(number, words[k + 2], f"{source} primitive type")
        style = words[k + 3]
        if style not in PRIMITIVE_WALL_ARGS:
            self.issue(number, "unsupported", f"{source}: primitive wall {style!r} is not a LIGGGHTS 3.8 primitive "
                                              f"({', '.join(PRIMITIVE_WALL_ARGS)}; LIGGGHTS stops: 'unknown "
                                              "primitive wall style')")
            return None
        n = PRIMITIVE_WALL_ARGS[style]
        given = words[k + 4:k + 4 + n]
        if len(given) < n:
            self.issue(number, "warning", f"{source}: primitive {style} needs {n} argument(s), got {len(given)} "
                                          "(LIGGGHTS: 'not enough arguments for primitive wall')")
            return None
        names = ("offset",) if n == 1 else ("radius", "centre c1", "centre c2")
        values = [self.number(number, w, f"{source} {style} {name}", sane="property") for w, name in zip(given, names)]
        if None in values or found.wall_type is None:
            return None
        if n == 3 and not values[0] > 0:
            self.issue(number, "warning", f"{source}: {style} radius {given[0]} must be > 0; not interpreted")
            return None
        found.wall_style, found.primitive_args = style, tuple(values)
        return k + 4 + n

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
                density = self.number(number, args[k + 2], f"fix {fix_id} density", sane="density")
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
                lo_exp, hi_exp = a - GAUSSIAN_SIGMAS * b, a + GAUSSIAN_SIGMAS * b
                rng = (math.exp(min(lo_exp, 700.0)), math.exp(min(hi_exp, 700.0)))  # exp(700) is finite
                self.issue(number, "info", f"fix {fix_id}: lognormal radius analysed over exp(mu +- "
                                           f"{GAUSSIAN_SIGMAS:g} sigma)")
            if not (rng[0] > 0 and rng[1] >= rng[0]):
                self.issue(number, "warning", f"fix {fix_id}: radius range {rng} is not a range of positive radii")
                return None, k + 5
            lo, hi = SANE_RANGES["radius"]
            if not (lo <= rng[0] and rng[1] <= hi):
                self.issue(number, "warning", f"fix {fix_id}: radius range ({rng[0]:g}, {rng[1]:g}) m is outside the "
                                              f"sane range [{lo:g}, {hi:g}] m; not analysed")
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
            g = self.number(number, args[0], f"fix {fix_id} gravity magnitude", sane="gravity")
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
                x = self.number(number, value, f"set {key}", sane=key)
                if x is not None:
                    for t in types:
                        self.type_sizes.setdefault(t, {"line": number})[key] = x
            else:
                self.issue(number, "info", f"set {key}: not used by the contact analysis")

    def finish(self):
        m = self.model
        m.species = list(self.templates.values()) + list(self.data_species)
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
                                     radius_max_m=0.5 * d, density_kg_per_m3=rho, line=sizes["line"],
                                     source="create_atoms"))
        if m.units is None:
            self.issue(0, "warning", "no 'units' command: LIGGGHTS defaults to lj, the numbers are read as SI")
        if m.timestep_s is None:
            self.issue(0, "warning", "no 'timestep' command: steps per contact cannot be judged")
        if not m.species:
            self.issue(0, "warning", "no particles found (particletemplate/sphere, create_atoms + set, or "
                                     "read_data)")
        if m.pair is None and not m.walls:
            self.issue(0, "warning", "no granular contact found (pair_style gran / fix wall/gran)")
        return m


def _transformed(triangles, transforms):
    """``triangles`` after ``move``/``rotate``/``scale`` in deck order, as ``FixMesh`` applies them.

    ``move``: add ``(dx, dy, dz)``; ``rotate``: about the axis through the origin by
    ``angle * 3.14159265 / 180`` (fix_mesh.cpp line 667; Rodrigues' formula here,
    LIGGGHTS uses quaternions: equal to round-off); ``scale``: multiply every coordinate.
    """
    tri = np.array(triangles, dtype=float)
    for kind, values in transforms:
        if kind == "move":
            tri = tri + np.asarray(values, dtype=float)
        elif kind == "scale":
            tri = tri * values[0]
        elif kind == "rotate":
            axis = np.asarray(values[:3], dtype=float)
            axis = axis / np.linalg.norm(axis)
            phi = values[3] * ROTATE_PI / 180.0
            c, s_ = math.cos(phi), math.sin(phi)
            kx = np.array([[0.0, -axis[2], axis[1]], [axis[2], 0.0, -axis[0]], [-axis[1], axis[0], 0.0]])
            rot = np.eye(3) + s_ * kx + (1.0 - c) * (kx @ kx)
            tri = tri @ rot.T
    return tri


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
