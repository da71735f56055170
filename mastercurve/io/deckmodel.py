"""The data model of a LIGGGHTS deck as :func:`mastercurve.io.deckread.read_deck` returns it.

A :class:`DeckModel` holds what the reader found: units, time step, gravity,
the ``fix property/global`` tables (:class:`Property`), the granular contacts
(:class:`ContactModel`: ``pair_style gran`` and one per wall of each ``fix
wall/gran``), the mesh walls' geometry (:class:`MeshSurface`), the particles
(:class:`Species`), the ``fix check/timestep/gran`` limits
(:class:`TimestepCheck`) and every :class:`Issue` met on the way.  The wall
geometry itself is computed by :mod:`mastercurve.physics.wall_geometry`.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from enum import StrEnum

import numpy as np

from ..physics import wall_geometry
from .stl import triangle_normals


class IssueKind(StrEnum):
    """What an :class:`Issue` is; the value is the word the report prints (upper-cased)."""

    WARNING = "warning"  # wrong, absurd or missing in the deck, or LIGGGHTS would stop there
    UNSUPPORTED = "unsupported"  # LIGGGHTS may accept it, but the reader does not interpret it
    INFO = "info"  # read and not used by the analysis, or used in a way the message states


@dataclass
class Issue:
    """Something the report must show, at ``line`` of ``file`` (0: the deck as a whole)."""

    line: int
    kind: IssueKind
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
        return wall_geometry.common_normal(self.face_normals())


@dataclass
class ContactModel:
    """A granular contact law: ``pair_style gran`` or one wall of a ``fix wall/gran``.

    A ``fix wall/gran`` with ``mesh n_meshes N meshes id1 ... idN`` gives one
    ``ContactModel`` per mesh (``mesh_id``, ``mesh``, ``wall_type`` = the mesh's
    ``type``); a primitive gives one.

    Attributes
    ----------
    fix_id : str
        Id of the ``fix wall/gran`` (``""`` for ``pair_style gran``).
    primitive_args : tuple of float
        The primitive's arguments as LIGGGHTS reads them: ``(offset,)`` for a
        plane, ``(R, c1, c2)`` for a cylinder (see :attr:`cylinder_centre`).
    mesh_id : str
        For a mesh wall: the ``fix mesh/surface`` id of this entry.
    mesh : MeshSurface or None
        For a mesh wall: its geometry and material.
    cohesion, rolling_friction : str
        The ``cohesion`` and ``rolling_friction`` models (``"sjkr"``, ``"epsd2"``, ...; ``""`` if none or
        ``off``).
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
    rolling_friction: str = ""

    @property
    def absolute_damping(self):
        return bool(self.settings.get("absolute_damping", False))

    @property
    def limit_force(self):
        return bool(self.settings.get("limitForce", False))

    @property
    def axis(self):
        """0, 1, 2: a plane's normal axis or a cylinder's axis; None for a mesh."""
        return wall_geometry.PRIMITIVE_AXIS.get(self.wall_style)

    @property
    def is_cylinder(self):
        return wall_geometry.is_cylinder(self.wall_style)

    @property
    def cylinder_radius_m(self):
        """A cylinder's radius (``param[0]``), else None."""
        return self.primitive_args[0] if self.is_cylinder and self.primitive_args else None

    @property
    def cylinder_centre(self):
        """A cylinder's axis point ``(x, y, z)`` with NaN along its axis (c1 on ``(dim+1)%3``, c2 on ``(dim+2)%3``)."""
        if not (self.is_cylinder and len(self.primitive_args) == 3):
            return None
        return wall_geometry.cylinder_centre(self.axis, self.primitive_args[1], self.primitive_args[2])

    @property
    def normal(self):
        """Unit normal of a plane or of a mesh whose faces are all parallel; None otherwise (cylinders)."""
        if self.wall_style in wall_geometry.PLANE_STYLES:
            return wall_geometry.plane_normal(self.axis)
        if self.mesh is not None:
            return self.mesh.common_normal()
        return None

    def gravity_normal_m_per_s2(self, g, vector):
        """Gravity's component towards this wall (m/s^2), or None.

        ``g`` and ``vector`` as in ``fix gravity``; the rules per wall style are
        those of :func:`mastercurve.physics.wall_geometry.gravity_normal_m_per_s2`.
        """
        face_normals = None if self.mesh is None else self.mesh.face_normals()
        return wall_geometry.gravity_normal_m_per_s2(g, vector, self.wall_style, self.normal, face_normals)


@dataclass
class Species:
    """Particles of one atom type with one radius (or a range) and one density."""

    label: str
    atom_type: int
    radius_min_m: float
    radius_max_m: float
    density_kg_per_m3: float
    line: int
    source: str = ""  # "particletemplate/sphere", "create_atoms", "read_data", "read_restart", "set atom", "pour"
    count: int | None = None  # read_data, read_restart, set atom: number of atoms of this species
    speed_max_m_per_s: float | None = None  # set atom ... vx vy vz: the largest speed of its atoms


@dataclass
class ParticleMotion:
    """A velocity the deck gives particles: atoms (``set atom``/``set group`` ``vx vy vz``, ``velocity G set``)
    or inserted ones (``fix insert/* ... vel constant``, ``fix pour ... vel``).

    ``position_m`` and ``radius_m`` are known for atoms of ``create_atoms T
    single x y z units box`` only (None otherwise: then only the speed is known).
    """

    label: str  # "atom 2", "fix ins"
    line: int  # the line that gave the velocity
    source: str  # "set atom", "velocity", "insert/pack", "pour"
    velocity_m_per_s: tuple  # (vx, vy, vz)
    position_m: tuple | None = None
    radius_m: float | None = None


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
    issues: list = field(default_factory=list)  # Issue of everything not understood or refused, as met
    atom_style: str | None = None
    meshes: dict = field(default_factory=dict)  # fix id -> MeshSurface
    data_files: list = field(default_factory=list)  # DataFile of each read_data that could be read
    timestep_checks: list = field(default_factory=list)  # TimestepCheck of each fix check/timestep/gran
    motions: list = field(default_factory=list)  # ParticleMotion of each velocity the deck gives particles
    neighbor_skin_m: float | None = None  # 'neighbor <skin> <style>' (the last one)
    contact_distance_factor: float | None = None  # 'neigh_modify ... contact_distance_factor <f>' (neighbor.cpp:1917)


