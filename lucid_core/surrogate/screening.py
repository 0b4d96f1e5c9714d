"""Screening the operating-point search with FastConfigNet (paper Sec. IV, "Integration").

The search (``lucid_core.problem.search``) asks ``screen([(robots, rate_mbps), ...])`` for each
candidate's predicted *feasibility* probability, sends the best candidate whose probability
reaches the threshold to the solver first, and still lets the deterministic validator decide:
screening reorders solver calls, it never replaces a verdict.

``make_screen`` is the safe entry: no champion, an unreachable tracking store, a twin without a
nav graph or radio maps of another grid give ``(None, reason)`` -- the search then runs without
screening -- and a candidate the model cannot featurize scores 0 (never sent first), so a broken
surrogate can slow the search down to its unscreened cost but never crash it.
"""

from __future__ import annotations

import logging
import time
from typing import Any, Callable, Sequence

import numpy as np

from lucid_core.errors import LucidInputError
from lucid_core.surrogate.features import Candidate, SurrogateEnv, featurize
from lucid_core.surrogate.model import FastConfigNet

log = logging.getLogger(__name__)

MakeCandidate = Callable[[int, float], Candidate]


class Screener:
    """``screener(points) -> feasibility probabilities`` for (robots, rate_mbps) points on one env.

    ``make_candidate(robots, rate_mbps)`` must build the same cfg(u) (starts, goals, limits) the
    search's ``evaluate_point`` will solve, so the model scores what the solver will be asked.
    """

    def __init__(self, net: FastConfigNet, env: SurrogateEnv, make_candidate: MakeCandidate, *,
                 version: str | None = None):
        self.net = net.eval()
        self.env = env
        self.make_candidate = make_candidate
        self.version = version
        self.calls = 0
        self.scored = 0
        self.seconds = 0.0
        self.last_error: str | None = None

    def __call__(self, points: Sequence[tuple[int, float]]) -> list[float]:
        t0 = time.perf_counter()
        self.calls += 1
        out = np.zeros(len(points))
        feats, where = [], []
        for k, (n, r) in enumerate(points):
            try:
                feats.append(featurize(self.env, self.make_candidate(int(n), float(r))))
                where.append(k)
            except LucidInputError as e:  # e.g. more robots than the graph holds: score 0
                self.last_error = str(e)
        if feats:
            out[where] = 1.0 - self.net.predict_failure(feats)
        self.scored += len(points)
        self.seconds += time.perf_counter() - t0
        return out.tolist()

    def rank(self, points: Sequence[tuple[int, float]]) -> list[tuple[int, float, float]]:
        """(robots, rate_mbps, p_feasible) sorted by predicted feasibility, most likely first."""
        p = self(points)
        return sorted(((int(n), float(r), float(q)) for (n, r), q in zip(points, p)), key=lambda t: -t[2])


def candidate_factory(env_id: str, starts_goals: Callable[[int], tuple[Sequence[int], Sequence[int]]],
                      *, bandwidth_hz: float, rho_max: float, noise_psd: float) -> MakeCandidate:
    """A ``make_candidate`` from a function giving the (starts, goals) used for ``n`` robots."""

    def make(n: int, rate_mbps: float) -> Candidate:
        s, g = starts_goals(n)
        return Candidate(env_id, np.asarray(s), np.asarray(g), rate_mbps * 1e6, bandwidth_hz, rho_max, noise_psd)

    return make


def make_screen(cfg: Any, env: SurrogateEnv | Callable[[], SurrogateEnv], make_candidate: MakeCandidate,
                *, model: FastConfigNet | None = None) -> tuple[Screener | None, str]:
    """The search's ``screen`` hook from the registry champion (or ``model``), or (None, why not).

    ``env`` may be a thunk so that building it (which validates maps against the graph) is
    covered by the same never-raise guarantee.
    """
    scfg, mcfg = cfg.surrogate, cfg.mlflow
    if not scfg.screening:
        return None, "screening disabled (surrogate.screening = false)"
    version = None
    try:
        e = env() if callable(env) else env
    except LucidInputError as err:
        return None, f"no screening: {err}"
    if model is None:
        try:
            from lucid_core.surrogate.registry import load_registered

            reg = load_registered(mcfg)
        except Exception as err:  # tracking store down, corrupt artefact, ...: degrade, never crash
            log.warning("FastConfigNet unavailable: %s", err)
            return None, f"no screening: cannot load models:/{mcfg.model_name}@{mcfg.alias} ({type(err).__name__}: {err})"
        if reg is None:
            return None, f"no screening: no {mcfg.alias!r} model registered as {mcfg.model_name!r} yet"
        model, version = reg.net, reg.version
    s = Screener(model, e, make_candidate, version=version)
    return s, f"screening with {mcfg.model_name} v{version or 'local'} (threshold {scfg.threshold})"
