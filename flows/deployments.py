"""Deployments of LUCID's flows, served by ``lucid serve`` (a Prefect runner process).

``batch-convert`` runs ``convert_inbox`` on ``pipeline.convert_cron``; every other flow is
deployed without a schedule so operators trigger it from the UI (its Run button POSTs
``/api/deployments/{id}/create_flow_run``) or with ``lucid run``.

What the UI's run form shows is the deployment's ``parameter_openapi_schema``, which Prefect
builds from each flow's type hints and its Google-style ``Args:`` docstring. ``operator_schema``
edits it for operators:

- internal parameters (``HIDDEN``: the config path and overrides, the provenance tags that other
  flows set) are removed from the form. The config still reaches every run: the deployment's
  default parameters carry the config path and ``--set`` overrides ``lucid serve`` was started
  with, and the server merges those defaults into every run it creates (extra parameters are
  valid: the schema does not forbid additional properties).
- ``Optional[X] = None`` becomes a plain, not-required ``X`` field without a default: the UI
  renders an ``anyOf [X, null]`` as 'Property is type "None"', whereas an empty optional field
  is simply left out of the run's parameters, so the flow gets its ``None`` (= "from the config").
"""

from __future__ import annotations

from typing import Any, Optional

from flows.registry import FLOWS, available, load_flow

# (flow name, deployment name, cron config field or None)
DEPLOYMENTS: list[tuple[str, str, Optional[str]]] = [
    ("convert_inbox", "batch-convert", "convert_cron"),
    ("convert_scene", "convert-scene", None),
    ("build_twin", "build-twin", None),
    ("evaluate_config", "evaluate-config", None),
    ("scenario", "scenario", None),
    ("compare_designs", "compare-designs", None),
    ("multi_phase", "multi-phase", None),
    ("evaluate_intent", "evaluate-intent", None),
    ("generate_samples", "generate-samples", None),
    ("retrain_surrogate", "nightly-retrain", "retrain_cron"),
    ("report", "nightly-report", "report_cron"),
]

# Parameters an operator never sets from the UI (``lucid run --param`` and Python calls still can).
HIDDEN = ("config", "sets", "source", "intent_id")


def _is_null(s: dict) -> bool:
    return s.get("type") == "null"


def operator_schema(schema: Any) -> Any:
    """Edit a Prefect ``ParameterSchema`` in place for the UI form (see the module docstring);
    returns it."""
    props = schema.properties
    for name in HIDDEN:
        props.pop(name, None)
    schema.required = [r for r in (schema.required or []) if r in props]
    for prop in props.values():
        alts = prop.get("anyOf")
        if alts and any(_is_null(a) for a in alts) and prop.get("default", ...) is None:
            rest = [a for a in alts if not _is_null(a)]
            del prop["anyOf"]
            prop.pop("default")
            if len(rest) == 1:
                prop.update(rest[0])
            else:
                prop["anyOf"] = rest
    return schema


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
        dep = fl.to_deployment(name=dep_name, parameters=params, tags=["lucid"], description=_summary(fl), **kw)
        operator_schema(dep._parameter_openapi_schema)  # no public setter in Prefect 3.x
        deps.append(dep)
    return deps


def _summary(fl) -> str:
    """The deployment's description in the UI: the first paragraph of the flow's docstring."""
    import inspect

    doc = inspect.getdoc(fl.fn) or ""
    return doc.split("\n\n", 1)[0].replace("\n", " ")


def serve(cfg, config: Optional[str] = None, sets: Optional[list[str]] = None,
          only: Optional[list[str]] = None) -> None:
    """Register the deployments with the API at PREFECT_API_URL and serve them (blocks)."""
    from prefect import serve as prefect_serve

    prefect_serve(*build_deployments(cfg, config, sets, only), print_starting_message=True)
