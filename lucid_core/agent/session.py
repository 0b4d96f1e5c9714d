"""A multi-turn agent session: request -> guarded intent -> operating-point search -> new state.

The session carries the ``OperatingState`` between turns. Each turn's search calls
``evaluate_point(scene, robots, rate_mbps, reroute)`` supplied by the caller (the CLI binds it to
``lucid_core.problem.evaluate`` on a twin; tests bind it to a synthetic model), so this module
never touches a solver, a scene or a file itself.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from typing import Any, Callable, Optional

from lucid_core.agent.base import IntentParser
from lucid_core.agent.guards import PhysicalLimits, Verdict, interpret
from lucid_core.agent.state import OperatingState

ScenePointEvaluator = Callable[[str, int, float, bool], Any]


@dataclass
class Turn:
    """One request and what came of it."""

    request: str
    state_before: OperatingState
    verdict: Verdict
    result: Any = None                      # lucid_core.problem.search.SearchResult
    state_after: Optional[OperatingState] = None
    runtime_s: float = 0.0
    notes: list[str] = field(default_factory=list)
    confirmed: bool = False                 # a 'confirm' verdict the operator approved

    def to_dict(self) -> dict[str, Any]:
        return {"request": self.request, "state_before": self.state_before.model_dump(),
                "intent": self.verdict.to_json_dict(),
                "search": self.result.to_dict() if self.result is not None else None,
                "state_after": self.state_after.model_dump() if self.state_after else None,
                "confirmed": self.confirmed, "runtime_s": self.runtime_s}


class AgentSession:
    """Carries the operating state across requests."""

    def __init__(self, parser: IntentParser, limits: PhysicalLimits, state: OperatingState, *,
                 max_chars: int = 4000, repair: bool = True, screen: Any = None, screen_threshold: float = 0.5):
        self.parser, self.limits, self.state = parser, limits, state
        self.max_chars, self.repair = max_chars, repair
        self.screen, self.screen_threshold = screen, screen_threshold
        self.turns: list[Turn] = []

    def parse(self, text: str) -> Verdict:
        return interpret(text, self.state, self.parser, self.limits, max_chars=self.max_chars, repair=self.repair)

    def handle(self, text: str, evaluate_point: Optional[ScenePointEvaluator],
               confirm: Optional[Callable[[Verdict], bool]] = None) -> Turn:
        """Parse and guard ``text``; if accepted and an evaluator is given, search and move the state.

        A ``confirm`` verdict (suspected injection ignored, the legitimate rest guarded) is
        searched only when ``confirm(verdict)`` returns True (the operator said yes); without a
        ``confirm`` callback it is never searched."""
        from lucid_core.problem.search import search

        t0 = time.perf_counter()
        v = self.parse(text)
        turn = Turn(text, self.state, v)
        go = v.status == "accepted" or (v.status == "confirm" and confirm is not None and bool(confirm(v)))
        turn.confirmed = v.status == "confirm" and go
        if go and evaluate_point is not None:
            assert v.guarded is not None and v.intent is not None
            st = v.guarded.search_state()
            scene = v.intent.scene or self.state.scene
            reroute = st.reroute_allowed
            res = search(st, lambda n, r: evaluate_point(scene, n, r, reroute), self.screen,
                         screen_threshold=self.screen_threshold)
            turn.result = res
            if res.feasible:
                self.state = self.state.moved(robots=res.robots, rate_mbps=res.rate_mbps, scene=scene)
            elif v.intent.scene:
                self.state = self.state.moved(scene=scene)
        turn.state_after = self.state
        turn.runtime_s = time.perf_counter() - t0
        self.turns.append(turn)
        return turn
