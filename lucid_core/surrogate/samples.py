"""Training samples: seeded candidate points, labelled by the real solver, to and from the lake.

A sample is one solver call P[env, cfg(u)]: robots I in [robots_min, robots_max], a common rate in
[rate_min_mbps, rate_max_mbps] (``[surrogate.samples]``), starts and goals drawn on the nav graph
(``lucid_core.problem.sample_starts_goals``), evaluated by ``lucid_core.problem.evaluate`` with
the wireless planner (wireless CBS + the per-slot RRM validator). Label 1 = not verified (radio
failure with culprit and slot, or no plan within the planner's limits); 0 = verified feasible.
Only wireless-planner rows are training labels: a geometric baseline's "rrm_infeasible" answers
another question (fixed paths) and would blur the target.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from typing import Any, Iterable, Sequence

import numpy as np

from lucid_core.errors import LucidInputError
from lucid_core.surrogate.features import Candidate, SurrogateEnv

LABEL_PLANNERS = ("wcbs", "wecbs")


@dataclass(frozen=True)
class Point:
    """One drawn candidate: robot count, rate (Mbit/s), starts/goals, and the seed that drew them."""

    robots: int
    rate_mbps: float
    starts: tuple[int, ...]
    goals: tuple[int, ...]
    seed: int


def draw_points(graph: Any, samples_cfg: Any, n: int, *, seed: int, d_min_m: float = 0.0) -> list[Point]:
    """``n`` seeded candidate points on ``graph`` (counts and rates uniform in the ranges of
    ``samples_cfg``, the ``[surrogate.samples]`` section).

    Counts the graph cannot hold at ``d_min_m`` are capped to what it can (raises
    ``LucidInputError`` only if it cannot hold ``robots_min``).
    """
    from lucid_core.problem import sample_starts_goals

    if samples_cfg.robots_max < samples_cfg.robots_min:
        raise LucidInputError("surrogate.samples.robots_max", "must be >= robots_min")
    if samples_cfg.rate_max_mbps < samples_cfg.rate_min_mbps:
        raise LucidInputError("surrogate.samples.rate_max_mbps", "must be >= rate_min_mbps")
    rng = np.random.default_rng(seed)
    out: list[Point] = []
    for k in range(n):
        I = int(rng.integers(samples_cfg.robots_min, samples_cfg.robots_max + 1))
        r = float(np.round(rng.uniform(samples_cfg.rate_min_mbps, samples_cfg.rate_max_mbps), 2))
        s = int(rng.integers(0, 2**31 - 1))
        while True:
            try:
                st, go = sample_starts_goals(graph, I, seed=s, d_min_m=d_min_m)
                break
            except LucidInputError:
                if I <= samples_cfg.robots_min:
                    raise
                I -= 1
        out.append(Point(I, r, tuple(st), tuple(go), s))
    return out


def operating_point(cfg: Any, p: Point):
    """cfg(u) of a drawn point under a ``LucidConfig`` (limits from ``cfg.rrm``, motion from ``cfg.nav``)."""
    from lucid_core.problem import OperatingPoint

    return OperatingPoint.from_config(cfg, list(p.starts), list(p.goals), rate_mbps=p.rate_mbps)


def label_points(env: Any, points: Sequence[Point], cfg: Any, *, planner: str | None = None) -> list[tuple[Any, Any]]:
    """Evaluate each point with the real solver; [(OperatingPoint, Evaluation)] in order."""
    from lucid_core.problem import evaluate

    planner = planner or cfg.surrogate.samples.planner
    pc = cfg.planner.model_copy(update={"time_limit_s": min(cfg.planner.time_limit_s, cfg.surrogate.samples.time_limit_s)})
    out = []
    for p in points:
        op = operating_point(cfg, p)
        out.append((op, evaluate(env, op, planner, planner_cfg=pc, rrm_cfg=cfg.rrm)))
    return out


TIMEOUT_REASONS = ("time_limit", "node_limit")
TIMEOUT = "timeout"


def label_of(feasible: bool) -> float:
    return 0.0 if feasible else 1.0


def is_timeout(ev: Any) -> bool:
    """True when the planner stopped on its time/node limit (no verdict on the point)."""
    return (not ev.feasible) and getattr(ev, "planner_reason", None) in TIMEOUT_REASONS


def candidate_from_evaluation(env_id: str, op: Any, ev: Any, sample_id: str | None = None) -> Candidate:
    """A ``Candidate`` from an ``OperatingPoint`` and its ``Evaluation``; a planner time-out gives
    ``label=None`` and ``failure_mode="timeout"`` (not a training label)."""
    to = is_timeout(ev)
    return Candidate(env_id, np.asarray(op.starts), np.asarray(op.goals), np.asarray(op.rates_bps),
                     op.bandwidth_hz, op.rho_max, op.noise_psd, label=None if to else label_of(ev.feasible),
                     sample_id=sample_id, failure_mode=TIMEOUT if to else ev.failure_mode)


def candidate_from_row(row: dict) -> Candidate:
    """A labelled ``Candidate`` from an ``evaluations`` lake row (its id becomes the sample id)."""
    try:
        cfg = json.loads(row["cfg_json"]) if row.get("cfg_json") else {}
        rates = cfg.get("rates_bps") or float(row["rate_mbps"]) * 1e6
        return Candidate(
            env_id=row["env_id"], starts=np.asarray(row["starts"]), goals=np.asarray(row["goals"]),
            rates_bps=rates, bandwidth_hz=float(cfg["bandwidth_hz"]), rho_max=float(cfg["rho_max"]),
            noise_psd=float(cfg["noise_psd"]), label=label_of(bool(row["feasible"])),
            sample_id=row["evaluation_id"], failure_mode=row.get("failure_mode"),
        )
    except (KeyError, TypeError, ValueError, json.JSONDecodeError) as e:
        raise LucidInputError("evaluations", f"row {row.get('evaluation_id')!r} is not a usable sample: {e}") from None


def candidates_from_rows(rows: Iterable[dict], planners: Sequence[str] = LABEL_PLANNERS) -> list[Candidate]:
    """Usable training candidates of lake rows (wireless-planner rows with an env id that are not
    planner time-outs: ``failure_mode`` time_limit/node_limit/timeout)."""
    out = []
    for r in rows:
        if r.get("outcome") == "planner_failed" and r.get("failure_mode") in (*TIMEOUT_REASONS, TIMEOUT):
            continue
        if r.get("planner") in planners and r.get("env_id"):
            out.append(candidate_from_row(r))
    return out


def env_from_lake(lake: Any, env_id: str) -> SurrogateEnv:
    """The ``SurrogateEnv`` of a ``radio_maps`` row (``radio_map_id == env_id``): its tensor blob
    (``gain_db`` [B, ny, nx] dB, or linear ``gain``) and nav-graph blob (``positions``, ``indptr``,
    ``indices``, ``lengths``). Missing row, maps or graph: ``LucidInputError``."""
    row = lake.get("radio_maps", radio_map_id=env_id)
    if row is None:
        raise LucidInputError("env_id", f"no radio_maps row {env_id!r} in the lake")
    if not row.get("nav_graph_uri"):
        raise LucidInputError("nav_graph", f"radio map {env_id!r} has no nav graph")
    maps = lake.read_arrays(row["tensor_uri"], row.get("tensor_sha256"))
    graph = lake.read_arrays(row["nav_graph_uri"], row.get("nav_graph_sha256"))
    params = json.loads(row["params_json"]) if row.get("params_json") else {}
    if "gain_db" in maps:
        g = maps["gain_db"]
    elif "path_gain_db" in maps:
        g = maps["path_gain_db"]
    elif "gain" in maps:
        g = 10.0 * np.log10(np.maximum(maps["gain"], 1e-30))
    else:
        raise LucidInputError("radio_maps", f"blob of {env_id!r} holds none of gain_db/path_gain_db/gain")
    origin = maps.get("origin_m", params.get("origin_m", (0.0, 0.0)))
    cell = float(row.get("cell_size_m") or params.get("cell_size_m"))
    return SurrogateEnv(env_id, np.asarray(g), (float(origin[0]), float(origin[1])), cell,
                        graph["positions"], graph["indptr"], graph["indices"], graph["lengths"])
