"""Sections computed from the lake when the report is built (never cached numbers): the twins and
their evaluation counts, the design comparison from the ``trials`` table, the radio maps with the
trajectories of archived evaluations, and the champion FastConfigNet's metrics in MLflow."""

from __future__ import annotations

import json
from collections import Counter
from pathlib import Path
from typing import Any

from lucid_core.errors import LucidInputError
from lucid_core.report.model import Section, Table
from lucid_core.report.redact import strip_userinfo

#: radio maps (twins) drawn, and evaluations drawn per radio map
MAX_RADIO_MAPS = 4
MAX_EVALUATIONS_PER_MAP = 2
#: environments of the comparison shown (the ones with the most trials)
MAX_COMPARISONS = 3

PAPER_COMPARISON = {
    "8 robots, job throughput": "LUCID about 1.9x Separated TP/RRM over 3-15 Mbit/s",
    "8 robots, goal-reaching ratio": "LUCID 1.0, Separated about 0.5",
    "16 robots, goal-reaching ratio": "LUCID 1.0, Separated near 0",
    "16 robots, deadlock-aware RRM failure rate": "LUCID 0.00-0.38, Separated 0.88-0.95",
    "transmit power, distance": "nearly identical for 8 robots",
}
PAPER_SURROGATE = {"accuracy": 0.9905, "f1": 0.9822, "test loss": 0.0415}


def evaluation_rows(lake) -> list[dict]:
    """Every ``evaluations`` row (the columns the report uses); [] when the table is absent."""
    if not lake.exists("evaluations"):
        return []
    return lake.read("evaluations", columns=["evaluation_id", "twin_id", "radio_map_id", "planner", "n_robots",
                                             "rate_mbps", "feasible", "outcome", "n_slots", "source",
                                             "created_at"]).to_pylist()


def check_lake(lake, evaluations: list[dict]) -> None:
    """A report needs evaluations: ``LucidInputError('lake')`` naming the lake and the fix."""
    if not evaluations:
        raise LucidInputError("lake", f"no evaluations in the lake at {lake.root}; fill it first "
                              "(`lucid demo`, or `lucid twin build NAME` then `lucid intent ... --scene wh=NAME`)")


def _lake_source(lake, what: str, n: int, rows: list[dict]) -> dict:
    latest = max((r["created_at"] for r in rows if r.get("created_at") is not None), default=None)
    return {"lake": lake.root, "computed": f"from {n} {what} at build time",
            "date": latest.isoformat(timespec="seconds") if latest else "unknown",
            "command": "lucid report"}


def twins_section(lake, evaluations: list[dict]) -> Section:
    """Twins (names, ids), their latest radio map and how many evaluations and trials each has."""
    from lucid_core.lake.names import list_twins, short

    twins = list_twins(lake)
    trials = lake.read("trials", columns=["radio_map_id"]).to_pylist() if lake.exists("trials") else []
    n_tr = Counter(r["radio_map_id"] for r in trials)
    n_ev = Counter(r["twin_id"] for r in evaluations)
    rms = lake.read("radio_maps", columns=["radio_map_id", "twin_id"]).to_pylist() if lake.exists("radio_maps") else []
    sec = Section("twins", "Twins in the lake",
                  "Each digital twin (a converted USD scene, paper Sec. IV 'SimBridge') with its id, its latest "
                  "radio-map set and how many solver evaluations and closed-loop trials the lake holds for it.",
                  source=_lake_source(lake, "twins", len(twins), twins), group="lake")
    rows = []
    for t in twins:
        mine = {r["radio_map_id"] for r in rms if r["twin_id"] == t["twin_id"]}
        rows.append([t.get("name") or "", short(t["twin_id"]), short(t.get("radio_map_id")) or "none yet",
                     t.get("n_nodes") if t.get("n_nodes") is not None else "", n_ev.get(t["twin_id"], 0),
                     sum(n_tr.get(m, 0) for m in mine)])
    other = n_ev.get(None, 0)
    if other:
        rows.append(["(no twin: grid or synthetic)", "", "", "", other, ""])
    if rows:
        sec.tables.append(Table("twins", ["name", "twin id", "latest radio map", "nav nodes", "evaluations", "trials"],
                                rows))
    else:
        sec.empty = "the lake has no twins; convert a scene: `lucid scene convert SCENE.usda` (or `lucid demo`)"
    sec.details = {"twin ids (full)": ", ".join(t["twin_id"] for t in twins) or "none"}
    return sec


def _trials(lake) -> list[dict]:
    if not lake.exists("trials"):
        return []
    return lake.read("trials", columns=["trial_id", "radio_map_id", "design", "robots", "rate_mbps", "seed",
                                        "committed", "outcome", "metrics_json", "created_at"]).to_pylist()


COMPARISON_COLUMNS = ("robots", "Mbit/s", "design", "trials", "committed", "goal ratio (requested)", "job thr.",
                      "service Mbit/s", "failure rate", "tx dBm", "distance m", "deadlocks", "timeouts",
                      "LUCID / Sep. job thr.")


def comparison_sections(lake, out_dir: Path) -> list[Section]:
    """One section per environment with trials (the ``MAX_COMPARISONS`` with most trials): the
    paper's 2 x 5 comparison figure and its table (means over seeds, 95 % CI in the figure)."""
    from lucid_core.eval.compare import Trial, summarize
    from lucid_core.eval.figures import plot_comparison
    from lucid_core.lake.names import short

    rows = _trials(lake)
    intro = ("LUCID (wireless CBS with the RRM validator in the loop) against Separated TP/RRM (CBS, then RRM) in "
             "closed-loop execution, slot by slot: transmit power, distance, QoS-weighted job and service "
             "throughput and the deadlock-aware RRM failure rate against the required rate (paper Sec. VI, the "
             "figure 'End-to-end comparison of LUCID and Separated TP/RRM').")
    if not rows:
        return [Section("comparison", "Design comparison: LUCID against Separated TP/RRM", intro, group="lake",
                        paper=PAPER_COMPARISON,
                        empty=f"no closed-loop trials in the lake at {lake.root}; run `lucid eval compare --twin NAME` "
                              "(or `lucid demo`, which runs one seed per rate)")]
    by_env: dict[str, list[dict]] = {}
    for r in rows:
        by_env.setdefault(r["radio_map_id"] or "", []).append(r)
    out = []
    for env_id, rs in sorted(by_env.items(), key=lambda kv: -len(kv[1]))[:MAX_COMPARISONS]:
        trials = [Trial(r["design"], r["robots"], r["rate_mbps"], r["seed"], [], [], committed=r["committed"] or [],
                        outcome=r["outcome"], metrics=json.loads(r["metrics_json"] or "{}")) for r in rs]
        summary = summarize(trials)
        seeds = len({r["seed"] for r in rs})
        tag = short(env_id) or "unknown"
        sec = Section(f"comparison-{tag}", f"Design comparison on radio map {tag}", intro, group="lake",
                      source=_lake_source(lake, "trials", len(rs), rs), paper=PAPER_COMPARISON)
        fig = plot_comparison(out_dir / f"comparison_{tag}.png", summary,
                              title=f"LUCID vs Separated TP/RRM on {tag} ({seeds} seed(s), 95 % CI)")
        sec.figures.append((fig.name, f"comparison on {tag}"))
        sec.tables.append(Table("means over seeds", list(COMPARISON_COLUMNS), [_comparison_row(x) for x in summary]))
        sec.details = {"radio map id": env_id, "seeds": sorted({r["seed"] for r in rs})}
        out.append(sec)
    if len(by_env) > MAX_COMPARISONS:
        out[-1].notes.append(f"{len(by_env) - MAX_COMPARISONS} more environment(s) with trials not shown")
    return out


def _comparison_row(r: dict) -> list:
    ratio = r.get("job_throughput_ratio")
    return [r["robots"], r["rate_mbps"], r["design"], r["trials"], r["committed_mean"],
            f"{r['goal_reaching_ratio']:.2f} ({r['goal_reaching_ratio_requested']:.2f})", r["qos_job_throughput"],
            r["qos_service_throughput_mbps"], r["rrm_failure_rate"], r["transmit_power_dbm"],
            r["distance_travelled_m"], r["deadlocks"], r["timeouts"], "" if ratio is None else ratio]


def _pick_evaluations(evs: list[dict]) -> list[dict]:
    """Per planner, the largest feasible point (most robots, then highest rate), else the largest
    point; at most ``MAX_EVALUATIONS_PER_MAP``, LUCID's wireless planners first."""
    by_planner: dict[str, list[dict]] = {}
    for e in evs:
        if e.get("n_slots"):  # a point without a plan has no trajectory to draw
            by_planner.setdefault(e["planner"], []).append(e)
    order = sorted(by_planner, key=lambda p: (not p.startswith("w"), p))
    picks = []
    for p in order:
        cands = sorted(by_planner[p], key=lambda e: (bool(e["feasible"]), e["n_robots"] or 0, e["rate_mbps"] or 0))
        picks.append(cands[-1])
    return picks[:MAX_EVALUATIONS_PER_MAP]


def radio_map_section(lake, evaluations: list[dict], out_dir: Path) -> Section:
    """The best-server radio map of each twin's radio map with archived trajectories on it."""
    from lucid_core.eval.figures import plot_evaluation
    from lucid_core.lake.names import short

    sec = Section("radio-maps", "Radio maps with trajectories",
                  "The ray-traced best-server path gain (Sionna RT, dB) of each twin with the robots' planned "
                  "trajectories of archived evaluations: start o, goal *, BSs as triangles, RRM-infeasible slots "
                  "as red x (paper Sec. III, the DT view of wireless feasibility as robots move).", group="lake")
    by_rm: dict[str, list[dict]] = {}
    for e in evaluations:
        if e.get("radio_map_id"):
            by_rm.setdefault(e["radio_map_id"], []).append(e)
    drawn = []
    latest = sorted(by_rm, key=lambda k: max((e["created_at"].timestamp() for e in by_rm[k] if e["created_at"]),
                                             default=0.0), reverse=True)
    for rm_id in latest[:MAX_RADIO_MAPS]:
        for e in _pick_evaluations(by_rm[rm_id]):
            name = f"radio_map_{short(rm_id)}_{e['planner']}.png"
            title = (f"radio map {short(rm_id)}: {e['planner']}, {e['n_robots']} robots @ {e['rate_mbps']:g} Mbit/s"
                     f" ({'verified' if e['feasible'] else e['outcome']})")
            try:
                plot_evaluation(lake, e["evaluation_id"], out_dir / name, title=title)
            except LucidInputError as err:  # a row whose radio map was removed: say so, draw the rest
                sec.notes.append(f"evaluation {short(e['evaluation_id'])} not drawn: {err}")
                continue
            sec.figures.append((name, f"evaluation {short(e['evaluation_id'])}"))
            drawn.append(e)
    sec.source = _lake_source(lake, "evaluations", len(drawn), drawn)
    if not drawn:
        sec.empty = ("no evaluation on a ray-traced radio map has a trajectory to draw; build a twin and evaluate a "
                     "point: `lucid twin build NAME` then `lucid intent ... --scene wh=NAME` (or `lucid demo`)")
    if len(by_rm) > MAX_RADIO_MAPS:
        sec.notes.append(f"{len(by_rm) - MAX_RADIO_MAPS} older radio map(s) with evaluations not drawn")
    return sec


def _sqlite_missing(uri: str) -> str | None:
    """The path of a ``sqlite:///`` tracking store that does not exist (None otherwise): the
    report must not create an empty MLflow database just by looking."""
    if uri.startswith("sqlite:///"):
        p = Path(uri.removeprefix("sqlite:///"))
        return None if p.is_file() else str(p.absolute())
    return None


def surrogate_section(cfg) -> Section:
    """The metrics logged with the registered champion FastConfigNet (``models:/NAME@ALIAS``)."""
    m = cfg.mlflow
    sec = Section("surrogate", "FastConfigNet: the registered champion",
                  "Test metrics of the FastConfigNet version that screening uses (MLflow registry alias), beside "
                  "the paper's original model (Sec. VI, 'Performance of FastConfigNet': accuracy 0.9905, F1 0.9822, "
                  "loss 0.0415 on a random split).", group="lake", paper=PAPER_SURROGATE,
                  source={"mlflow": strip_userinfo(m.tracking_uri), "model": f"models:/{m.model_name}@{m.alias}",
                          "command": "lucid surrogate train"})
    missing = _sqlite_missing(m.tracking_uri)
    if missing:
        sec.empty = f"no MLflow store at {missing}; train a model: `lucid surrogate train` (or the retrain_surrogate flow)"
        return sec
    try:
        from lucid_core.surrogate.registry import champion_version, tracking

        mv = champion_version(m)
        if mv is None:
            sec.empty = (f"no registered model {m.model_name}@{m.alias} in {strip_userinfo(m.tracking_uri)}; "
                         "train one: `lucid surrogate train`")
            return sec
        with tracking(m) as client:
            run = client.get_run(mv.run_id) if mv.run_id else None
    except Exception as e:  # noqa: BLE001 - an unreachable tracking server empties this section only
        sec.empty = f"MLflow at {strip_userinfo(m.tracking_uri)} could not be read ({type(e).__name__})"
        return sec
    metrics = dict(run.data.metrics) if run else {}
    sec.source["date"] = _ms_date(getattr(mv, "creation_timestamp", None))
    sec.source["run"] = mv.run_id or "unknown"
    if not metrics:
        sec.empty = f"version {mv.version} has no logged metrics"
        return sec
    sec.tables.append(Table(f"version {mv.version}, run {str(mv.run_id)[:12]}", ["metric", "value"],
                            [[k, v] for k, v in sorted(metrics.items())]))
    tags = run.data.tags if run else {}
    sec.details = {"lake version trained on": tags.get("lake_version", "unknown"),
                   "test split sha": tags.get("test_split_sha", "unknown")}
    return sec


def _ms_date(ms: Any) -> str:
    from datetime import datetime, timezone

    try:
        return datetime.fromtimestamp(int(ms) / 1000, tz=timezone.utc).isoformat(timespec="seconds")
    except (TypeError, ValueError):
        return "unknown"
