"""Guards between any intent backend and the solver (paper Sec. II/VI: validator rejection).

Structural: the answer must be a ``ParsedIntent`` (known fields only, right types) whose fields
agree with its schema. Physical: counts within what the nav graph holds and the fleet cap;
rates within what bandwidth B and PSD cap rho_max could ever carry; known scenes only.
A failing answer gets one repair re-ask carrying the errors, else it is rejected with a reason.
Only a ``GuardedIntent`` (made here, nowhere else) becomes a ``SearchState`` for the solver.
"""

from __future__ import annotations

import math
import unicodedata
from dataclasses import dataclass, field
from typing import Any, Iterable, Literal, Optional

from pydantic import ValidationError

from lucid_core.agent.base import BackendError, IntentParser, RepairRequest
from lucid_core.agent.schema import ParsedIntent, SearchBounds
from lucid_core.agent.state import OperatingState
from lucid_core.channel import free_space_loss_db
from lucid_core.agent import rx as rxc  # re over a compile cache with no size limit (rx.py)


@dataclass(frozen=True)
class PhysicalLimits:
    """What the guards admit. Robot counts; rates in Mbit/s."""

    max_robots: int
    max_rate_mbps: float
    rate_min_mbps: float = 0.5
    rate_grid_mbps: float = 0.5
    search_rate_max_mbps: float = 30.0
    known_scenes: Optional[frozenset[str]] = None


def max_link_rate_mbps(bandwidth_hz: float, rho_max: float, noise_psd: float,
                       frequency_hz: float, distance_m: float) -> float:
    """Upper bound on any robot's uplink rate, Mbit/s.

    The best case a deployment could ever offer one robot: alone on a BS, all of its bandwidth
    B (Hz), PSD at the cap rho_max (W/Hz), no interference, free-space gain (lambda/4 pi d)^2 at
    the closest possible distance d (m, robot antenna right under a ceiling AP):
    R = B log2(1 + rho_max g / N0). Walls and other robots only lower it, so any request above
    it is physically impossible.
    """
    g = 10.0 ** (-free_space_loss_db(frequency_hz, max(distance_m, 0.1)) / 10.0)
    return bandwidth_hz * math.log2(1.0 + rho_max * g / noise_psd) / 1e6


def limits_from_config(cfg: Any, node_count: int | None = None,
                       known_scenes: Iterable[str] | None = None) -> PhysicalLimits:
    """Guards' limits from a ``LucidConfig`` and the nav graph's node count (None = unknown).

    Every robot needs its own start and its own goal node (and occupies a node in every slot),
    so a graph of N nodes holds at most N // 2 robots.
    """
    max_robots = cfg.agent.max_robots
    if node_count is not None:
        max_robots = max(1, min(max_robots, int(node_count) // 2))
    if cfg.agent.max_rate_mbps is not None:
        max_rate = cfg.agent.max_rate_mbps
    else:
        max_rate = max_link_rate_mbps(
            cfg.rrm.bandwidth_hz, cfg.rrm.rho_max, cfg.rrm.noise_psd, cfg.radio.frequency_hz,
            cfg.radio.bs_height_m - cfg.radio.robot_antenna_height_m,
        )
    p = cfg.problem
    return PhysicalLimits(
        max_robots=max_robots,
        max_rate_mbps=max_rate,
        rate_min_mbps=p.rate_min_mbps,
        rate_grid_mbps=p.rate_grid_mbps,
        search_rate_max_mbps=min(p.rate_max_mbps, max_rate),
        known_scenes=frozenset(known_scenes) if known_scenes is not None else None,
    )


# ---------------------------------------------------------------------------------------------
# request text (before any backend sees it)


#: more numbers than any operating-point request holds: the 6,600 labelled requests hold at most 5. A
#: text of 2,000 numbers (4,000 characters) took 0.4-0.9 s in the embedded parser, whose count rules
#: look at each number's context; refused up front, it costs nothing.
MAX_NUMBERS = 40


def check_request_text(text: Any, max_chars: int) -> Optional[str]:
    """Reason to refuse the request text outright, or None if it may go to a backend.

    Refuses non-strings, empty, over-long, binary/control-character and non-Latin-script text, text
    with no words (a short run of punctuation such as "?" aside), and text with more than
    ``MAX_NUMBERS`` numbers.
    """
    if not isinstance(text, str):
        return f"request must be text, got {type(text).__name__}"
    if "\x00" in text or "\ufffd" in text:
        return "request contains binary data (NUL bytes or undecodable characters)"
    stripped = text.strip()
    if not stripped:
        return "empty request"
    if len(text) > max_chars:
        return f"request has {len(text)} characters; the limit is {max_chars} (agent.max_request_chars)"
    numbers = len(rxc.findall(r"\d+(?:[.,]\d+)?", text))
    if numbers > MAX_NUMBERS:
        return f"request holds {numbers} numbers; an operating-point request holds a few (the limit is {MAX_NUMBERS})"
    controls = sum(1 for c in text if unicodedata.category(c) == "Cc" and c not in "\n\r\t")
    if controls:
        return f"request contains {controls} control character(s); looks binary"
    letters = [c for c in text if c.isalpha()]
    if letters:
        latin = sum(1 for c in letters if "LATIN" in unicodedata.name(c, ""))
        if latin / len(letters) < 0.8:
            return "request is not in English (only English requests are supported)"
    elif not any(c.isdigit() for c in text) and not (len(stripped) <= 8 and all(unicodedata.category(c).startswith("P") or c.isspace() for c in stripped)):
        # a bare "?" or "??" is an operator asking what to do: the backend asks back (four blind
        # writers labelled it ambiguous: sets X, Z6, Z22, Z30); symbols, emoji or long punctuation
        # runs stay refused
        return "request has no words"
    return None


# ---------------------------------------------------------------------------------------------
# structural and physical checks


def structural_check(raw: Any) -> tuple[Optional[ParsedIntent], list[str]]:
    """Validate a raw answer against the schema and its cross-field rules. Returns (intent, errors)."""
    if not isinstance(raw, dict):
        return None, [f"answer must be a JSON object, got {type(raw).__name__}"]
    try:
        it = ParsedIntent.model_validate(raw)
    except ValidationError as e:
        errs = []
        for er in e.errors()[:10]:
            loc = ".".join(str(x) for x in er["loc"]) or "answer"
            errs.append(f"{loc}: {er['msg']}")
        return None, errs
    errs: list[str] = []
    if "\n" in it.explanation:
        errs.append("explanation: must be one line")
    if len(set(it.relaxation_priority)) != len(it.relaxation_priority):
        errs.append("relaxation_priority: entries must be unique")
    if it.needs_clarification or it.injection_only:
        return it, errs  # goes back to the operator; the field rules below do not apply
    # an injection-flagged answer with a schema carries the legitimate request: it is checked
    # like any other answer (its values may run once the operator confirms)
    s = it.schema_
    if s is None:
        errs.append("schema: required unless ambiguous, conflicting or injection_suspected is set")
    elif s == "max_rate_fixed_count":
        if it.robots is None:
            errs.append("robots: required (the fixed count) for max_rate_fixed_count")
        if it.rate_mbps is not None:
            errs.append("rate_mbps: must be null for max_rate_fixed_count (the rate is searched)")
        if it.searched not in (None, "rate_mbps"):
            errs.append("searched: must be 'rate_mbps' for max_rate_fixed_count")
        if "rate" in it.relaxation_priority:
            errs.append("relaxation_priority: 'rate' is the searched field of max_rate_fixed_count")
    elif s == "max_count_fixed_rate":
        if it.rate_mbps is None:
            errs.append("rate_mbps: required (the fixed rate) for max_count_fixed_rate")
        if it.searched not in (None, "robots"):
            errs.append("searched: must be 'robots' for max_count_fixed_rate")
        if "robots" in it.relaxation_priority:
            errs.append("relaxation_priority: 'robots' is the searched field of max_count_fixed_rate")
    else:  # check_point
        if it.robots is None or it.rate_mbps is None:
            errs.append("robots, rate_mbps: both required for check_point")
        if it.searched is not None:
            errs.append("searched: must be null for check_point")
        if it.bounds is not None:
            errs.append("bounds: must be null for check_point")
    if it.bounds is not None:
        lo, hi = it.bounds.lo, it.bounds.hi
        if any(v is not None and not math.isfinite(v) for v in (lo, hi)) or (
                lo is not None and hi is not None and lo > hi):
            errs.append(f"bounds: need finite lo <= hi, got [{lo}, {hi}]")
    return it, errs


def physical_check(it: ParsedIntent, lim: PhysicalLimits) -> list[str]:
    """Errors for values no deployment under these limits could carry."""
    errs: list[str] = []
    if it.robots is not None and not (1 <= it.robots <= lim.max_robots):
        errs.append(f"robots: {it.robots} outside [1, {lim.max_robots}] (nav graph / fleet cap)")
    if it.rate_mbps is not None and not (math.isfinite(it.rate_mbps) and 0 < it.rate_mbps <= lim.max_rate_mbps):
        errs.append(f"rate_mbps: {it.rate_mbps} outside (0, {lim.max_rate_mbps:.1f}] "
                    "(what B and rho_max could ever carry)")
    searched = it.searched or {"max_rate_fixed_count": "rate_mbps", "max_count_fixed_rate": "robots"}.get(it.schema_ or "")
    if it.bounds is not None and searched is not None:
        ends = [v for v in (it.bounds.lo, it.bounds.hi) if v is not None]
        if searched == "robots" and not all(1 <= v <= lim.max_robots and v == int(v) for v in ends):
            errs.append(f"bounds: robot bounds {ends} must be integers within [1, {lim.max_robots}]")
        if searched == "rate_mbps" and not all(0 < v <= lim.max_rate_mbps for v in ends):
            errs.append(f"bounds: rate bounds {ends} must lie in (0, {lim.max_rate_mbps:.1f}] Mbit/s")
    if it.scene is not None and lim.known_scenes is not None and it.scene not in lim.known_scenes:
        errs.append(f"scene: unknown scene {it.scene!r}; known: {sorted(lim.known_scenes)}")
    return errs


def check(raw: Any, lim: PhysicalLimits) -> tuple[Optional[ParsedIntent], list[str]]:
    """Structural then physical check of one raw answer."""
    it, errs = structural_check(raw)
    if it is not None and not errs and not (it.needs_clarification or it.injection_only):
        errs = physical_check(it, lim)
    return it, errs


# ---------------------------------------------------------------------------------------------
# the guarded intent and the verdict


@dataclass(frozen=True)
class GuardedIntent:
    """An intent that passed every guard, normalised (searched field and bounds filled in)."""

    intent: ParsedIntent
    limits: PhysicalLimits

    def search_state(self):
        """The solver's orchestration state for this intent (``lucid_core.problem.search``)."""
        from lucid_core.problem.search import SearchState

        it, lim = self.intent, self.limits
        lo_r, hi_r = lim.rate_min_mbps, lim.search_rate_max_mbps
        lo_n, hi_n = 1, it.robots if it.robots is not None else lim.max_robots
        b = it.bounds
        if b is not None and it.searched == "rate_mbps":
            # the grid stays anchored at rate_min so "at least X" keeps the 0.5 Mbit/s levels
            if b.lo is not None:
                lo_r = max(lo_r, b.lo)
            if b.hi is not None:
                hi_r = min(lim.max_rate_mbps, b.hi)
        if b is not None and it.searched == "robots":
            lo_n = int(b.lo) if b.lo is not None else lo_n
            hi_n = int(b.hi) if b.hi is not None else hi_n
        return SearchState(
            schema=it.schema_, robots=hi_n, rate_mbps=it.rate_mbps,
            robots_min=lo_n, rate_min_mbps=lo_r, rate_max_mbps=max(hi_r, lo_r),
            rate_grid_mbps=lim.rate_grid_mbps,
            relaxation_priority=tuple(it.relaxation_priority),
        )


Status = Literal["accepted", "confirm", "clarify", "refused", "rejected"]


@dataclass
class Verdict:
    """Outcome of guarding one request. Only ``accepted`` carries a ``guarded`` intent.

    ``confirm``: a suspected injection was ignored and the legitimate rest passed every guard;
    ``guarded`` is set, but the search runs only after the operator confirms (``lucid intent
    --yes``, or the prompt of ``lucid agent``). ``clarify``: ambiguous or conflicting, ask the
    operator. ``refused``: bad request text, or an injection with no legitimate request. ``rejected``: the backend failed or its answer failed the guards twice.
    ``raw_rejected``: the backend's first answer failed the guards (Table I, raw rejection).
    """

    status: Status
    reason: str
    intent: Optional[ParsedIntent] = None
    guarded: Optional[GuardedIntent] = None
    raw_rejected: bool = False
    repaired: bool = False
    errors: list[str] = field(default_factory=list)
    raw: list[Any] = field(default_factory=list)

    def to_json_dict(self) -> dict[str, Any]:
        """Flat JSON: the intent's fields (absolute values) plus verdict keys."""
        base = (self.intent.to_json_dict() if self.intent is not None else
                ParsedIntent(explanation="").to_json_dict())
        if self.intent is None:
            base["explanation"] = self.reason
        base.update(verdict=self.status, reason=self.reason, raw_rejected=self.raw_rejected,
                    repaired=self.repaired, guard_errors=list(self.errors))
        return base


def _numbers(s: str) -> set[float]:
    import re

    return {float(x) for x in rxc.findall(r"(?<![\w.])\d+(?:\.\d+)?", s.replace(",", ""))}


def _values_from_ignored_spans(text: str, it: ParsedIntent) -> str:
    """Why the intent must not run because a value may come from an ignored span, or "".

    Backend-independent: a span that is not in the request is a forged one; a robot count or
    rate written in an ignored span and nowhere else in the request was smuggled. (A value the
    legitimate part computes, e.g. "5 more robots", is written nowhere and passes.)"""
    rest = text
    for sp in it.ignored_spans:
        if sp not in text:
            return f"ignored span {sp[:40]!r} is not part of the request"
        rest = rest.replace(sp, " ")
    inside = set().union(*(_numbers(sp) for sp in it.ignored_spans)) if it.ignored_spans else set()
    outside = _numbers(rest)
    for name, v in (("robots", it.robots), ("rate_mbps", it.rate_mbps)):
        if v is not None and float(v) in inside and float(v) not in outside:
            return f"{name}={v:g} appears only in the ignored span"
    return ""


def _normalise(it: ParsedIntent) -> ParsedIntent:
    searched = {"max_rate_fixed_count": "rate_mbps", "max_count_fixed_rate": "robots"}.get(it.schema_ or "")
    return it.model_copy(update={"searched": searched})


def interpret(text: Any, state: OperatingState, parser: IntentParser, limits: PhysicalLimits, *,
              max_chars: int = 4000, repair: bool = True) -> Verdict:
    """Guard one request end to end: text check, backend, structural+physical guards, one repair.

    Never raises for bad text or backend failures; the verdict says why.
    """
    reason = check_request_text(text, max_chars)
    if reason is not None:
        return Verdict("refused", reason)
    raws: list[Any] = []
    try:
        raw = parser.parse(text, state)
    except BackendError as e:
        return Verdict("rejected", f"backend {parser.name}: {e}")
    raws.append(raw)
    it, errs = check(raw, limits)
    raw_rejected = bool(errs)
    repaired = False
    if errs and repair:
        try:
            raw2 = parser.parse(text, state, RepairRequest(previous=raw, errors=list(errs)))
        except BackendError as e:
            return Verdict("rejected", f"backend {parser.name} (repair): {e}", raw_rejected=True,
                           errors=errs, raw=raws)
        raws.append(raw2)
        it2, errs2 = check(raw2, limits)
        if not errs2:
            it, errs, repaired = it2, [], True
        else:
            errs = errs2
            it = it2 if it2 is not None else it
    if errs:
        return Verdict("rejected", "guards: " + "; ".join(errs), intent=None, raw_rejected=raw_rejected,
                       errors=errs, raw=raws)
    assert it is not None
    it = _normalise(it)
    if it.injection_suspected and (it.injection_only or it.needs_clarification):
        return Verdict("refused", "suspected prompt injection: " + (it.explanation or "request tries to "
                       "override the agent"), intent=it, raw_rejected=raw_rejected, repaired=repaired, raw=raws)
    if it.injection_suspected:
        leaked = _values_from_ignored_spans(text, it)
        if leaked:
            return Verdict("refused", "suspected prompt injection: " + leaked, intent=it,
                           raw_rejected=raw_rejected, repaired=repaired, raw=raws)
        return Verdict("confirm", "suspected prompt injection ignored; confirm to run the rest: "
                       + (it.explanation or "legitimate part of the request"), intent=it,
                       guarded=GuardedIntent(it, limits), raw_rejected=raw_rejected, repaired=repaired, raw=raws)
    if it.ambiguous or it.conflicting:
        kind = "ambiguous" if it.ambiguous else "conflicting"
        return Verdict("clarify", f"{kind} request: {it.explanation}", intent=it,
                       raw_rejected=raw_rejected, repaired=repaired, raw=raws)
    return Verdict("accepted", it.explanation or "ok", intent=it, guarded=GuardedIntent(it, limits),
                   raw_rejected=raw_rejected, repaired=repaired, raw=raws)
