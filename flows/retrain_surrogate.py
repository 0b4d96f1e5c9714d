"""``retrain_surrogate``: ``evaluations`` -> FastConfigNet -> MLflow run -> promote or keep.

Runs nightly (``pipeline.retrain_cron``) through ``nightly_deployment``; the result says whether
the challenger was promoted to ``@champion`` and why (metric of both on the same test split).
"""

from __future__ import annotations

from typing import Optional

from prefect import flow, get_run_logger

from flows._config import flow_config
from flows._errors import fails_cleanly


@flow(name="retrain_surrogate", log_prints=True)
@fails_cleanly
def retrain_surrogate(config: Optional[str] = None, sets: Optional[list[str]] = None) -> dict:
    """Retrain on every usable lake row; ``decision`` is "promoted", "kept" or "skipped".

    Args:
        config: path of a LUCID TOML config (internal: set by `lucid serve`).
        sets: config overrides `section.key=value` (internal: set by `lucid serve`).
    """
    from tasks.surrogate import retrain_model

    cfg = flow_config(config, sets)
    out = retrain_model(cfg)
    get_run_logger().info("retrain_surrogate: %s (%s)", out.get("decision"), out.get("reason"))
    return out


def nightly_deployment(cfg, config: Optional[str] = None, sets: Optional[list[str]] = None):
    """The nightly ``RunnerDeployment`` of ``retrain_surrogate`` on ``cfg.pipeline.retrain_cron``."""
    return retrain_surrogate.to_deployment(
        name="nightly-retrain", cron=cfg.pipeline.retrain_cron,
        parameters={"config": config, "sets": list(sets or [])}, tags=["lucid", "surrogate"])
