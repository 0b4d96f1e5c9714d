"""The paper's multi-phase scenario (Sec. VI, Fig. 3): the agent reads one request a phase, LUCID
searches the operating point, and LUCID and both baselines are executed closed loop.

Per phase:

1. A scene-edit phase first replaces the physical scene (``edited_twin.derive_edited_twin``: real
   edit of the source stage, convert, ray-trace, all cached) and moves the agent's state to it:
   the digital twin knows the warehouse changed before the operator's request is read.
2. The agent (``AgentSession``) parses the request against the carried state (count, rate,
   scene), the guards check it, and the operating-point search (``lucid_core.problem.search``)
   evaluates points with wireless CBS + the RRM validator on the current twin.
3. Three designs are executed by ``lucid_core.eval.compare.run_trial`` (plan, then slot-by-slot
   execution with the per-slot RRM, the paper's metrics) from the starts and goals the search
   verified:

   * ``lucid``: wireless CBS at the chosen point, on the current twin;
   * ``separated`` (Separated TP/RRM): CBS then per-slot RRM, at the point LUCID chose in that phase
     ("assigned identically to those used by LUCID in each phase");
   * ``fixed`` (Fixed UE/QoS): 10 robots at 15 Mbit/s in every phase, planned as a conventional
     system plans, CBS then RRM (``FIXED_DESIGN``).

How the baselines' missing scene update is modelled: they have no digital twin to refresh, so
from the first edit on they keep planning on the *original* twin's map (its nav graph, its starts
and goals) while the robots move and transmit in the *edited* warehouse: their plan is executed
with the edited twin's channel, |h|^2 of the new radio map sampled at the old plan's positions.
Separated TP/RRM also keeps its operating point in the edit phase itself (it is the point LUCID
chose on the old twin; nothing tells it the scene changed); in later phases it follows LUCID's
new choice again, as the operator's new request reaches every design. The old paths may cross a
moved rack: the execution model checks radio and robot-robot spacing only, not the new shelves.

When LUCID's search finds no feasible point, the state does not move and every design runs at the
state's point (``search_feasible`` = False in its rows).
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field
from typing import Any, Callable, Optional, Sequence

import numpy as np

from lucid_core.eval.phases.requests import PhaseRequest

DESIGNS = ("lucid", "separated", "fixed")
FIXED_ROBOTS, FIXED_RATE_MBPS = 10, 15.0
FIXED_DESIGN = "separated"  # the planner of the Fixed UE/QoS baseline: conventional CBS, then RRM
ROMAN = ("I", "II", "III", "IV", "V", "VI", "VII", "VIII", "IX", "X", "XI", "XII", "XIII", "XIV", "XV", "XVI",
         "XVII", "XVIII", "XIX", "XX")
SOURCE = "multi_phase"


@dataclass
class PhaseRun:
    """What ``run_phases`` returns. rows: one ``phases`` row per phase x design; turns: one
    ``phase_turns`` row per phase (the transcript); intents: the ``intents`` rows; scenes:
    {scene name: radio-map id} (the base twin first)."""

    run_id: str
    radio_map_id: str
    rows: list[dict] = field(default_factory=list)
    turns: list[dict] = field(default_factory=list)
    intents: list[dict] = field(default_factory=list)
    scenes: dict[str, str] = field(default_factory=dict)
    twin_ids: list[str] = field(default_factory=list)
    figure: Any = None
    runtime_s: float = 0.0


def run_id_of(radio_map_id: str, requests: Sequence[PhaseRequest], cfg: Any) -> str:
    """Content key of a scenario: the base radio map, the requests (with their edits) and every
    config section that shapes the result. A rerun of the same scenario has the same id."""
    from lucid_core.lake import content_hash

    # cache folders are where results are kept, not what they are: two lakes give the same id
    scene = cfg.scene.model_dump(mode="json", exclude={"tag_cache_dir", "vlm_api_key"})
    radio = cfg.radio.model_dump(mode="json", exclude={"drjit_cache_dir"})
    return content_hash("multi_phase", radio_map_id, [r.to_dict() for r in requests], cfg.agent.backend,
                        cfg.agent.model, cfg.problem, cfg.planner, cfg.rrm, cfg.nav, cfg.eval, scene, radio,
                        length=32)


def _num(v: Any) -> Optional[float]:
    return None if v is None or (isinstance(v, float) and not math.isfinite(v)) else float(v)


def _gains_at(env: Any, positions: np.ndarray) -> np.ndarray:
    return np.ascontiguousarray(env.channel.gains(np.asarray(positions, float)), dtype=np.float64)


def _design_row(run_id: str, k: int, text: str, design: str, scene: str, exec_rid: str, plan_rid: str,
                verdict: dict, point: tuple[int, float], feasible: bool, tr: Any) -> dict:
    m = tr.metrics
    return {"run_id": run_id, "phase": k, "phase_label": ROMAN[k - 1], "request": text, "design": design,
            "scene": scene, "radio_map_id": exec_rid, "plan_radio_map_id": plan_rid,
            "schema": verdict.get("schema"),
            # what the operator fixed; the quantity the search is to find is not "requested" (for
            # max_count_fixed_rate the intent's count is only the search's upper bound)
            "requested_robots": None if verdict.get("searched") == "robots" else verdict.get("robots"),
            "requested_rate_mbps": None if verdict.get("searched") == "rate_mbps" else _num(verdict.get("rate_mbps")),
            "chosen_robots": int(point[0]),
            "chosen_rate_mbps": float(point[1]), "search_feasible": bool(feasible), "committed": len(tr.committed),
            "outcome": tr.outcome, "goal_ratio": _num(m.get("goal_reaching_ratio_requested")),
            "job_throughput": _num(m.get("qos_job_throughput")),
            "service_throughput_mbps": _num(m.get("qos_service_throughput_mbps")),
            "rrm_failure_rate": _num(m.get("rrm_failure_rate")),
            "transmit_power_dbm": _num(m.get("transmit_power_dbm")), "trial_id": tr.trial_id}


def run_phases(cfg: Any, twin: str, requests: Sequence[PhaseRequest], *, derived: Optional[dict[int, str]] = None,
               progress: Optional[Callable[[str], None]] = None, record: bool = True,
               field_name: str = "--twin") -> PhaseRun:
    """Run every phase of ``requests`` on the twin ``twin`` (a name, twin or radio-map id or unique
    prefix; ``LucidInputError(field_name)`` when the lake does not know it; or
    ``grid:PATH.map[@crop]``, a MovingAI map with the analytic channel, without edits) as the module
    docstring says. ``derived``: {phase index (0-based): radio-map id} of edited twins already
    built (the flow builds them as cached tasks); the others are derived here. ``progress(text)``
    is called before each step. ``record``: upsert the ``phases``, ``phase_turns`` and ``intents``
    rows (the search's ``evaluations`` are registered as it runs, as the agent registers them)."""
    from lucid_core.agent import OperatingState, limits_from_config, make_parser
    from lucid_core.agent.scenes import GRID, SceneSet
    from lucid_core.errors import LucidInputError
    from lucid_core.agent.session import AgentSession
    from lucid_core.eval.compare import node_gains_of, run_trial
    from lucid_core.eval.phases.edited_twin import derive_edited_twin
    from lucid_core.lake import Lake, dumps, intent_record
    from lucid_core.lake.names import resolve_radio_map

    t0 = time.perf_counter()
    say = progress or (lambda s: None)
    lake = Lake.from_config(cfg)
    grid = str(twin).startswith(GRID)
    if grid:  # a MovingAI map with the analytic channel: no twin, so no scene edit (fast checks)
        if any(r.edits for r in requests):
            raise LucidInputError("--requests", "a scene edit needs a twin in the lake, not a grid map")
        base = {"radio_map_id": str(twin), "twin_id": None}
    else:
        base = resolve_radio_map(lake, twin, field_name)
    rid0 = base["radio_map_id"]
    run = PhaseRun(run_id_of(rid0, requests, cfg), rid0)

    def twin_name(row: dict) -> str:
        t = lake.get("twins", twin_id=row["twin_id"]) if row.get("twin_id") else None
        return (t or {}).get("name") or ("grid" if grid else row["radio_map_id"][:12])

    # the scenes of the scenario: the base twin, then one edited twin per edit phase (cumulative)
    names = [twin_name(base)]
    specs = {names[0]: rid0}
    phase_scene: list[str] = []
    edits_so_far: list = []
    for i, req in enumerate(requests):
        if req.edits:
            edits_so_far += list(req.edits)
            if derived and i in derived:
                row = resolve_radio_map(lake, derived[i], "derived")
            else:
                row = derive_edited_twin(cfg, lake, base, edits_so_far, say=say)
            nm = twin_name(row)
            if nm in specs and specs[nm] != row["radio_map_id"]:
                nm = f"{nm}_{row['radio_map_id'][:6]}"
            specs[nm] = row["radio_map_id"]
        phase_scene.append(list(specs)[-1])
    run.scenes = dict(specs)
    run.twin_ids = [] if grid else sorted({r["twin_id"] for r in (lake.get("radio_maps", radio_map_id=x)
                                                                for x in specs.values()) if r and r.get("twin_id")})

    sc = SceneSet(cfg, specs, field=field_name, source=SOURCE)
    lim = limits_from_config(cfg, sc.node_count(), sc.names)
    session = AgentSession(make_parser(cfg.agent), lim, OperatingState(
        robots=cfg.problem.robots, rate_mbps=cfg.problem.rate_mbps, scene=names[0]),
        max_chars=cfg.agent.max_request_chars, repair=cfg.agent.repair)
    sc.prime(lim.max_robots)
    evaluate = sc.evaluator()
    seed = int(cfg.problem.seed)
    base_env = sc.environment(names[0])
    sep_point: Optional[tuple[int, float]] = None

    for i, req in enumerate(requests):
        k = i + 1
        scene = phase_scene[i]
        if req.edits:  # the warehouse changed: the twin is refreshed before the request is read
            session.state = session.state.moved(scene=scene)
        text = req.text.replace("{scene}", scene)
        say(f"phase {ROMAN[i]}: agent + search")
        turn = session.handle(text, evaluate)
        v = turn.verdict.to_json_dict()
        irow = intent_record(text, turn.state_before.model_dump(), v, status=turn.verdict.status,
                             reason=turn.verdict.reason, backend=cfg.agent.backend, model=cfg.agent.model)
        run.intents.append(irow)
        res = turn.result
        st = turn.state_after
        feasible = bool(res is not None and res.feasible)
        lucid_point = (int(res.robots), float(res.rate_mbps)) if feasible else (int(st.robots), float(st.rate_mbps))
        lucid_scene = st.scene if st.scene in specs else scene
        env = sc.environment(lucid_scene)
        edited = scene != names[0]
        # the baselines' view: the original map, executed in the current warehouse (module docstring)
        G_exec = _gains_at(sc.environment(scene), base_env.graph.positions) if edited else node_gains_of(base_env)
        sep_point = sep_point if (req.edits and sep_point is not None) else lucid_point
        plan = [("lucid", "lucid", lucid_point, env, lucid_scene, None),
                ("separated", "separated", sep_point, base_env, names[0], G_exec),
                ("fixed", FIXED_DESIGN, (FIXED_ROBOTS, FIXED_RATE_MBPS), base_env, names[0], G_exec)]
        for design, planner_design, (n, r), penv, pscene, G in plan:
            say(f"phase {ROMAN[i]}: {design} {n} robots @ {r:g} Mbit/s")
            tr = run_trial(penv, cfg, planner_design, n, r, seed, G=G, starts_goals=sc.starts_goals(pscene, n))
            run.rows.append(_design_row(run.run_id, k, text, design, scene, specs[scene], specs[pscene], v,
                                        (n, r), feasible, tr))
        run.turns.append({
            "run_id": run.run_id, "phase": k, "phase_label": ROMAN[i], "request": text,
            "edits_json": dumps([e.to_dict() for e in req.edits]), "scene": scene, "radio_map_id": specs[scene],
            "state_before_json": dumps(turn.state_before.model_dump()), "parsed_json": dumps(v),
            "verdict": turn.verdict.status, "search_json": dumps(res.to_dict() if res is not None else None),
            "state_after_json": dumps(st.model_dump()), "intent_id": irow["intent_id"]})
    if record:
        from lucid_core.stages import register

        register(lake, {"intents": run.intents, "phases": run.rows, "phase_turns": run.turns})
    run.runtime_s = time.perf_counter() - t0
    return run
