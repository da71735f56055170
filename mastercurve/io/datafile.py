"""Read the particles of a LAMMPS/LIGGGHTS ``read_data`` file (atom styles with diameter and density).

The format is LAMMPS' (``read_data.cpp``; LIGGGHTS 3.8 writes it with
``write_data``): a title line, header lines ``N atoms``, ``N atom types``,
``xlo xhi`` ..., then sections (``Atoms``, ``Velocities``, ``Masses``, ...),
each a header line, a blank line and one line per item.  For ``atom_style
sphere`` and ``granular`` (the same in LIGGGHTS) an ``Atoms`` line is::

    atom-ID atom-type diameter density x y z [ix iy iz]

which is what Debian's LIGGGHTS 3.8.0 writes (``write_data``, checked by a
test).  Only sizes, densities and types are kept.  Every problem raises
:class:`DataFileError` naming the file and the line.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

MAX_DATA_BYTES = 200_000_000
MAX_ATOMS = 10_000_000
# atom styles whose Atoms lines are "id type diameter density x y z"
SPHERE_STYLES = ("sphere", "granular")
# header keywords of LAMMPS' read_data (the count is the first word, the rest the keyword)
HEADER_KEYWORDS = ("atoms", "atom types", "bonds", "bond types", "angles", "angle types", "dihedrals",
                   "dihedral types", "impropers", "improper types", "ellipsoids", "lines", "triangles", "bodies",
                   "extra bond per atom", "extra angle per atom", "extra dihedral per atom", "extra improper per atom",
                   "extra special per atom", "xlo xhi", "ylo yhi", "zlo zhi", "xy xz yz")
# sections and the header count that gives their number of lines
SECTIONS = {"Atoms": "atoms", "Velocities": "atoms", "Masses": "atom types", "Bonds": "bonds", "Angles": "angles",
            "Dihedrals": "dihedrals", "Impropers": "impropers", "Ellipsoids": "ellipsoids", "Lines": "lines",
            "Triangles": "triangles", "Bodies": "bodies", "Pair Coeffs": "atom types", "PairIJ Coeffs": None,
            "Bond Coeffs": "bond types", "Angle Coeffs": "angle types", "Dihedral Coeffs": "dihedral types",
            "Improper Coeffs": "improper types"}
MAX_DIAMETER_M = 1e3  # a particle larger than this (SI) is refused as absurd
MAX_DENSITY_KG_PER_M3 = 1e6


class DataFileError(ValueError):
    """A data file that cannot be read; the message names the file and the line."""


@dataclass
class DataFile:
    """The atoms of a data file.

    Attributes
    ----------
    path : str
    atom_style : str
        The style the Atoms lines were read as (``sphere``/``granular``).
    n_atom_types : int
        ``N atom types`` of the header.
    types : numpy.ndarray of int, shape (n,)
    diameters_m, densities_kg_per_m3 : numpy.ndarray of float, shape (n,)
        Per atom, in the order of the file.
    """

    path: str
    atom_style: str
    n_atom_types: int
    types: np.ndarray = field(repr=False)
    diameters_m: np.ndarray = field(repr=False)
    densities_kg_per_m3: np.ndarray = field(repr=False)

    @property
    def n_atoms(self):
        return int(self.types.size)

    def per_type(self):
        """``{type: (count, d_min, d_max, rho_min, rho_max)}`` over the atoms of each type present."""
        out = {}
        for t in np.unique(self.types):
            sel = self.types == t
            d, rho = self.diameters_m[sel], self.densities_kg_per_m3[sel]
            out[int(t)] = (int(sel.sum()), float(d.min()), float(d.max()), float(rho.min()), float(rho.max()))
        return out


def _strip(line):
    return line.split("#", 1)[0].strip()


def read_data_file(path, atom_style="sphere"):
    """Read the atoms of the data file at ``path`` (``atom_style`` as the deck sets it).

    Raises
    ------
    DataFileError
        Missing or unreadable file, a header or Atoms line that cannot be read,
        an atom count that does not match, a type outside ``1..N atom types``,
        or a diameter or density that is not a finite positive number (or absurd).
    """
    path = Path(path)
    shown = str(path)
    if atom_style not in SPHERE_STYLES:
        raise DataFileError(f"{shown}: atom_style {atom_style!r}: only {', '.join(SPHERE_STYLES)} data files are read "
                            "(id type diameter density x y z)")
    try:
        if not path.is_file():
            raise DataFileError(f"{shown}: no such file")
        size = path.stat().st_size
        if size > MAX_DATA_BYTES:
            raise DataFileError(f"{shown}: {size} bytes, larger than {MAX_DATA_BYTES}; not read")
        lines = path.read_bytes().decode("utf-8", errors="replace").splitlines()
    except OSError as err:
        raise DataFileError(f"{shown}: cannot be read ({err.strerror or err})") from None
    if not lines:
        raise DataFileError(f"{shown}: empty file (a data file starts with a title line)")
    counts = {}
    k = 1  # line 1 is the title
    while k < len(lines):
        text = _strip(lines[k])
        if not text:
            k += 1
            continue
        if text.split()[0] in SECTIONS or text in SECTIONS:
            break
        _header_line(shown, k + 1, text, counts)
        k += 1
    if "atoms" not in counts:
        raise DataFileError(f"{shown}: no 'N atoms' header line before the first section")
    if "atom types" not in counts:
        raise DataFileError(f"{shown}: no 'N atom types' header line before the first section")
    n_atoms, n_types = counts["atoms"], counts["atom types"]
    if n_types < 1:
        raise DataFileError(f"{shown}: {n_types} atom types: at least 1 needed")
    atoms = None
    while k < len(lines):
        text = _strip(lines[k])
        if not text:
            k += 1
            continue
        name = text if text in SECTIONS else text.split()[0]
        if name not in SECTIONS:
            raise DataFileError(f"{shown}, line {k + 1}: {text[:60]!r} is not a section of a data file (known: "
                                f"{', '.join(SECTIONS)})")
        comment = lines[k].split("#", 1)[1].strip() if "#" in lines[k] else ""
        if name == "Atoms" and comment and comment.split()[0] not in SPHERE_STYLES:
            raise DataFileError(f"{shown}, line {k + 1}: Atoms are written for atom_style {comment.split()[0]!r}; "
                                f"only {', '.join(SPHERE_STYLES)} are read")
        key = SECTIONS[name]
        count = counts.get(key, 0) if key else None
        k, body = _section_body(shown, lines, k + 1, count, name)
        if name == "Atoms":
            if atoms is not None:
                raise DataFileError(f"{shown}, line {body[0][0] if body else k}: a second Atoms section")
            atoms = _atoms(shown, body, n_atoms, n_types)
    if atoms is None:
        if n_atoms:
            raise DataFileError(f"{shown}: the header says {n_atoms} atoms but there is no Atoms section")
        atoms = (np.zeros(0, int), np.zeros(0), np.zeros(0))
    return DataFile(path=shown, atom_style=atom_style, n_atom_types=n_types, types=atoms[0], diameters_m=atoms[1],
                    densities_kg_per_m3=atoms[2])


def _header_line(shown, number, text, counts):
    words = text.split()
    for key in HEADER_KEYWORDS:
        kw = key.split()
        n_values = 3 if key == "xy xz yz" else 2 if key.endswith(("hi",)) else 1
        if words[n_values:] == kw and len(words) == n_values + len(kw):
            values = words[:n_values]
            if n_values == 1:
                try:
                    value = int(values[0])
                except ValueError:
                    raise DataFileError(f"{shown}, line {number}: {key} = {values[0]!r}: not an integer") from None
                if not 0 <= value <= MAX_ATOMS:
                    raise DataFileError(f"{shown}, line {number}: {key} = {value}: must be in [0, {MAX_ATOMS}]")
                counts[key] = value
            else:
                for v in values:
                    try:
                        x = float(v)
                    except ValueError:
                        raise DataFileError(f"{shown}, line {number}: {key} value {v!r}: not a number") from None
                    if not math.isfinite(x):
                        raise DataFileError(f"{shown}, line {number}: {key} value {v!r}: not a finite number")
            return
    raise DataFileError(f"{shown}, line {number}: header line {text[:60]!r} is not understood (e.g. 'N atoms', "
                        "'N atom types', 'xlo xhi')")


def _section_body(shown, lines, k, count, name):
    """``(next index, [(line number, text), ...])`` of a section starting at index ``k`` (after its header)."""
    body = []
    while k < len(lines) and not _strip(lines[k]):
        k += 1
    while k < len(lines):
        text = _strip(lines[k])
        if count is not None and len(body) == count:
            break
        if not text:
            if count is None:
                k += 1
                continue
            raise DataFileError(f"{shown}, line {k + 1}: blank line inside section {name} after {len(body)} of "
                                f"{count} lines")
        if count is None and (text in SECTIONS or text.split()[0] in SECTIONS):
            break
        body.append((k + 1, text))
        k += 1
    if count is not None and len(body) < count:
        raise DataFileError(f"{shown}: section {name} ends after {len(body)} of {count} lines (truncated)")
    return k, body


def _atoms(shown, body, n_atoms, n_types):
    types = np.empty(n_atoms, dtype=int)
    diameters = np.empty(n_atoms)
    densities = np.empty(n_atoms)
    seen = set()
    for n, (number, text) in enumerate(body):
        words = text.split()
        where = f"{shown}, line {number}"
        if len(words) not in (7, 10):
            raise DataFileError(f"{where}: an Atoms line of atom_style sphere has 7 or 10 values (id type diameter "
                                f"density x y z [ix iy iz]), got {len(words)}")
        try:
            ident, t = int(words[0]), int(words[1])
        except ValueError:
            raise DataFileError(f"{where}: atom id and type must be integers, got {words[0]!r} {words[1]!r}") from None
        if ident in seen:
            raise DataFileError(f"{where}: atom id {ident} appears twice")
        seen.add(ident)
        if not 1 <= t <= n_types:
            raise DataFileError(f"{where}: atom type {t} is outside 1..{n_types} (the header's atom types)")
        values = []
        for name, word in zip(("diameter", "density", "x", "y", "z"), words[2:7]):
            try:
                x = float(word)
            except ValueError:
                raise DataFileError(f"{where}: {name} {word!r} is not a number") from None
            if not math.isfinite(x):
                raise DataFileError(f"{where}: {name} {word!r} is not a finite number")
            values.append(x)
        d, rho = values[0], values[1]
        if not 0.0 < d <= MAX_DIAMETER_M:
            raise DataFileError(f"{where}: diameter {words[2]} must be in (0, {MAX_DIAMETER_M:g}] m (LAMMPS reads "
                                "the density column as a mass when the diameter is 0)")
        if not 0.0 < rho <= MAX_DENSITY_KG_PER_M3:
            raise DataFileError(f"{where}: density {words[3]} must be in (0, {MAX_DENSITY_KG_PER_M3:g}] kg/m^3")
        types[n], diameters[n], densities[n] = t, d, rho
    return types, diameters, densities
