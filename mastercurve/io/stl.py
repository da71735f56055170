"""Read and write STL triangle meshes (ASCII and binary), as LIGGGHTS' ``fix mesh/surface`` reads them.

LIGGGHTS 3.8 (``src/input_mesh_tri.cpp``) decides the format the way
:func:`read_stl` does:

* the file name must end in ``stl`` or ``STL`` (or ``vtk``, not read here)
  and be at least 5 characters long (``InputMeshTri::meshtrifile``, lines 95-103);
* if the first non-empty line does not start with the word ``solid`` the file
  is read as binary (``meshtrifile_stl``, lines 389-399): an 80-byte header, a
  little-endian ``uint32`` facet count, then per facet 12 ``float32`` (normal,
  three vertices) and a ``uint16`` attribute (``meshtrifile_stl_binary``,
  lines 520-585); the stored normal is ignored and recomputed;
* otherwise it is ASCII: ``solid`` / ``facet normal`` / ``outer loop`` / three
  ``vertex x y z`` / ``endloop`` / ``endfacet`` / ``endsolid``; a facet with
  other than three vertices is refused (lines 402-516).

A binary file whose 80-byte header happens to begin with ``solid`` is
therefore read by LIGGGHTS as ASCII and refused: :func:`read_stl` says so.

Every problem raises :class:`StlError` naming the file and, for ASCII, the
line.  Coordinates are returned as float64 (binary files hold float32, which
LIGGGHTS widens to double the same way).
"""

from __future__ import annotations

import math
import struct
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

MAX_STL_BYTES = 200_000_000  # a mesh file larger than this is not read
BINARY_HEADER_BYTES = 80
BINARY_FACET_BYTES = 50  # 12 float32 + uint16
MAX_ABS_COORDINATE = 1e30  # a vertex beyond this is refused as absurd


class StlError(ValueError):
    """An STL file that cannot be read as LIGGGHTS would read it; the message names the file (and line)."""


@dataclass
class StlMesh:
    """Triangles of one STL file.

    Attributes
    ----------
    path : str
        The file read.
    format : str
        ``"ascii"`` or ``"binary"``.
    triangles : numpy.ndarray, shape (n, 3, 3)
        Vertex coordinates (m in an SI deck), ``triangles[k, i]`` is vertex ``i`` of facet ``k``.
    name : str
        The ASCII solid's name (or the binary header, stripped).
    """

    path: str
    format: str
    triangles: np.ndarray = field(repr=False)
    name: str = ""

    @property
    def n_triangles(self):
        return int(self.triangles.shape[0])

    def normals(self):
        """Unit normals ``(n, 3)`` by the right-hand rule ``(v1 - v0) x (v2 - v0)``; NaN rows for degenerate facets."""
        return triangle_normals(self.triangles)


def triangle_normals(triangles):
    """Unit normals ``(n, 3)`` of ``triangles`` ``(n, 3, 3)``; rows of NaN where a facet has no area."""
    tri = np.asarray(triangles, dtype=float)
    cross = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    norm = np.linalg.norm(cross, axis=1)
    out = np.full_like(cross, np.nan)
    good = norm > 0
    out[good] = cross[good] / norm[good, None]
    return out


def read_stl(path):
    """Read the STL file at ``path`` into an :class:`StlMesh` (format detected as LIGGGHTS does).

    Raises
    ------
    StlError
        Missing or unreadable file, a name LIGGGHTS refuses, a truncated or
        corrupt file, no facets, or a non-finite or absurd coordinate.
    """
    path = Path(path)
    shown = str(path)
    if len(path.name) < 5 or path.name[-3:] not in ("stl", "STL"):
        raise StlError(f"{shown}: LIGGGHTS reads a mesh file as STL only if its name ends in 'stl' or 'STL' "
                       "(and has at least 5 characters)")
    try:
        size = path.stat().st_size
        if not path.is_file():
            raise StlError(f"{shown}: not a file")
        if size > MAX_STL_BYTES:
            raise StlError(f"{shown}: {size} bytes, larger than {MAX_STL_BYTES}; not read")
        data = path.read_bytes()
    except FileNotFoundError:
        raise StlError(f"{shown}: no such file") from None
    except OSError as err:
        raise StlError(f"{shown}: cannot be read ({err.strerror or err})") from None
    first = _first_word(data)
    if first == b"solid":
        return _read_ascii(shown, data)
    return _read_binary(shown, data)


def _first_word(data):
    for raw in data.split(b"\n", 64)[:64]:
        words = raw.split()
        if words:
            return words[0]
    return b""


def _read_binary(shown, data):
    if len(data) < BINARY_HEADER_BYTES + 4:
        raise StlError(f"{shown}: {len(data)} bytes: neither an ASCII STL (no 'solid' on its first line) nor a "
                       f"binary STL (which has an {BINARY_HEADER_BYTES}-byte header and a facet count)")
    (n,) = struct.unpack_from("<I", data, BINARY_HEADER_BYTES)
    if n == 0:
        raise StlError(f"{shown}: binary STL with 0 facets (LIGGGHTS then reads past the end and fails)")
    need = BINARY_HEADER_BYTES + 4 + n * BINARY_FACET_BYTES
    if len(data) < need:
        raise StlError(f"{shown}: binary STL of {n} facets needs {need} bytes, the file has {len(data)} (truncated, "
                       "or not an STL file)")
    rec = np.dtype([("normal", "<f4", 3), ("v", "<f4", (3, 3)), ("attr", "<u2")])
    facets = np.frombuffer(data, dtype=rec, count=n, offset=BINARY_HEADER_BYTES + 4)
    triangles = facets["v"].astype(np.float64)
    _check_coordinates(shown, triangles, lambda k: f"facet {k + 1}")
    name = data[:BINARY_HEADER_BYTES].split(b"\0", 1)[0].decode("ascii", errors="replace").strip()
    return StlMesh(path=shown, format="binary", triangles=triangles, name=name)


def _read_ascii(shown, data):
    try:
        text = data.decode("ascii")
    except UnicodeDecodeError:
        if (len(data) - BINARY_HEADER_BYTES - 4) % BINARY_FACET_BYTES == 0:
            raise StlError(f"{shown}: a binary STL whose header begins with 'solid': LIGGGHTS 3.8 reads it as ASCII "
                           "and fails; rewrite the header") from None
        raise StlError(f"{shown}: begins with 'solid' but is not ASCII text (not an STL file)") from None
    triangles, vertices, lines_of = [], [], []
    state, name, facet_line = "out", "", 0
    for number, raw in enumerate(text.splitlines(), start=1):
        words = raw.split()
        if not words:
            continue
        key = words[0]
        where = f"{shown}, line {number}"
        if key == "solid":
            if state != "out":
                raise StlError(f"{where}: 'solid' inside another solid (LIGGGHTS: corrupt STL file)")
            state, name = "solid", " ".join(words[1:])
        elif key == "endsolid":
            if state != "solid":
                raise StlError(f"{where}: 'endsolid' without an open solid, or inside a facet")
            state = "out"
        elif key == "facet":
            if state != "solid":
                raise StlError(f"{where}: 'facet' outside a solid or inside another facet")
            state, vertices, facet_line = "facet", [], number
        elif key == "outer":
            if state != "facet" or words[1:2] != ["loop"]:
                raise StlError(f"{where}: 'outer loop' expected inside a facet")
            state = "loop"
        elif key == "vertex":
            if state != "loop":
                raise StlError(f"{where}: 'vertex' outside an 'outer loop'")
            if len(words) != 4:
                raise StlError(f"{where}: 'vertex' needs 3 coordinates, got {len(words) - 1}")
            try:
                xyz = [float(w) for w in words[1:]]
            except ValueError:
                raise StlError(f"{where}: vertex coordinates {' '.join(words[1:])!r} are not numbers") from None
            bad = [w for w, v in zip(words[1:], xyz) if not (math.isfinite(v) and abs(v) <= MAX_ABS_COORDINATE)]
            if bad:
                raise StlError(f"{where}: vertex coordinate {bad[0]!r} is not finite or beyond "
                               f"{MAX_ABS_COORDINATE:g}")
            vertices.append(xyz)
        elif key == "endloop":
            if state != "loop":
                raise StlError(f"{where}: 'endloop' without 'outer loop'")
            state = "facet"
        elif key == "endfacet":
            if state != "facet":
                raise StlError(f"{where}: 'endfacet' without an open facet")
            if len(vertices) != 3:
                raise StlError(f"{shown}, line {facet_line}: facet with {len(vertices)} vertices (LIGGGHTS reads "
                               "triangles only)")
            triangles.append(vertices)
            lines_of.append(facet_line)
            state = "solid"
        else:
            raise StlError(f"{where}: {key[:40]!r} is not an STL keyword")
    if state != "out":
        raise StlError(f"{shown}: the file ends inside a {'solid' if state == 'solid' else 'facet'} (truncated)")
    if not triangles:
        raise StlError(f"{shown}: ASCII STL with no facets")
    return StlMesh(path=shown, format="ascii", triangles=np.array(triangles, dtype=np.float64), name=name)


def _check_coordinates(shown, triangles, label):
    bad = ~(np.isfinite(triangles) & (np.abs(triangles) <= MAX_ABS_COORDINATE))
    if bad.any():
        k = int(np.argwhere(bad.any(axis=(1, 2)))[0][0])
        raise StlError(f"{shown}: {label(k)} has a coordinate that is not finite or beyond {MAX_ABS_COORDINATE:g}")


def write_stl(path, triangles, name="mastercurve", binary=False):
    """Write ``triangles`` ``(n, 3, 3)`` to ``path`` as an STL file LIGGGHTS reads.

    ASCII coordinates are written with 17 significant digits (``%.17g``), so
    they read back bit for bit; binary files store float32 (exact for values
    such as 0.01 only up to float32 rounding).  Facet normals are written by
    the right-hand rule (LIGGGHTS ignores them and recomputes).
    """
    tri = np.asarray(triangles, dtype=float)
    if tri.ndim != 3 or tri.shape[1:] != (3, 3) or tri.shape[0] == 0:
        raise ValueError(f"triangles must have shape (n, 3, 3) with n > 0, got {tri.shape}")
    if not np.isfinite(tri).all():
        raise ValueError("triangles must be finite")
    if any(ch.isspace() for ch in name) or not name:
        raise ValueError(f"STL solid name {name!r}: one word, no blanks")
    normals = np.nan_to_num(triangle_normals(tri))
    path = Path(path)
    if binary:
        header = name.encode("ascii")[:BINARY_HEADER_BYTES]
        if header.startswith(b"solid"):
            raise ValueError("a binary STL header must not begin with 'solid' (LIGGGHTS would read it as ASCII)")
        rec = np.zeros(len(tri), dtype=[("normal", "<f4", 3), ("v", "<f4", (3, 3)), ("attr", "<u2")])
        rec["normal"], rec["v"] = normals, tri
        path.write_bytes(header.ljust(BINARY_HEADER_BYTES, b"\0") + struct.pack("<I", len(tri)) + rec.tobytes())
        return path
    lines = [f"solid {name}"]
    for n, facet in zip(normals, tri):
        lines.append("facet normal " + " ".join(f"{c:.17g}" for c in n))
        lines.append("outer loop")
        lines.extend("vertex " + " ".join(f"{c:.17g}" for c in v) for v in facet)
        lines.extend(["endloop", "endfacet"])
    lines.append(f"endsolid {name}")
    path.write_text("\n".join(lines) + "\n")
    return path


def plane_triangles(x_range, y_range, z=0.0):
    """Two triangles covering the rectangle ``x_range`` x ``y_range`` at height ``z``, normals along +z.

    Returns an array ``(2, 3, 3)``; the diagonal runs from ``(x0, y0)`` to ``(x1, y1)``.
    """
    (x0, x1), (y0, y1) = x_range, y_range
    return np.array([[[x0, y0, z], [x1, y0, z], [x1, y1, z]],
                     [[x0, y0, z], [x1, y1, z], [x0, y1, z]]], dtype=float)
