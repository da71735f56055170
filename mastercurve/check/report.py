"""``check``'s report as values: a :class:`ContactReport` per contact, a :class:`CheckReport` per deck.

A row of the report is three values side by side, each built by the step that
knows it: the :class:`~mastercurve.check.contacts.Contact` (what the deck
states), its :class:`~mastercurve.check.evaluate.Evaluation` (what the law
gives) and its :class:`LiggghtsOutcome` (what LIGGGHTS measured, or why not).
:func:`contact_report` composes them; :func:`with_outcome` gives the row with
another outcome.  Nothing is filled in place.  The columns (the fields of
:class:`ContactReport`, in order) are the report's contract: ``--json`` writes
them as they are.
"""

from __future__ import annotations

import math
import time
from contextlib import contextmanager
from dataclasses import asdict, dataclass, field, fields, replace

from ..io.deckmodel import IssueKind
from .contacts import contact_kind

MEASURED = ("ok", "stuck")  # the statuses of a measurement that gave an e (stuck: e at the end of the run)
TIMING_PARTS = ("liggghts_s", "references_s", "replicas_s", "planning_s")  # and rest_s, total_s: CheckReport.timing


class Stopwatch:
    """Where a check's wall time goes: ``with clock("references_s"): ...`` adds to that part (parts never nest).

    :meth:`timing` gives every part of :data:`TIMING_PARTS`, ``concurrent_s`` (the seconds of the other parts
    that ran while LIGGGHTS ran, on another core: :meth:`add_concurrent`), ``rest_s`` (the remainder: reading
    the deck, rendering decks and parsing dumps, ...) and ``total_s`` since the stopwatch was made; the parts
    and ``rest_s`` add up to ``total_s + concurrent_s``.
    """

    def __init__(self):
        self.start = time.perf_counter()
        self.spent = dict.fromkeys(TIMING_PARTS, 0.0)
        self.concurrent = 0.0

    def add_concurrent(self, seconds):
        """Seconds of the parts (counted there too) that ran while LIGGGHTS' process ran."""
        self.concurrent += float(seconds)

    @contextmanager
    def __call__(self, part):
        t = time.perf_counter()
        try:
            yield
        finally:
            self.spent[part] += time.perf_counter() - t

    def add(self, part, seconds):
        self.spent[part] += float(seconds)

    def timing(self):
        total = time.perf_counter() - self.start
        return {**self.spent, "concurrent_s": self.concurrent,
                "rest_s": total - (sum(self.spent.values()) - self.concurrent), "total_s": total}


@contextmanager
def timed(clock, part):
    """``clock(part)``, or nothing when ``clock`` is None."""
    if clock is None:
        yield
    else:
        with clock(part):
            yield


@dataclass(frozen=True)
class LiggghtsOutcome:
    """LIGGGHTS' e of one contact; ``liggghts_scene`` is the registry's scene it was measured on (its name)."""

    e_liggghts: float = math.nan
    liggghts_status: str = "not run"  # "ok", "stuck", "not measured" or "not run"
    liggghts_reason: str = ""
    liggghts_scene: str = ""


NOT_RUN = LiggghtsOutcome()


def outcome_of(measurement, scene):
    """The :class:`LiggghtsOutcome` of a :class:`~mastercurve.check.measure.Measurement` taken on ``scene``."""
    return LiggghtsOutcome(measurement.e, measurement.status, measurement.reason,
                           scene.name if measurement.status in MEASURED else "")


def not_measured(reason, status="not measured"):
    """The :class:`LiggghtsOutcome` of a contact LIGGGHTS did not measure, and why."""
    return LiggghtsOutcome(liggghts_status=status, liggghts_reason=reason)


@dataclass(frozen=True)
class ContactReport:
    """One contact of the deck (SI units); NaN where not computable (``warnings`` say why).

    ``keys`` are the law's parameters as read from the deck (its config keys);
    ``stiffness``, ``damping`` and ``pi`` are the law's own stiffness, dashpot
    and Pi group (units in ``stiffness_label``, ``damping_label``).
    """

    kind: str  # "wall" or "pair"
    contact: str
    types: tuple
    source: str  # the deck lines it stands for: "pair_style gran", or the wall fixes' ids ("zwalls1, zwalls2")
    source_line: int
    model: str
    settings: dict
    limit_force: bool
    radius_m: tuple
    density_kg_per_m3: tuple
    keys: dict
    mass_eff_kg: float
    radius_eff_m: float
    stiffness: float
    damping: float
    stiffness_label: str
    damping_label: str
    pi: float
    impact_speed_m_per_s: float
    gravity_normal_m_per_s2: float
    e_requested: float
    e_exact: float
    e_exact_no_gravity: float
    e_liggghts: float
    liggghts_status: str
    liggghts_reason: str
    liggghts_scene: str  # the registry's scene LIGGGHTS measured it on (contact, mesh_contact, head_on)
    contact_time_s: float
    steps_per_contact: float
    expected_error: float
    dt_stability_limit_s: float
    dt_fraction_rayleigh: float  # dt / t_R, as fix check/timestep/gran computes it (needs youngsModulus)
    dt_fraction_hertz: float  # dt / t_H at a relative speed of twice the impact speed, as that fix
    overlap_max_over_radius: float
    walls: tuple  # wall contacts: the wall/gran fixes (and meshes) of this row
    warnings: tuple
    cohesion: object = None  # a check.cohesion.CohesionTable where the contact has a cohesion model (filled last)

    @property
    def contact_kind(self):
        """One of :data:`mastercurve.models.base.CONTACT_KINDS`: the scene contract's name for this contact."""
        return contact_kind(self.kind, self.walls)


COLUMNS = tuple(f.name for f in fields(ContactReport))


def contact_report(contact, evaluation, outcome=NOT_RUN):
    """The :class:`ContactReport` of a contact, its evaluation and its LIGGGHTS outcome (each column from one)."""
    values = {}
    for part in (contact, evaluation, outcome):
        for f in fields(part):
            if f.name in COLUMNS:
                if f.name in values:
                    raise TypeError(f"column {f.name!r} comes from two parts of the report")
                values[f.name] = getattr(part, f.name)
    return ContactReport(**values)


def with_outcome(report, outcome):
    """``report`` with LIGGGHTS' ``outcome`` in place of its own."""
    return replace(report, **{f.name: getattr(outcome, f.name) for f in fields(outcome)})


@dataclass(frozen=True)
class CheckReport:
    """The whole report of one deck."""

    deck: str
    units: str | None
    timestep_s: float | None
    gravity_m_per_s2: float | None
    impact_speed_m_per_s: float
    impact_speed_source: str
    error_target: float
    contacts: tuple
    issues: tuple
    notes: tuple
    tangential: tuple = ()  # a table over incidence angles per contact with friction
    rolling: tuple = ()  # a rolling table per particle-wall contact with rolling friction (check.rolling)
    timing: dict = field(default_factory=dict)  # seconds per part (Stopwatch.timing): liggghts_s, ..., total_s

    def n_warnings(self):
        """Warnings and uninterpretable items (what ``--strict`` fails on)."""
        return (sum(len(c.warnings) for c in self.contacts) + sum(len(t.warnings) for t in self.tangential)
                + sum(len(t.warnings) for t in self.rolling)
                + sum(len(c.cohesion.warnings) for c in self.contacts if c.cohesion is not None)
                + sum(1 for i in self.issues if i.kind in (IssueKind.WARNING, IssueKind.UNSUPPORTED)))

    def as_dict(self):
        return asdict(self)
