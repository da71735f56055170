"""Read LIGGGHTS/LAMMPS text dumps (``dump custom`` / ``write_dump custom``).

Columns are found by name from the ``ITEM: ATOMS`` header, never by
position; rows are sorted by ``id``; anything unexpected (a truncated frame,
a missing column, a changed atom count, a value that is not a finite number)
raises :class:`DumpError` naming the file and the frame.  Units are those of
the deck (``units si``: m, m/s).
"""

from __future__ import annotations

from pathlib import Path
from typing import NamedTuple

import numpy as np


class DumpError(ValueError):
    """A dump that cannot be trusted; the message names the file and the frame."""


class Frame(NamedTuple):
    """One dump frame: its timestep and a column name -> array mapping, sorted by id."""

    timestep: int
    columns: dict


def _expect(lines, i, item, path, frame):
    if i >= len(lines):
        raise DumpError(f"{path}: frame {frame} is truncated: expected 'ITEM: {item}' at line {i + 1}, found end of file")
    if not lines[i].startswith(f"ITEM: {item}"):
        raise DumpError(f"{path}: frame {frame}, line {i + 1}: expected 'ITEM: {item}', found {lines[i][:60]!r}")
    return lines[i]


def read_frames(path, required=("id",)):
    """All frames of the dump at ``path``.

    Parameters
    ----------
    path : str or Path
    required : sequence of str
        Columns that every frame must have (``id`` always).

    Returns
    -------
    list of Frame
    """
    path = Path(path)
    try:
        lines = path.read_text().splitlines()
    except FileNotFoundError:
        raise DumpError(f"{path}: dump file missing (LIGGGHTS did not write it)") from None
    if not any(line.strip() for line in lines):
        raise DumpError(f"{path}: dump file is empty")
    required = tuple(dict.fromkeys(("id",) + tuple(required)))
    frames = _uniform_frames(lines, required)
    if frames is not None:
        return frames
    frames = []
    i = 0
    n_atoms_first = None
    while i < len(lines):
        if not lines[i].strip():
            i += 1
            continue
        frame = len(frames)
        _expect(lines, i, "TIMESTEP", path, frame)
        try:
            timestep = int(lines[i + 1])
            _expect(lines, i + 2, "NUMBER OF ATOMS", path, frame)
            n_atoms = int(lines[i + 3])
        except (IndexError, ValueError):
            raise DumpError(f"{path}: frame {frame}: unreadable timestep or atom count near line {i + 2}") from None
        if n_atoms_first is None:
            n_atoms_first = n_atoms
        elif n_atoms != n_atoms_first:
            raise DumpError(f"{path}: frame {frame}: atom count changed from {n_atoms_first} to {n_atoms} (lost atoms?)")
        _expect(lines, i + 4, "BOX BOUNDS", path, frame)
        header = _expect(lines, i + 8, "ATOMS", path, frame)
        names = header.split()[2:]
        missing = [c for c in required if c not in names]
        if missing:
            raise DumpError(f"{path}: frame {frame}: columns {missing} missing from header {names}")
        body = lines[i + 9:i + 9 + n_atoms]
        if len(body) < n_atoms:
            raise DumpError(f"{path}: frame {frame} is truncated: {len(body)} of {n_atoms} atom lines")
        try:
            table = np.array([row.split() for row in body], dtype=float).reshape(n_atoms, -1)
        except ValueError:
            raise DumpError(f"{path}: frame {frame}: an atom line is malformed or has the wrong number of columns") from None
        if table.shape[1] != len(names):
            raise DumpError(f"{path}: frame {frame}: {table.shape[1]} values per line for {len(names)} columns")
        if not np.isfinite(table).all():
            row = int(np.flatnonzero(~np.isfinite(table).all(axis=1))[0])
            raise DumpError(f"{path}: frame {frame}: non-finite value in atom line {row + 1}: {body[row]!r}")
        order = np.argsort(table[:, names.index("id")], kind="stable")
        columns = {name: table[order, k] for k, name in enumerate(names)}
        ids = columns["id"]
        if np.unique(ids).size != ids.size:
            raise DumpError(f"{path}: frame {frame}: duplicate atom ids")
        columns["id"] = ids.astype(np.int64)
        frames.append(Frame(timestep=timestep, columns=columns))
        i += 9 + n_atoms
    return frames


def _uniform_frames(lines, required):
    """The frames of a dump whose frames all have one layout (the same atom count and header, no blank line),
    parsed in one array; None if it has not, or if anything is wrong (the frame-by-frame reader then names it).

    The values are the doubles of the frame-by-frame reader: the same conversion (``np.array(..., dtype=float)``
    of each line's fields) and, per frame, the same stable sort by id.
    """
    try:
        n_atoms = int(lines[3])
    except (IndexError, ValueError):
        return None
    length = 9 + n_atoms
    if n_atoms < 1 or len(lines) % length or not all(lines):
        return None
    header = lines[8]
    if not (all(line.startswith("ITEM: TIMESTEP") for line in lines[0::length])
            and all(line.startswith("ITEM: NUMBER OF ATOMS") for line in lines[2::length])
            and all(line.startswith("ITEM: BOX BOUNDS") for line in lines[4::length])
            and all(line == header for line in lines[8::length]) and header.startswith("ITEM: ATOMS")):
        return None
    names = header.split()[2:]
    if any(c not in names for c in required) or len(set(names)) != len(names):
        return None
    try:
        if any(int(line) != n_atoms for line in lines[3::length]):
            return None
        timesteps = [int(line) for line in lines[1::length]]
        body = [row.split() for k in range(9, length) for row in lines[k::length]]  # atom line k of every frame
        table = np.array(body, dtype=float)
    except ValueError:
        return None
    n_frames = len(timesteps)
    if table.ndim != 2 or table.shape[1] != len(names) or not np.isfinite(table).all():
        return None
    table = table.reshape(n_atoms, n_frames, len(names)).transpose(1, 0, 2)  # (frame, atom line, column)
    ids = table[:, :, names.index("id")]
    order = np.argsort(ids, axis=1, kind="stable")
    ordered = np.take_along_axis(table, order[:, :, None], axis=1)
    ordered_ids = ordered[:, :, names.index("id")]
    if n_atoms > 1 and (np.sort(ordered_ids, axis=1)[:, 1:] == np.sort(ordered_ids, axis=1)[:, :-1]).any():
        return None
    columns = np.ascontiguousarray(ordered.transpose(2, 0, 1))  # (column, frame, atom) sorted by id
    int_ids = columns[names.index("id")].astype(np.int64)
    frames = []
    for f, timestep in enumerate(timesteps):
        cols = {name: columns[k, f] for k, name in enumerate(names)}
        cols["id"] = int_ids[f]
        frames.append(Frame(timestep=timestep, columns=cols))
    return frames


def read_last_frame(path, required=("id",), n_atoms=None):
    """The last frame of the dump at ``path``; checks its atom count when ``n_atoms`` is given."""
    frame = read_frames(path, required)[-1]
    found = frame.columns["id"].size
    if n_atoms is not None and found != n_atoms:
        raise DumpError(f"{path}: last frame has {found} atoms, expected {n_atoms}")
    return frame
