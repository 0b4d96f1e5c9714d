"""Deployments of LUCID's flows, served by ``lucid serve`` (a Prefect runner process).

``batch-convert`` runs ``convert_inbox`` on ``pipeline.convert_cron``; every other flow is
deployed without a schedule so operators trigger it from the UI (its Run button POSTs
``/api/deployments/{id}/create_flow_run``) or with ``lucid run``. Each deployment's default
parameters carry the config path and overrides ``lucid serve`` was started with.
"""

from __future__ import annotations

from typing import Optional

from flows.registry import FLOWS, available, load_flow

# (flow name, deployment name, cron config field or None)
DEPLOYMENTS: list[tuple[str, str, Optional[str]]] = [
    ("convert_inbox", "batch-convert", "convert_cron"),
    ("convert_scene", "convert-scene", None),
    ("build_twin", "build-twin", None),
    ("evaluate_config", "evaluate-config", None),
    ("scenario", "scenario", None),
    ("evaluate_intent", "evaluate-intent", None),
    ("generate_samples", "generate-samples", None),
    ("retrain_surrogate", "nightly-retrain", "retrain_cron"),
]


def build_deployments(cfg, config: Optional[str] = None, sets: Optional[list[str]] = None,
                      only: Optional[list[str]] = None) -> list:
    """``RunnerDeployment`` objects for every available flow (or the names in ``only``)."""
    deps = []
    for flow_name, dep_name, cron_field in DEPLOYMENTS:
        if flow_name not in FLOWS or not available(flow_name):
            continue
        if only and flow_name not in only and dep_name not in only:
            continue
        fl = load_flow(flow_name)
        params = {"config": config, "sets": list(sets or [])}
        kw = {"cron": getattr(cfg.pipeline, cron_field)} if cron_field else {}
        deps.append(fl.to_deployment(name=dep_name, parameters=params, tags=["lucid"], **kw))
    return deps


def serve(cfg, config: Optional[str] = None, sets: Optional[list[str]] = None,
          only: Optional[list[str]] = None) -> None:
    """Register the deployments with the API at PREFECT_API_URL and serve them (blocks)."""
    from prefect import serve as prefect_serve

    prefect_serve(*build_deployments(cfg, config, sets, only), print_starting_message=True)
