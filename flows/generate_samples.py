"""``generate_samples``: seeded candidate points on twins -> wireless CBS + RRM -> ``evaluations``.

Training data for FastConfigNet (paper Sec. IV): counts ``surrogate.samples.robots_*``, rates
``surrogate.samples.rate_*_mbps``, starts and goals seeded on each twin's nav graph; every
``surrogate.samples.batch`` points are one ``evaluate-points`` task, run in parallel on
``pipeline.task_runner`` (threads, or prefect-dask's ``DaskTaskRunner``: ``flows._runners``); rows
are upserted once all evaluations finished.
"""

from __future__ import annotations

from collections import Counter
from typing import Optional

from prefect import flow, get_run_logger

from flows._config import flow_config, radio_map_id_of
from flows._errors import fails_cleanly


@flow(name="generate_samples", log_prints=True)
@fails_cleanly
def generate_samples(
    radio_map_ids: list[str],
    n: Optional[int] = None,
    seed: int = 0,
    planner: Optional[str] = None,
    config: Optional[str] = None,
    sets: Optional[list[str]] = None,
) -> dict:
    """Evaluate ``n`` seeded candidate points per twin (training data of the surrogate); returns the
    counts, the feasible share and the failure modes written to ``evaluations``.

    Publishes the summary (one row per outcome) and every evaluated point as table artifacts.

    Args:
        radio_map_ids: the twins' radio maps: twin names, radio-map ids or unique id prefixes (see `lucid twin list`).
        n: points per twin; empty: `surrogate.samples.count`.
        seed: seed of the sampled points (twin k uses seed + 1000 k).
        planner: planner that labels the points: cbs, ecbs, wcbs, wecbs; empty: `surrogate.samples.planner`.
        config: path of a LUCID TOML config (internal: set by `lucid serve`).
        sets: config overrides `section.key=value` (internal: set by `lucid serve`).
    """
    from lucid_core.surrogate.samples import TIMEOUT
    from tasks.evaluate import evaluate_points
    from tasks.lake import upsert_rows
    from tasks.surrogate import draw_sample_points
    from flows._artifacts import publish_points, publish_table
    from flows._runners import parallel

    cfg = flow_config(config, sets)
    radio_map_ids = [radio_map_id_of(cfg, r, f"radio_map_ids[{k}]") for k, r in enumerate(radio_map_ids)]
    # Labelling runs under the short surrogate.samples.time_limit_s: a point the planner cannot settle quickly
    # is recorded as a time-out (no training label), not waited on for minutes.
    tl = min(cfg.planner.time_limit_s, cfg.surrogate.samples.time_limit_s)
    cfg = cfg.model_copy(update={"planner": cfg.planner.model_copy(update={"time_limit_s": tl})})
    n = cfg.surrogate.samples.count if n is None else int(n)
    planner = planner or cfg.surrogate.samples.planner
    log = get_run_logger()
    log.info("generate_samples: %d point(s) per twin on %d twin(s), labelled by %s (time limit %g s)", n,
             len(radio_map_ids), planner, tl)
    size = cfg.surrogate.samples.batch
    batches = []  # (radio map, up to `size` points): one evaluate-points task each
    for k, rid in enumerate(radio_map_ids):
        pts = draw_sample_points(cfg, rid, n, seed + 1000 * k)
        batches.extend((rid, pts[i : i + size]) for i in range(0, len(pts), size))
    with parallel(cfg) as pool:
        log.info("generate_samples: labelling %d point(s) in %d task(s) on %s (%s worker(s))",
                 sum(len(b) for _, b in batches), len(batches), pool.kind, pool.workers or "?")
        futures = [pool.submit(evaluate_points, cfg, rid, b, planner=planner, source="generate_samples")
                   for rid, b in batches]
        outs = [o for f in futures for o in f.result()]
    rows = [o["row"] for o in outs]
    log.info("generate_samples: %d points evaluated", len(rows))
    for r in rows:  # the row has no planner reason: a failed plan that used the whole limit timed out
        if not r["feasible"] and r["outcome"] == "planner_failed" and (r.get("runtime_s") or 0.0) >= tl:
            r["failure_mode"] = TIMEOUT
    batch = cfg.surrogate.samples.batch * 20
    for i in range(0, len(rows), batch):
        upsert_rows(cfg, "evaluations", rows[i : i + batch])
    modes = Counter(r["failure_mode"] or ("feasible" if r["feasible"] else r["outcome"]) for r in rows)
    out = {"samples": len(rows), "feasible": sum(bool(r["feasible"]) for r in rows),
           "twins": len(radio_map_ids), "outcomes": dict(modes)}
    log.info("generate_samples: %s", out)
    publish_table("generate-samples", [{"outcome": k, "points": v, "share": v / max(len(rows), 1)}
                                       for k, v in sorted(modes.items())],
                  f"{len(rows)} samples on {len(radio_map_ids)} twin(s): {out['feasible']} feasible")
    publish_points("generate-samples-points", [dict(o["metrics"], evaluation_id=r["evaluation_id"],
                                                    failure_mode=r["failure_mode"]) for o, r in zip(outs, rows)],
                   f"every evaluated point of the {len(rows)} samples")
    return out
