"""Deck syntax of other LIGGGHTS versions and forks, and what ``check`` does not analyse: the tables of the reader.

:mod:`mastercurve.io.deckread` reads LIGGGHTS-PUBLIC 3.8.0 decks.  Decks as
people write them also use

* the pair and wall styles of LIGGGHTS 2.x (2.0 to 2.3.8), one style per
  model: :data:`LEGACY_PAIR_STYLES`, :data:`LEGACY_WALL_STYLES`, their keywords
  :data:`LEGACY_KEYWORDS`, and the fix styles renamed since
  (:data:`LEGACY_FIX_STYLES`: ``mesh/gran``, ``move/mesh/gran``);
* the OpenMP variants (``/omp``, :data:`OMP_SUFFIX`), the same contact as
  their serial style;
* models of forks (LIGGGHTS-PFM, LIGGGHTS-INL, ...), which LIGGGHTS-PUBLIC
  3.8.0 does not have: :data:`FORK_MODELS`;
* non-spherical or bonded particles, outside what ``check`` analyses:
  :data:`OUTSIDE_FIX_STYLES`, :data:`OUTSIDE_COMMANDS`, :data:`OUTSIDE_SURFACES`.

Sources (the LIGGGHTS-PUBLIC git history, tags 2.3.8 and 3.8.0; the forks as
named in :data:`FORK_MODELS`) and the meaning of each form are in
``docs/decks.md``.  Pure tables and functions: nothing here reads a file.
"""

from __future__ import annotations

OMP_SUFFIX = "/omp"  # LIGGGHTS 2.x USER-OMP styles: pair gran/*/omp, fix wall/gran/omp, nve/sphere/omp, gravity/omp

# LIGGGHTS 2.x pair styles (PairStyle(...) in src/pair_gran_*.h of tag 2.3.8) -> their 3.x (model, tangential).
# kn, kt, gamman, gammat: from youngsModulus, poissonsRatio, coefficientRestitution, characteristicVelocity
# (hooke, pair_gran_hooke_history.cpp deriveContactModelParams) or from property/global kn, kt, gamman,
# gammat (gamman_abs, gammat_abs with absolute_damping on) for the /stiffness styles
# (pair_gran_hooke_history_simple.cpp init_granular, pair_gran_hertz_history_simple.cpp) -- the same tables
# and formulas as the 3.8.0 models named here.
LEGACY_PAIR_STYLES = {
    "gran/hooke": ("hooke", "no_history"),
    "gran/hooke/history": ("hooke", "history"),
    "gran/hertz/history": ("hertz", "history"),
    "gran/hooke/stiffness": ("hooke/stiffness", "no_history"),
    "gran/hooke/history/stiffness": ("hooke/stiffness", "history"),
    "gran/hertz/history/stiffness": ("hertz/stiffness", "history"),
    "gran/hooke/history/hysteresis": ("hooke/hysteresis", "history"),
}
# LIGGGHTS 2.x fix wall/gran styles (FixStyle(...) in src/fix_wall_gran_*.h of tag 2.3.8): the same models
LEGACY_WALL_STYLES = {"wall/" + style: law for style, law in LEGACY_PAIR_STYLES.items()
                      if not style.endswith("hysteresis")}
LEGACY_VERSION = "LIGGGHTS 2.x"
# fix styles renamed since: 'mesh/gran' is LIGGGHTS 2.0's name kept "for backward compatibility" of 1.x
# (src/fix_mesh.h of the 2.0 release of 2012-06-15), 'file F type T ...' as mesh/surface;
# 'move/mesh/gran' is still in 3.8.0 (src/fix_move_mesh.h) as move/mesh
LEGACY_FIX_STYLES = {"mesh/gran": ("mesh/surface", "LIGGGHTS 1.x/2.0"),
                     "move/mesh/gran": ("move/mesh", "LIGGGHTS 2.x")}
# LIGGGHTS 2.x keywords of these styles (pair_gran_hooke_history.cpp settings(), lines 547-640 of tag 2.3.8;
# absolute_damping: pair_gran_hooke_history_simple.cpp lines 61-86): keyword -> {value: 3.x words}
# ('slot' values go to the 3.x slot keyword, on/off values to the 3.x setting of the same name)
LEGACY_SLOT_KEYWORDS = {"cohesion": ("sjkr", "sjkr2", "off"), "rolling_friction": ("cdt", "epsd", "epsd2", "off")}
LEGACY_SETTINGS = ("tangential_damping", "absolute_damping")
LEGACY_DROPPED = {  # keyword -> (value that changes nothing, what any other value does)
    "force": ("on", "'force off' switches the contact force off"),
    "viscous": ("off", "'viscous stokes' makes the restitution depend on a Stokes number"),
    "sanity_checks": (None, ""),
}

# Models that LIGGGHTS-PUBLIC 3.8.0 does not have (none of its src/*_model_*.h declares them), with the fork
# whose sources hold them (the file named in docs/decks.md): (slot keyword, model) -> fork
FORK_MODELS = {
    ("model", "jkr"): "LIGGGHTS-PFM",
    ("model", "hertz/break"): "LIGGGHTS-PFM",
    ("model", "hertz/lubricated"): "LIGGGHTS-PFM",
    ("model", "hysteretic/nonlinear1"): "LIGGGHTS-INL",
    ("model", "hysteretic/nonlinear2"): "LIGGGHTS-INL",
    ("model", "hertz/stiffness/nano"): "LIGGGHTS-NANO",
    ("tangential", "jkr_tan"): "PICI-LIGGGHTS and LIGGGHTS_Flexible_Fibers",
    ("tangential", "incremental_history"): "LIGGGHTS-PFM",
    ("cohesion", "bond"): "LIGGGHTS-INL and LIGGGHTS-NANO",
    ("cohesion", "capillary"): "LIGGGHTS-PFM",
    ("rolling_friction", "cdtnonlinear2"): "LIGGGHTS-INL",
}
PUBLIC = "LIGGGHTS-PUBLIC 3.8.0"

# Non-spherical and bonded particles: outside what check analyses (spheres).  fix styles by prefix
OUTSIDE_FIX_STYLES = {
    "particletemplate/multisphere": "multisphere (clumped-sphere) particles",
    "particletemplate/multiplespheres": "multisphere (clumped-sphere) particles",
    "multisphere": "multisphere (clumped-sphere) particles",
    "concave": "multisphere (clumped-sphere) particles",
    "particletemplate/superquadric": "superquadric particles",
    "nve/superquadric": "superquadric particles",
    "bond/create": "bonded particles",
    "particletemplate/fragments": "breaking (fragmenting) particles",
    "break/particle": "breaking (fragmenting) particles",
}
OUTSIDE_COMMANDS = {"bond_style": "bonded particles", "bond_coeff": "bonded particles",
                    "create_bonds": "bonded particles"}
OUTSIDE_ATOM_STYLES = {"superquadric": "superquadric particles", "granular_superquadric": "superquadric particles",
                       "bond": "bonded particles", "bond/gran": "bonded particles", "molecular": "bonded particles",
                       "full": "bonded particles"}
OUTSIDE_SURFACES = {"superquadric": "superquadric particles", "multicontact": "multi-contact (non-spherical) surfaces"}


def serial_style(style):
    """``style`` without the OpenMP suffix: ``(serial style, True)``, or ``(style, False)``."""
    if style.endswith(OMP_SUFFIX) and len(style) > len(OMP_SUFFIX):
        return style[:-len(OMP_SUFFIX)], True
    return style, False


def omp_message(style, serial):
    """The INFO line of an OpenMP style read as its serial style."""
    return (f"{style} read as {serial}: the OpenMP variant (LIGGGHTS 2.x USER-OMP, not in {PUBLIC}) computes the "
            "same contact")


def fork_of(keyword, model):
    """The fork holding ``model`` of slot ``keyword`` (``"model"``, ``"tangential"``, ...), or None."""
    return FORK_MODELS.get((keyword, model))


def absent_message(keyword, model):
    """``"model jkr is not in LIGGGHTS-PUBLIC 3.8.0 (it comes from LIGGGHTS-PFM)"``; without the parenthesis
    where no fork is known to hold it."""
    fork = fork_of(keyword, model)
    return f"{keyword} {model} is not in {PUBLIC}" + (f" (it comes from {fork})" if fork else "")


def fork_message(keyword, model):
    """``"model jkr is not in LIGGGHTS-PUBLIC 3.8.0 (it comes from LIGGGHTS-PFM); not analysed"`` (a known fork)."""
    FORK_MODELS[(keyword, model)]  # KeyError for a model of no known fork, as before
    return absent_message(keyword, model) + "; not analysed"


def outside_of(prefix_table, style):
    """What ``style`` is if a key of ``prefix_table`` starts it (``multisphere/break``), else None."""
    return next((what for key, what in prefix_table.items() if style == key or style.startswith(key + "/")), None)


def outside_message(what_line, kind):
    """The one line naming non-spherical or bonded particles as outside ``check``."""
    return (f"{what_line}: {kind} are outside what check analyses (spheres); not analysed, the rest of the deck is")


def legacy_arguments(style, model, tangential, args, wall=False):
    """The 3.x words of a LIGGGHTS 2.x ``pair_style``/``fix wall/gran`` style and its arguments, and the notes.

    ``model tangential`` of the style, then its 2.x ``cohesion``/``rolling_friction``
    values as 3.x slots, then (walls) the wall's own keywords in deck order, then
    the 2.x on/off settings (``tangential_damping``, ``absolute_damping``): the
    order 3.x wants.  Returns ``(words, notes)``; ``notes`` are ``(kind, text)``
    pairs (``"info"`` or ``"unsupported"``) for the keywords with no 3.x word.
    """
    slots, settings, rest, notes = [], [], [], []
    k = 0
    while k < len(args):
        key = args[k]
        value = args[k + 1] if k + 1 < len(args) else None
        if key in LEGACY_SLOT_KEYWORDS and value is not None:
            slots += [key, value]
            k += 2
        elif key in LEGACY_SETTINGS and value is not None:
            settings += [key, value]
            k += 2
        elif key in LEGACY_DROPPED and value is not None:
            neutral, effect = LEGACY_DROPPED[key]
            if neutral is None or value == neutral:
                notes.append(("info", f"{key} {value} (2.x) is not used by the contact analysis"))
            else:
                notes.append(("unsupported", f"{key} {value} (2.x): {effect}; not interpreted"))
            k += 2
        else:
            rest.append(key)
            k += 1
    words = ["model", model, "tangential", tangential, *slots]
    return (words + rest + settings if wall else words + settings + rest), notes


def legacy_message(style, model, tangential, version=LEGACY_VERSION):
    """The INFO line naming the 3.x meaning of a 2.x style."""
    return f"{style} ({version}) read as 3.x 'model {model} tangential {tangential}'"


# ---- LIGGGHTS 1.x: the positional form ------------------------------------------------------------------
# LIGGGHTS 1.x (2010-2011, based on lammps-10Mar10) gave its pair and wall styles positional flags, not keywords:
#   pair_style gran/hertz/history dampflag cohesionflag
#   fix ID G wall/gran/hertz/history dampflag cohesionflag wallstyle args [wiggle dim A T | shear dim v |
#                                                                          temperature T0]
# Sources: the LIGGGHTS 1.1.6/1.1.7 tree of github nchong/ic_liggghts (commit d87074a, "Initial commit -
# LIGGGHTS 1.1.7", src/version.h "LIGGGHTS 1.1.6 based on lammps-10Mar10"): pair_gran_hooke_history.cpp
# settings() lines 372-383 (narg == 2; dampflag, cohesionflag each 0 or 1), deriveContactModelParams lines
# 107-119 ("if (dampflag == 0) gammat = 0.0"), compute() lines 255-298 (the cohesion force enters ccel, so the
# Coulomb cap xmu |ccel r| sees it), addCohesionForce lines 97-103 (F = cohesionEnergyDensity * A, A the
# sphere-sphere contact area); pair_gran_hertz_history.cpp lines 54-112 (Hertz kn, kt, gamman, gammat from
# Y*, G*, beta: the 3.x hertz formulas); fix_wall_gran_hooke_history.cpp lines 63-145 (arg[3] dampflag,
# arg[4] cohesionflag, then mesh/gran nfix ids, xplane/yplane/zplane lo hi atom_type_wall, zcylinder radius
# atom_type_wall) and doc/pair_gran.html, doc/fix_wall_gran.html.  The LIGGGHTS 1.2.9 tree of github
# nchong/icliggghts (commit 65d84ef, src/version.h "LIGGGHTS 1.2.9 based on lammps-10Mar10"):
# pair_gran_hooke_history.cpp settings() lines 387-399 and fix_wall_gran_hooke_history.cpp lines 56-61 read the
# first flag as bits: dampflag = arg & 1, rollingflag = arg & 2 (0..3), with rolling friction a constant torque
# rmu kn delta (lines 343-351: 3.x 'rolling_friction cdt', rolling_model_cdt.h lines 91-160).
LEGACY_1X_VERSION = "LIGGGHTS 1.x"
LEGACY_1X_SOURCE = ("LIGGGHTS 1.1.7 and 1.2.9 pair_gran_hooke_history.cpp settings(): 'dampflag cohesionflag', "
                    "dampflag bit 2 = rolling friction from 1.2")
# 1.x wall styles and their numbers of arguments (fix_wall_gran_hooke_history.cpp lines 85-145 of 1.1.7)
LEGACY_1X_PLANES = ("xplane", "yplane", "zplane")  # lo hi atom_type_wall (lo or hi NULL: one wall)
LEGACY_1X_TRAILING = {"wiggle": 3, "shear": 2, "temperature": 1}  # fix_wall_gran.cpp of 1.1.7: keyword values
# LAMMPS' own positional form (LAMMPS src/GRANULAR/pair_gran_hooke_history.cpp settings(): 'Kn Kt gamma_n
# gamma_t xmu dampflag [limit_damping]', Kt and gamma_t may be NULL): explicit coefficients, not LIGGGHTS'
LAMMPS_GRAN_ARGS = 6
LAMMPS_WALL_STYLES = ("hooke", "hooke/history", "hertz/history", "granular")  # fix wall/gran <style> Kn ... (LAMMPS)


def _flag(word, allowed):
    try:
        value = int(word)
    except ValueError:
        return None
    return value if value in allowed else None


def legacy_1x_flags(args):
    """``(damping, rolling, cohesion)`` of LIGGGHTS 1.x's ``dampflag cohesionflag``, or None if not of that form.

    ``dampflag`` is 0..3 (bit 1: tangential damping; bit 2: rolling friction,
    LIGGGHTS 1.2 on), ``cohesionflag`` 0 or 1 (pair_gran_hooke_history.cpp
    ``settings()`` of 1.1.7 and 1.2.9).
    """
    if len(args) < 2:
        return None
    damp, cohesion = _flag(args[0], (0, 1, 2, 3)), _flag(args[1], (0, 1))
    if damp is None or cohesion is None:
        return None
    return bool(damp & 1), bool(damp & 2), bool(cohesion)


def is_lammps_form(args):
    """``Kn Kt gamma_n gamma_t xmu dampflag``: LAMMPS' granular pair form (five or more numbers or NULLs)."""
    head = args[:LAMMPS_GRAN_ARGS - 1]
    return len(head) == LAMMPS_GRAN_ARGS - 1 and all(w == "NULL" or _number(w) for w in head)


def _number(word):
    try:
        float(word)
    except ValueError:
        return False
    return True


def legacy_1x_model_words(model, tangential, flags):
    """The 3.x words of a 1.x style with ``flags`` = :func:`legacy_1x_flags`.

    ``cohesionflag 1`` is 3.x ``cohesion sjkr`` with ``tangential_reduce on``
    (1.x subtracts the cohesion force from ``ccel`` before the Coulomb cap, 3.x
    only with ``tangential_reduce on``: cohesion_model_sjkr.h line 100); the
    rolling bit is ``rolling_friction cdt``; ``dampflag`` is ``tangential_damping``.
    """
    damping, rolling, cohesion = flags
    words = ["model", model, "tangential", tangential]
    words += ["cohesion", "sjkr"] if cohesion else []
    words += ["rolling_friction", "cdt"] if rolling else []
    settings = ["tangential_damping", "on" if damping else "off"]
    settings += ["tangential_reduce", "on"] if cohesion else []
    return words, settings


def legacy_1x_wall(args):
    """The 3.x wall words after a 1.x ``fix wall/gran/...`` style's flags: ``(list of wall words, notes)``.

    ``args`` start at the wall style: ``xplane|yplane|zplane lo hi type`` (one
    wall per value that is not NULL), ``zcylinder radius type`` (axis x = y = 0),
    ``mesh/gran nfix id1 ...``; trailing ``wiggle``/``shear``/``temperature``
    (fix_wall_gran_hooke_history.cpp lines 85-160 of 1.1.7).  ``notes`` are
    ``(kind, text)`` with kind ``"info"``, ``"unsupported"`` or ``"warning"``;
    an empty list of walls means not interpreted.
    """
    notes = []
    if not args:
        return [], [("warning", "no wall style after the flags (LIGGGHTS 1.x: 'Illegal fix wall/gran command')")]
    style, rest = args[0], args[1:]
    walls, k = [], 0
    if style in LEGACY_1X_PLANES:
        if len(rest) < 3:
            return [], [("warning", f"{style} needs lo hi atom_type_wall (LIGGGHTS 1.x); not interpreted")]
        lo, hi, wall_type = rest[:3]
        walls = [["primitive", "type", wall_type, style, value] for value in (lo, hi) if value != "NULL"]
        if not walls:
            notes.append(("warning", f"{style} NULL NULL: no wall"))
        k = 3
    elif style == "zcylinder":
        if len(rest) < 2:
            return [], [("warning", "zcylinder needs radius atom_type_wall (LIGGGHTS 1.x); not interpreted")]
        walls = [["primitive", "type", rest[1], "zcylinder", rest[0], "0.0", "0.0"]]
        k = 2
    elif style == "mesh/gran":
        n = _flag(rest[0], range(1, 10_000)) if rest else None
        if n is None or len(rest) < 1 + n:
            return [], [("warning", "mesh/gran needs nfix and nfix mesh ids (LIGGGHTS 1.x); not interpreted")]
        walls = [["mesh", "n_meshes", str(n), "meshes", *rest[1:1 + n]]]
        k = 1 + n
    else:
        return [], [("unsupported", f"wall style {style!r} is not a LIGGGHTS 1.x wall style (mesh/gran, xplane, "
                                    "yplane, zplane, zcylinder); not interpreted")]
    extra = []
    while k < len(rest):
        key, n = rest[k], LEGACY_1X_TRAILING.get(rest[k])
        if n is None or k + n >= len(rest):
            notes.append(("info", f"keyword {key!r} not interpreted"))
            k += 1
            continue
        values = rest[k + 1:k + 1 + n]
        if key == "wiggle":
            notes.append(("info", f"wiggle {' '.join(values)} (a moving wall) is not used by the contact analysis"))
        else:  # 'shear dim v' and 'temperature T0' are 3.x wall keywords of the same form
            extra += [key, *values]
        k += 1 + n
    return [w + extra for w in walls], notes


def legacy_1x_message(where, model, tangential, flags, words):
    """The INFO line naming the 3.x meaning of a 1.x positional style and its source."""
    damping, rolling, cohesion = flags
    meaning = (f"dampflag {int(damping) + 2 * int(rolling)} = tangential damping {'on' if damping else 'off'}"
               f"{', rolling friction (cdt)' if rolling else ''}; cohesionflag {int(cohesion)}")
    return (f"{where} ({LEGACY_1X_VERSION} positional form, {meaning}) read as 3.x '{' '.join(words)}' "
            f"({LEGACY_1X_SOURCE})")


LEGACY_1X_MESH_ARGS = 9  # filename walltype scalefactor xoff yoff zoff phix phiy phiz (fix_meshGran.cpp 60-72)


def legacy_1x_mesh(args):
    """The 3.x ``mesh/surface`` words of a 1.x ``fix ID G mesh/gran filename walltype scale xoff yoff zoff phix
    phiy phiz [conveyor vx vy vz]``: ``(words, notes)``, words None if not of that form.

    LIGGGHTS 1.1.7 (``fix_meshGran.cpp`` lines 60-72, ``stl_input.cpp`` lines
    82-84 and 239-242): each vertex is offset, then scaled, then rotated about
    x, then y, then z by the angles in degrees: 3.x ``move``, ``scale``,
    ``rotate axis 1 0 0 angle phix`` ... in that order (the identity ones left out).
    """
    if len(args) < LEGACY_1X_MESH_ARGS or not all(_number(w) for w in args[1:LEGACY_1X_MESH_ARGS]):
        return None, [("warning", "LIGGGHTS 1.x mesh/gran takes 'filename walltype scalefactor xoff yoff zoff phix "
                                  "phiy phiz'; not interpreted")]
    name, wall_type, scale, *rest = args[:LEGACY_1X_MESH_ARGS]
    offset, angles = rest[:3], rest[3:6]
    words = ["file", name, "type", wall_type]
    if any(float(w) != 0.0 for w in offset):
        words += ["move", *offset]
    if float(scale) != 1.0:
        words += ["scale", scale]
    for axis, angle in zip(("1 0 0", "0 1 0", "0 0 1"), angles):
        if float(angle) != 0.0:
            words += ["rotate", "axis", *axis.split(), "angle", angle]
    notes = []
    extra = args[LEGACY_1X_MESH_ARGS:]
    if extra[:1] == ["conveyor"]:
        notes.append(("info", f"conveyor {' '.join(extra[1:4])} (a moving belt) is not used by the contact analysis"))
        extra = extra[4:]
    notes += [("info", f"keyword {w!r} not interpreted") for w in extra]
    return words, notes
