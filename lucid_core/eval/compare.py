"""LUCID against Separated TP/RRM in closed-loop execution (paper Sec. VI, the comparison figure).

``run_trial`` plans one (design, robots, rate, seed) on an environment, executes the plan slot by
slot (``execution.execute_plan``, the same for both designs) and scores it (``trial_metrics``).
Designs are a registry (``DESIGNS``): a function from the problem to (committed robots, plan).

* ``separated``: "performs RRM after executing a vanilla CBS-based TP, adjusting the allocation to
  meet the required QoS throughput": CBS plans every requested robot with no radio in the loop;
  the execution's per-slot RRM serves the largest subset it can.
* ``lucid``: wireless CBS with ``[planner] branching`` (the RRM validator in the loop). When no
  verified plan exists for every requested robot (radio-infeasible starts or goals, or the
  planner's time limit), LUCID relaxes the operating point by committing fewer robots: the robot
  the RRM diagnosis names (at the infeasible endpoint slot, else at the last rejected candidate)
  is left idle and the rest is planned again, at most ``[eval] max_drops`` times. Uncommitted
  robots neither move nor transmit; ratios are reported over committed and requested robots.

A trial without a plan is recorded, never dropped and never a success: ``outcome = "timeout"`` when
the planner hit its time (or node) limit, ``"no_plan"`` when the relaxation ran out of robots to
leave idle (or the planner proved there is none).
"""

from __future__ import annotations

import hashlib
import json
import time
from dataclasses import dataclass, field
from typing import Any, Callable

import numpy as np

from lucid_core.errors import LucidInputError


@dataclass
class Trial:
    """One executed trial. committed: indices into the requested robots; starts/goals: node ids
    of the requested robots; paths: the committed robots' plan (node ids per slot); outcome:
    completed | deadlocked | horizon | timeout | no_plan."""

    design: str
    robots: int
    rate_mbps: float
    seed: int
    starts: list[int]
    goals: list[int]
    committed: list[int] = field(default_factory=list)
    paths: list[list[int]] = field(default_factory=list)
    outcome: str = "timeout"
    metrics: dict = field(default_factory=dict)
    execution: Any = None
    plan_runtime_s: float = 0.0
    planner_reason: str | None = None
    env_id: str = ""

    @property
    def trial_id(self) -> str:
        key = json.dumps([self.env_id, self.design, self.robots, self.rate_mbps, self.seed, self.starts, self.goals])
        return hashlib.sha256(key.encode()).hexdigest()


def _plan_separated(graph, G, starts, goals, rates, cfg):
    from lucid_core.planning import plan

    res = plan(graph, starts, goals, "cbs", d_min_m=cfg.nav.d_min_m, time_limit_s=cfg.eval.plan_time_limit_s,
               node_limit=cfg.planner.node_limit)
    return (list(range(len(starts))), res.paths, res) if res.solved else ([], [], res)


def _plan_lucid(graph, G, starts, goals, rates, cfg):
    from lucid_core.planning import RrmSlotValidator, plan

    active = list(range(len(starts)))
    res = None
    drops = cfg.eval.max_drops if cfg.eval.max_drops is not None else len(starts) - 1
    for _ in range(drops + 1):
        if not active:
            break
        r_act = rates[active]
        v = RrmSlotValidator(graph, None, r_act, cfg.rrm, node_gains=G)
        st, go = [starts[i] for i in active], [goals[i] for i in active]
        drop = None
        for ends in (st, go):
            ok, _, culprit = v.check_slot(np.asarray(ends), r_act)
            if not ok:
                drop = int(culprit or 0)
                break
        if drop is None:
            res = plan(graph, st, go, "wcbs", validator=v, d_min_m=cfg.nav.d_min_m,
                       time_limit_s=cfg.eval.plan_time_limit_s, node_limit=cfg.planner.node_limit,
                       branching=cfg.planner.branching, wireless_window=cfg.planner.wireless_window)
            if res.solved:
                return active, res.paths, res
            if v.last_failure is None:
                break  # no radio diagnosis to relax by: the planner itself gave up
            drop = int(v.last_failure.culprit)
        active = [a for k, a in enumerate(active) if k != drop]
    return [], [], res


DESIGNS: dict[str, Callable] = {"separated": _plan_separated, "lucid": _plan_lucid}


def node_gains_of(env) -> np.ndarray:
    """|h|^2 [N, B] of every nav node (gains depend only on position)."""
    return np.ascontiguousarray(env.channel.gains(np.asarray(env.graph.positions, float)), dtype=np.float64)


def run_trial(env, cfg, design: str, robots: int, rate_mbps: float, seed: int, *, G: np.ndarray | None = None,
              starts_goals: tuple[list[int], list[int]] | None = None) -> Trial:
    """Plan, execute and score one trial (module docstring). Starts and goals come from
    ``sample_starts_goals(seed)``, the same for every design, unless ``starts_goals`` (node ids,
    at least ``robots`` of each; the first ``robots`` are used) gives them, e.g. the ones an
    operating-point search verified. ``G`` ([N, B] linear |h|^2 per nav node of ``env.graph``)
    replaces the environment's own channel for planning and execution."""
    from lucid_core.eval.execution import execute_plan
    from lucid_core.eval.trial_metrics import trial_metrics
    from lucid_core.problem import sample_starts_goals

    if design not in DESIGNS:
        raise LucidInputError("designs", f"unknown design {design!r}; choose from {', '.join(DESIGNS)}")
    graph = env.graph
    G = node_gains_of(env) if G is None else G
    if starts_goals is None:
        starts, goals = sample_starts_goals(graph, int(robots), seed=int(seed), d_min_m=cfg.nav.d_min_m, field="robots")
    else:
        starts, goals = [int(x) for x in starts_goals[0][:int(robots)]], [int(x) for x in starts_goals[1][:int(robots)]]
    rates = np.full(int(robots), float(rate_mbps) * 1e6)
    tr = Trial(design, int(robots), float(rate_mbps), int(seed), starts, goals, env_id=env.env_id)
    t0 = time.perf_counter()
    committed, paths, res = DESIGNS[design](graph, G, starts, goals, rates, cfg)
    tr.plan_runtime_s = time.perf_counter() - t0
    tr.planner_reason = None if res is None else res.reason
    if not committed:
        # the planner's time limit, or no verified plan for any fleet the relaxation tried
        tr.outcome = "timeout" if tr.planner_reason in ("time_limit", "node_limit") else "no_plan"
        tr.metrics = timeout_metrics(int(robots))
        return tr
    tr.committed, tr.paths = committed, [list(map(int, p)) for p in paths]
    ex = execute_plan(graph, G, tr.paths, rates[committed], cfg.rrm, bandwidth_hz=cfg.rrm.bandwidth_hz,
                      rho_max=cfg.rrm.rho_max, noise_psd=cfg.rrm.noise_psd, d_min_m=cfg.nav.d_min_m,
                      deadlock_slots=cfg.eval.deadlock_slots, horizon_factor=cfg.eval.horizon_factor)
    tr.execution = ex
    tr.outcome = "deadlocked" if ex.deadlocked else "horizon" if ex.horizon_hit else "completed"
    tr.metrics = trial_metrics(ex, graph, [goals[i] for i in committed], rates[committed], cfg.nav.slot_s,
                               int(robots))
    tr.metrics["plan_runtime_s"] = tr.plan_runtime_s
    return tr


def timeout_metrics(requested: int) -> dict:
    """Metrics of a trial without a plan: nothing moved, nothing was served, every ratio 0, the
    failure rate at its penalty 1."""
    nan = float("nan")
    return {"transmit_power_dbm": nan, "distance_travelled_m": 0.0, "distance_remaining_m": nan,
            "qos_job_throughput": 0.0, "qos_service_throughput_mbps": 0.0, "rrm_failure_rate": 1.0,
            "goal_reaching_ratio": 0.0, "goal_reaching_ratio_requested": 0.0, "deadlocked": False,
            "horizon_hit": False, "executed_slots": 0, "committed": 0, "requested": requested,
            "qos_service_throughput_per_requested_mbps": 0.0}


def check_request(env, designs: list[str], robots: list[int], rates: list[float], seeds: int, d_min_m: float) -> None:
    """Reject a bad comparison request before anything runs (``LucidInputError`` naming the field)."""
    from lucid_core.problem.sampling import largest_component

    for d in designs:
        if d not in DESIGNS:
            raise LucidInputError("designs", f"unknown design {d!r}; choose from {', '.join(DESIGNS)}")
    if not designs:
        raise LucidInputError("designs", "no design given")
    if not robots:
        raise LucidInputError("robots", "no robot count given")
    cap = len(largest_component(env.graph)) // 2
    for k in robots:
        if k < 1 or k > cap:
            raise LucidInputError("robots", f"{k} robots: the nav graph holds 1 to {cap} (distinct starts and goals)")
    if not rates:
        raise LucidInputError("rates", "no rate given")
    for r in rates:
        if not (np.isfinite(r) and r > 0):
            raise LucidInputError("rates", f"rates must be > 0 Mbit/s, got {r}")
    if int(seeds) < 1:
        raise LucidInputError("seeds", f"need at least 1 seed, got {seeds}")


def compare_designs(env, cfg, designs: list[str], robots: list[int], rates: list[float], seeds: int,
                    progress: Callable[[Trial], None] | None = None, first_seed: int = 1) -> list[Trial]:
    """Every trial of designs x robots x rates x seeds ``first_seed`` .. ``first_seed + seeds - 1``
    (checked first)."""
    check_request(env, designs, robots, rates, seeds, cfg.nav.d_min_m)
    G = node_gains_of(env)
    out = []
    for k in robots:
        for r in rates:
            for s in range(int(first_seed), int(first_seed) + int(seeds)):
                for d in designs:
                    tr = run_trial(env, cfg, d, k, r, s, G=G)
                    out.append(tr)
                    if progress is not None:
                        progress(tr)
    return out


SUMMARY_METRICS = ("transmit_power_dbm", "distance_travelled_m", "distance_remaining_m", "qos_job_throughput",
                   "qos_service_throughput_mbps", "rrm_failure_rate", "goal_reaching_ratio",
                   "goal_reaching_ratio_requested")


def mean_ci95(xs: list[float]) -> tuple[float, float]:
    """(mean, half-width of the 95 % t confidence interval) over the finite values; (nan, nan) when none."""
    from scipy import stats

    a = np.asarray([x for x in xs if x is not None and np.isfinite(x)], float)
    if a.size == 0:
        return float("nan"), float("nan")
    if a.size == 1:
        return float(a[0]), 0.0
    return float(a.mean()), float(stats.t.ppf(0.975, a.size - 1) * a.std(ddof=1) / np.sqrt(a.size))


def summarize(trials: list[Trial]) -> list[dict]:
    """One row per (robots, rate, design): mean and 95 % CI of every metric over the seeds, the
    outcome counts, and the job-throughput ratio LUCID / Separated where both exist."""
    groups: dict[tuple, list[Trial]] = {}
    for t in trials:
        groups.setdefault((t.robots, t.rate_mbps, t.design), []).append(t)
    rows = []
    for (k, r, d), ts in sorted(groups.items()):
        row = {"robots": k, "rate_mbps": r, "design": d, "trials": len(ts),
               "timeouts": sum(t.outcome in ("timeout", "no_plan") for t in ts),
               "deadlocks": sum(t.outcome == "deadlocked" for t in ts),
               "committed_mean": float(np.mean([len(t.committed) for t in ts]))}
        for m in SUMMARY_METRICS:
            row[m], row[m + "_ci95"] = mean_ci95([t.metrics.get(m) for t in ts])
        rows.append(row)
    by = {(x["robots"], x["rate_mbps"], x["design"]): x for x in rows}
    for x in rows:
        if x["design"] == "lucid" and (x["robots"], x["rate_mbps"], "separated") in by:
            sep = by[(x["robots"], x["rate_mbps"], "separated")]["qos_job_throughput"]
            x["job_throughput_ratio"] = x["qos_job_throughput"] / sep if sep > 0 else float("inf")
    return rows


def trial_export(tr: Trial, env, cfg) -> dict:
    """The self-contained JSON of one trial (positions in metres; ``instance`` in the
    ``lucid rrm check`` input format, for the served robots in robot order)."""
    pos = np.asarray(env.graph.positions, float)
    G = node_gains_of(env)
    c = cfg.rrm
    out = {"design": tr.design, "robots": tr.robots, "rate_mbps": tr.rate_mbps, "seed": tr.seed,
           "committed": tr.committed, "d_min_m": cfg.nav.d_min_m, "slot_s": cfg.nav.slot_s,
           "goals": [pos[tr.goals[i]].tolist() for i in tr.committed],
           "max_step_m": float(max(np.asarray(env.graph.lengths, float).max(initial=0.0), 0.0)),
           "outcome": tr.outcome, "metrics": tr.metrics, "env_id": tr.env_id, "slots": []}
    ex = tr.execution
    if ex is None:
        return out
    rate = tr.rate_mbps * 1e6
    for s in ex.slots:
        served = [i for i, ok in enumerate(s.served) if ok]
        nodes = np.asarray(s.nodes, int)
        out["slots"].append({
            "t": s.t,
            "positions": pos[nodes].tolist(),
            "served": list(map(bool, s.served)),
            "instance": {"gains": G[nodes[served]].tolist(), "rates_bps": [rate] * len(served),
                         "bandwidth_hz": c.bandwidth_hz, "rho_max": c.rho_max, "noise_psd": c.noise_psd},
            "allocation": {"association": [s.association[i] for i in served],
                           "bandwidth_hz": [s.bandwidth_hz[i] for i in served],
                           "power_psd": [s.power_psd[i] for i in served]},
        })
    return out


def trial_record(tr: Trial, cfg) -> dict:
    """The ``trials`` lake row of one trial."""
    from lucid_core.lake.store import dumps

    return {"trial_id": tr.trial_id, "radio_map_id": tr.env_id, "design": tr.design, "robots": tr.robots,
            "rate_mbps": tr.rate_mbps, "seed": tr.seed, "committed": tr.committed, "outcome": tr.outcome,
            "planner_reason": tr.planner_reason, "paths": tr.paths, "plan_runtime_s": tr.plan_runtime_s,
            "metrics_json": dumps(tr.metrics),
            "cfg_json": dumps({"planner": cfg.planner.model_dump(), "rrm": cfg.rrm.model_dump(),
                               "nav": cfg.nav.model_dump(), "eval": cfg.eval.model_dump()})}


def check_export_dir(export_dir) -> None:
    """An export target must be a folder or not exist yet (``LucidInputError('export')``)."""
    from pathlib import Path

    if export_dir is not None and Path(export_dir).exists() and not Path(export_dir).is_dir():
        raise LucidInputError("export", f"{export_dir} exists and is not a folder")


def write_exports(trials: list[Trial], env, cfg, export_dir) -> list:
    """One JSON per trial under ``export_dir``, written to a temporary sibling and renamed into
    place (an existing export folder is replaced whole)."""
    import os
    import shutil
    import tempfile
    from pathlib import Path

    from lucid_core.lake.store import json_default

    out = Path(export_dir)
    out.parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=f".{out.name}.", dir=out.parent))
    files = []
    try:
        for tr in trials:
            name = f"{tr.design}_r{tr.robots}_{tr.rate_mbps:g}mbps_s{tr.seed}.json"
            (tmp / name).write_text(json.dumps(trial_export(tr, env, cfg), default=json_default, indent=1))
            files.append(out / name)
        if out.exists():
            old = out.parent / f".{out.name}.old.{os.getpid()}"
            out.rename(old)
            tmp.rename(out)
            shutil.rmtree(old, ignore_errors=True)
        else:
            tmp.rename(out)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    return files


def run_comparison(cfg, twin: str, designs: list[str], robots: list[int], rates: list[float], seeds: int, *,
                   export_dir=None, figure_path=None, record: bool = True,
                   progress: Callable[[Trial], None] | None = None, env=None, first_seed: int = 1) -> dict:
    """The comparison stage: resolve the twin's radio map (id or unique prefix), check the request,
    run every trial, then (only once all ran) upsert the ``trials`` rows, write the exports and
    the figure. Returns {"radio_map_id", "trials": [Trial], "summary": [row], "figure", "exports"}."""
    from lucid_core.eval.environment import environment_from_lake
    from lucid_core.eval.figures import plot_comparison

    check_export_dir(export_dir)
    env = env if env is not None else environment_from_lake(cfg, twin, field="twin")
    trials = compare_designs(env, cfg, designs, robots, rates, seeds, progress=progress, first_seed=first_seed)
    rows = summarize(trials)
    if record:
        from lucid_core.lake import Lake

        Lake.from_config(cfg).upsert("trials", [trial_record(t, cfg) for t in trials])
    exports = write_exports(trials, env, cfg, export_dir) if export_dir is not None else []
    fig = None
    if figure_path is not None:
        fig = plot_comparison(figure_path, rows, title=f"LUCID vs Separated TP/RRM on {env.env_id[:12]} "
                                                       f"({seeds} seeds, 95 % CI)")
    return {"radio_map_id": env.env_id, "trials": trials, "summary": rows, "figure": fig, "exports": exports}
