"""Particles of a deck beyond templates and types: single atoms, groups, ``set atom``/``set group``, ``fix pour``.

:class:`ParticleBook` follows, for :mod:`mastercurve.io.deckread`, what
LIGGGHTS does to individual atoms:

* ``create_atoms T single x y z`` creates one atom, with the next id (1, 2, ...:
  ``create_atoms.cpp`` tags new atoms after the existing ones); any other
  ``create_atoms`` style, or atoms from ``read_data``/``read_restart``
  before it, make the ids unknown from there on;
* ``group G type T...`` / ``group G id I...`` (``a:b`` ranges, ``<> a b``) hold the
  atoms existing at that line (LIGGGHTS' groups are static); other group styles
  (``region``, ``subtract``, ...) make ``G`` unknown;
* ``set atom N`` / ``set group G`` ``diameter``, ``density``, ``vx vy vz`` give those
  atoms their own values; a later ``set type``/``set group all`` overrides them;
* ``fix pour`` / ``pour/legacy`` (LIGGGHTS 2.x to 3.1, ``fix_pour.cpp`` of tag
  2.3.8 lines 52-130: ``N type seed``, ``diam lo hi``, ``dens lo hi``; LAMMPS'
  later ``diam one D``, ``diam range lo hi``, ``diam poly N d1 p1 ...``) is a
  particle source: a species of its diameter range at each end of its density range.

:func:`species_of_atoms` turns per-atom arrays (``read_data``, ``read_restart``)
into species, one per atom type (or per density of a type).
"""

from __future__ import annotations

import numpy as np

from .deckmodel import IssueKind, ParticleMotion, Species

MAX_DATA_DENSITIES = 8  # a data-file type with more distinct densities is analysed at its extremes
POUR_DEFAULT_DIAMETER_M = 1.0  # fix_pour.cpp line 73 (2.3.8): radius_lo = radius_hi = 0.5
POUR_DEFAULT_DENSITY = 1.0  # fix_pour.cpp line 74: density_lo = density_hi = 1.0
# fix pour keywords the analysis does not use and their number of values (fix_pour.cpp lines 83-150)
POUR_KEYWORD_ARGS = {"region": 1, "vol": 2, "rate": 1, "id": 1, "ignore": 0, "mol": 1, "rigid": 1, "shake": 1}
PUBLIC = "LIGGGHTS-PUBLIC 3.8.0"


def species_of_atoms(reader, number, label, source, types, radii_m, densities_kg_per_m3):
    """One :class:`Species` per atom type of per-atom arrays, or per (type, density) if a type has several.

    At most ``MAX_DATA_DENSITIES`` densities per type (else its lightest and
    heaviest, said in one INFO line to ``reader.issue``).
    """
    out = []
    types = np.asarray(types)
    for t in np.unique(types):
        sel = types == t
        radii = np.asarray(radii_m)[sel]
        rho_of = np.asarray(densities_kg_per_m3)[sel]
        densities = np.unique(rho_of)
        if len(densities) > MAX_DATA_DENSITIES:
            reader.issue(number, IssueKind.INFO, f"{label}: type {t} has {len(densities)} densities; analysed at the "
                                                 "lightest and the heaviest")
            densities = densities[[0, -1]]
        for rho in densities:
            of_rho = radii[rho_of == rho] if len(densities) > 1 else radii
            out.append(Species(
                label=label if len(densities) == 1 else f"{label} rho {rho:g}", atom_type=int(t),
                radius_min_m=float(of_rho.min()) if of_rho.size else float(radii.min()),
                radius_max_m=float(of_rho.max()) if of_rho.size else float(radii.max()),
                density_kg_per_m3=float(rho), line=number, source=source,
                count=int(of_rho.size) if of_rho.size else int(sel.sum())))
    return out


def _float(word):
    try:
        value = float(word)
    except ValueError:
        return None
    return value if np.isfinite(value) and abs(value) <= 1e100 else None


def _ids(words):
    """Atom ids of ``group ... id`` words (``3``, ``1:4``, ``<> 1 4``, ``< 3``...), or None if not plain."""
    try:
        if words and words[0] in ("<", "<=", ">", ">=", "==", "!=", "<>"):
            op, values = words[0], [int(w) for w in words[1:]]
            if op == "<>" and len(values) == 2:
                return set(range(values[0], values[1] + 1))
            if len(values) == 1 and op in ("<", "<=", "=="):
                return set(range(1, values[0] + (op != "<"))) if op != "==" else {values[0]}
            return None
        out = set()
        for w in words:
            if ":" in w:
                lo, hi = (int(x) for x in w.split(":", 1))
                out |= set(range(lo, hi + 1))
            else:
                out.add(int(w))
        return out if len(out) <= 1_000_000 else None
    except ValueError:
        return None


class ParticleBook:
    """The atoms, groups and per-atom ``set`` values of one deck, for :class:`~mastercurve.io.deckread._Reader`."""

    def __init__(self, reader):
        self.reader = reader
        self.atoms = {}  # atom id -> (type, line) of create_atoms single
        self.positions = {}  # atom id -> (x, y, z) of create_atoms single ... units box
        self.motions = []  # ParticleMotion of inserted particles (fix insert/*, fix pour 'vel')
        self.ids_known = True  # False once atoms come whose ids the reader cannot follow
        self.unknown_types = set()  # types with atoms beyond self.atoms
        self.groups = {}  # group name -> set of atom ids, or None (not known here: region, ...)
        self.values = {}  # atom id -> {"diameter": d, "density": rho, "velocity": [vx, vy, vz], "line": n}
        self.pour = []  # Species of fix pour

    # ---- atoms and groups ------------------------------------------------------------------------------
    def create_atoms(self, number, atom_type, rest):
        if self.reader.data_species or self.reader.model.data_files:
            self.ids_known = False  # ids follow the data/restart atoms, which the reader does not number
        if rest[:1] == ["single"] and self.ids_known and atom_type is not None:
            self.atoms[len(self.atoms) + 1] = (atom_type, number)
            box = "units" in rest and rest[rest.index("units") + 1:rest.index("units") + 2] == ["box"]
            xyz = [_float(w) for w in rest[1:4]]
            if box and len(xyz) == 3 and None not in xyz:  # LIGGGHTS' default is lattice units: then not known
                self.positions[len(self.atoms)] = tuple(xyz)
        else:
            self.ids_known = False
            if atom_type is not None:
                self.unknown_types.add(atom_type)

    def group(self, number, args):
        if len(args) < 2:
            return
        name, style, rest = args[0], args[1], args[2:]
        if name == "all":
            return
        if style == "delete":
            self.groups.pop(name, None)
            return
        members = None
        if style in ("type", "id") and self.ids_known:
            if style == "id":
                ids = _ids(rest)
                members = None if ids is None else {i for i in ids if i in self.atoms}
            else:
                types = _ids(rest)
                members = None if types is None else {i for i, (t, _) in self.atoms.items() if t in types}
        if members is None or (name in self.groups and self.groups[name] is None):
            self.groups[name] = None
        else:
            self.groups[name] = self.groups.get(name, set()) | members

    # ---- set atom / set group ----------------------------------------------------------------------------
    def handles_set(self, target, ident):
        return target == "atom" or (ident in self.groups)

    def _targets(self, number, target, ident):
        issue = self.reader.issue
        if target == "group":
            ids = self.groups[ident]
            if ids is None:
                issue(number, IssueKind.UNSUPPORTED, f"set group {ident}: the atoms of group {ident} are not known "
                                                     "here (only 'group G type ...' or 'group G id ...' of atoms made by "
                                                     "'create_atoms T single'); not interpreted")
            return ids
        ids = _ids([ident.replace("*", ":")]) if "*" in ident else _ids([ident])
        if ids is None:
            issue(number, IssueKind.WARNING, f"set atom {ident}: not an atom id; not interpreted")
            return None
        missing = sorted(i for i in ids if i not in self.atoms)
        if missing and not self.ids_known:
            issue(number, IssueKind.UNSUPPORTED, f"set atom {ident}: the atom ids are not known here (atoms made other "
                                                 "than by 'create_atoms T single', or after read_data/read_restart); "
                                                 "not interpreted")
            return None
        if missing and len(missing) == len(ids):
            issue(number, IssueKind.WARNING, f"set atom {ident}: no such atom (the deck has created "
                                             f"{len(self.atoms)} so far; LIGGGHTS sets none); not interpreted")
            return None
        return [i for i in sorted(ids) if i in self.atoms]

    def set_atoms(self, number, target, ident, rest):
        """``set atom N ...`` / ``set group G ...``: the atoms' own diameter, density and velocity."""
        r = self.reader
        ids = self._targets(number, target, ident)
        if ids is None:
            return
        for key, value in zip(rest[::2], rest[1::2]):
            if key in ("diameter", "density"):
                x = r.number(number, value, f"set {key}", sane=key)
                if x is not None:
                    if not x > 0:
                        r.issue(number, IssueKind.WARNING, f"set {target} {ident} {key} = {value!r}: must be > 0; not "
                                                           "interpreted")
                        continue
                    for i in ids:
                        self.values.setdefault(i, {})[key] = x
                        self.values[i]["line"] = number
            elif key in ("vx", "vy", "vz"):
                v = r.number(number, value, f"set {key}", sane="property")
                if v is not None:
                    for i in ids:
                        vel = self.values.setdefault(i, {}).setdefault("velocity", [0.0, 0.0, 0.0])
                        vel["xyz".index(key[1])] = v
                        self.values[i]["velocity_line"] = number
                        self.values[i]["velocity_source"] = "set atom" if target == "atom" else "set group"
                    r.issue(number, IssueKind.INFO, f"set {target} {ident} {key}: the particle velocity is read (the "
                                                    "impact speed of check: see its header)")
            else:
                r.issue(number, IssueKind.INFO, f"set {key}: not used by the contact analysis")

    def velocity(self, number, args):
        """``velocity G set vx vy vz [keyword value ...]``: the atoms of ``G`` existing now get that velocity.

        ``NULL`` leaves a component as it is (LAMMPS/LIGGGHTS ``velocity.cpp``
        ``set``); other styles (``create``, ``ramp``, ``zero``, ``scale``) are
        named and not read.  The values are read in m/s: with the default
        ``units lattice`` LIGGGHTS scales them by the lattice spacing (one line says so).
        """
        r = self.reader
        if len(args) < 2:
            r.issue(number, IssueKind.WARNING, "velocity: needs a group and a style; not interpreted")
            return
        group, style = args[0], args[1]
        if style != "set" or len(args) < 5:
            r.issue(number, IssueKind.INFO, f"velocity {group} {style}: not used by the contact analysis (only "
                                            "'velocity G set vx vy vz')")
            return
        ids = sorted(self.atoms) if group == "all" else self.groups.get(group)
        if ids is None:
            r.issue(number, IssueKind.UNSUPPORTED, f"velocity {group} set: the atoms of group {group} are not known "
                                                   "here; not interpreted")
            return
        values = [None if w == "NULL" else r.number(number, w, "velocity set", sane="property") for w in args[2:5]]
        if any(v is None and w != "NULL" for v, w in zip(values, args[2:5])):
            return
        rest = args[5:]
        if not ("units" in rest and rest[rest.index("units") + 1:rest.index("units") + 2] == ["box"]):
            r.issue(number, IssueKind.INFO, f"velocity {group} set: no 'units box' (LIGGGHTS' default is lattice "
                                            "units, scaled by the lattice spacing); read as m/s")
        add = "sum" in rest and rest[rest.index("sum") + 1:rest.index("sum") + 2] == ["yes"]  # velocity.cpp 'sum'
        for i in ids:
            vel = self.values.setdefault(i, {}).setdefault("velocity", [0.0, 0.0, 0.0])
            for axis, v in enumerate(values):
                if v is not None:
                    vel[axis] = vel[axis] + v if add else v
            self.values[i]["velocity_line"] = number
            self.values[i]["velocity_source"] = "velocity"
        if group == "all" and (self.unknown_types or not self.ids_known):  # atoms the reader does not follow
            self.motions.append(ParticleMotion(label="all atoms", line=number, source="velocity",
                                               velocity_m_per_s=tuple(v or 0.0 for v in values)))

    def type_velocity(self, number, where, types, axis, value):
        """``set type T vz v`` / ``set group all vz v``: the atoms of ``types`` existing now get that component.

        Atoms the reader follows (``create_atoms T single``) get it as their own
        velocity; a type with atoms it does not follow (``create_atoms ... region``,
        ``read_data``) gets one :class:`ParticleMotion` of unknown position.
        """
        for i, (t, _) in self.atoms.items():
            if t in types:
                vel = self.values.setdefault(i, {}).setdefault("velocity", [0.0, 0.0, 0.0])
                vel[axis] = value
                self.values[i]["velocity_line"] = number
                self.values[i]["velocity_source"] = where.split()[0] + " " + where.split()[1]
        for t in types:
            if t in self.unknown_types or not self.ids_known:
                known = next((m for m in self.motions if m.label == f"type {t}" and m.source == where), None)
                vel = list(known.velocity_m_per_s) if known else [0.0, 0.0, 0.0]
                vel[axis] = value
                if known:
                    self.motions.remove(known)
                self.motions.append(ParticleMotion(label=f"type {t}", line=number, source=where,
                                                   velocity_m_per_s=tuple(vel)))

    def insertion_velocity(self, number, fix_id, style, velocity):
        """The velocity ``(vx, vy, vz)`` that ``fix ID insert/* ... vel ...`` or ``fix pour ... vel`` gives."""
        self.motions.append(ParticleMotion(label=f"fix {fix_id}", line=number, source=style,
                                           velocity_m_per_s=tuple(float(v) for v in velocity)))

    def atom_motions(self, type_sizes):
        """A :class:`ParticleMotion` per atom given a velocity (``set``, ``velocity``), in id order."""
        out = []
        for i, (t, _) in self.atoms.items():
            own = self.values.get(i, {})
            if "velocity" not in own:
                continue
            d = own.get("diameter", type_sizes.get(t, {}).get("diameter"))
            out.append(ParticleMotion(label=f"atom {i}", line=own["velocity_line"], source=own["velocity_source"],
                                      velocity_m_per_s=tuple(own["velocity"]), position_m=self.positions.get(i),
                                      radius_m=None if d is None else 0.5 * d))
        return out + self.motions

    def type_set(self, types, key):
        """A ``set type``/``set group all`` of ``key``: it overrides the atoms' own values of those types."""
        for i, (t, _) in self.atoms.items():
            if t in types and i in self.values:
                self.values[i].pop(key, None)

    def _own(self, i):
        return {k for k in ("diameter", "density") if k in self.values.get(i, {})}

    def all_atoms_set(self, atom_type):
        """Every atom of ``atom_type`` has its own diameter or density (no type-level species needed)."""
        ids = [i for i, (t, _) in self.atoms.items() if t == atom_type]
        return bool(ids) and atom_type not in self.unknown_types and all(self._own(i) for i in ids)

    def species(self, type_sizes):
        """The species of the atoms with their own values, one per (type, diameter, density), in id order."""
        groups = {}
        for i, (t, line) in self.atoms.items():
            if not self._own(i):
                continue
            own, of_type = self.values[i], type_sizes.get(t, {})
            d, rho = own.get("diameter", of_type.get("diameter")), own.get("density", of_type.get("density"))
            if d is None or rho is None:
                missing = "diameter" if d is None else "density"
                self.reader.issue(own["line"], IssueKind.WARNING, f"atom {i} (type {t}): no {missing} set (atom_style "
                                                                  "sphere default is 1); not analysed")
                continue
            speed = float(np.linalg.norm(own.get("velocity", [0.0, 0.0, 0.0])))
            groups.setdefault((t, d, rho), []).append((i, own["line"], speed))
        out = []
        for (t, d, rho), atoms in groups.items():
            ids = [a[0] for a in atoms]
            label = f"atom {ids[0]}" if len(ids) == 1 else f"atoms {', '.join(str(i) for i in ids)}"
            out.append(Species(label=label, atom_type=t, radius_min_m=0.5 * d, radius_max_m=0.5 * d,
                               density_kg_per_m3=rho, line=atoms[0][1], source="set atom", count=len(ids),
                               speed_max_m_per_s=max(a[2] for a in atoms)))
        return self.pour + out

    # ---- fix pour ------------------------------------------------------------------------------------------
    def fix_pour(self, number, fix_id, style, args):
        """``fix ID group pour[/legacy] N type seed [diam ...] [dens lo hi] [...]``: a particle source."""
        r = self.reader
        where = f"fix {fix_id} {style}"
        r.issue(number, IssueKind.INFO, f"{where}: not in {PUBLIC} (LIGGGHTS 1.x/2.x to 3.1, and LAMMPS); read as a "
                                        "particle source (its 'diam' and 'dens')")
        if len(args) < 3:
            r.issue(number, IssueKind.WARNING, f"{where}: needs N, the atom type and a seed; not interpreted")
            return
        atom_type = r.integer(number, args[1], f"{where} type")
        diameters, densities = None, None
        k = 3
        while k < len(args):
            key = args[k]
            if key == "diam" and k + 1 < len(args):
                diameters, k = self._pour_diameters(number, where, args, k)
            elif key == "dens" and k + 2 < len(args):
                densities = [r.number(number, w, f"{where} dens", sane="density") for w in args[k + 1:k + 3]]
                k += 3
            elif key == "vel" and k + 5 < len(args):  # 3d: vxlo vxhi vylo vyhi vz (fix_pour.cpp lines 108-116)
                vals = [r.number(number, w, f"{where} vel", sane="property") for w in args[k + 1:k + 6]]
                if None not in vals:  # the fastest corner of the range
                    self.insertion_velocity(number, fix_id, style, (max(vals[:2], key=abs), max(vals[2:4], key=abs),
                                                                    vals[4]))
                k += 6
            elif key in POUR_KEYWORD_ARGS and k + POUR_KEYWORD_ARGS[key] < len(args):
                k += 1 + POUR_KEYWORD_ARGS[key]
            else:
                r.issue(number, IssueKind.INFO, f"{where}: keyword {key!r} not interpreted")
                k += 1
        if diameters is None:
            r.issue(number, IssueKind.WARNING, f"{where}: no 'diam': LIGGGHTS' default diameter "
                                               f"{POUR_DEFAULT_DIAMETER_M:g} is analysed")
            diameters = (POUR_DEFAULT_DIAMETER_M, POUR_DEFAULT_DIAMETER_M)
        if densities is None:
            r.issue(number, IssueKind.WARNING, f"{where}: no 'dens': LIGGGHTS' default density "
                                               f"{POUR_DEFAULT_DENSITY:g} is analysed")
            densities = [POUR_DEFAULT_DENSITY, POUR_DEFAULT_DENSITY]
        if atom_type is None or None in diameters or None in densities:
            return
        if not (0 < diameters[0] <= diameters[1]) or not all(x > 0 for x in densities):
            r.issue(number, IssueKind.WARNING, f"{where}: diameters {diameters} and densities {densities} must be > 0 "
                                               "(lo <= hi); not analysed")
            return
        for rho in sorted(set(densities)):
            label = fix_id if len(set(densities)) == 1 else f"{fix_id} rho {rho:g}"
            self.pour.append(Species(label=label, atom_type=atom_type, radius_min_m=0.5 * diameters[0],
                                     radius_max_m=0.5 * diameters[1], density_kg_per_m3=rho, line=number,
                                     source=style))

    def _pour_diameters(self, number, where, args, k):
        r = self.reader
        style = args[k + 1]
        if style == "one" and k + 2 < len(args):
            d = r.number(number, args[k + 2], f"{where} diam", sane="diameter")
            return (d, d), k + 3
        if style == "range" and k + 3 < len(args):
            lo, hi = (r.number(number, w, f"{where} diam", sane="diameter") for w in args[k + 2:k + 4])
            return (lo, hi), k + 4
        if style == "poly" and k + 2 < len(args):
            n = r.integer(number, args[k + 2], f"{where} diam poly N")
            if n is None or k + 3 + 2 * n > len(args):
                r.issue(number, IssueKind.WARNING, f"{where}: diam poly needs N and N (diameter, fraction) pairs; not "
                                                   "interpreted")
                return (None, None), len(args)
            ds = [r.number(number, w, f"{where} diam", sane="diameter") for w in args[k + 3:k + 3 + 2 * n:2]]
            if None in ds:
                return (None, None), k + 3 + 2 * n
            return (min(ds), max(ds)), k + 3 + 2 * n
        if k + 2 < len(args):  # LIGGGHTS 2.x / old LAMMPS: diam lo hi
            lo, hi = (r.number(number, w, f"{where} diam", sane="diameter") for w in args[k + 1:k + 3])
            return (lo, hi), k + 3
        r.issue(number, IssueKind.WARNING, f"{where}: 'diam' needs its values; not interpreted")
        return (None, None), len(args)
