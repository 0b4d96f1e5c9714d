"""Deployments of LUCID's flows, served by ``lucid serve`` (a Prefect runner process) or registered
to a work pool by ``lucid deploy`` and run by ``lucid worker`` processes (``deploy_to_pool``).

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

from pathlib import Path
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
                      only: Optional[list[str]] = None, **to_deployment_kw: Any) -> list:
    """``RunnerDeployment`` objects for every available flow (or the names in ``only``);
    ``to_deployment_kw`` go to every ``Flow.to_deployment`` (entrypoint type, job variables)."""
    deps = []
    for flow_name, dep_name, cron_field in DEPLOYMENTS:
        if flow_name not in FLOWS or not available(flow_name):
            continue
        if only and flow_name not in only and dep_name not in only:
            continue
        fl = load_flow(flow_name)
        params = {"config": config, "sets": list(sets or [])}
        kw = {"cron": getattr(cfg.pipeline, cron_field)} if cron_field else {}
        dep = fl.to_deployment(name=dep_name, parameters=params, tags=["lucid"], description=_summary(fl), **kw,
                               **to_deployment_kw)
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


REPO_ROOT = Path(__file__).resolve().parents[1]
"""The folder holding ``flows/``, ``tasks/`` and ``lucid_core/`` (a worker imports them from here)."""


def ensure_work_pool(pool: str) -> bool:
    """Create the Prefect work pool ``pool`` of type ``process`` unless it exists; True if created.
    Raises ``LucidInputError`` if a pool of that name has another type (its jobs would not run
    LUCID's flows in a local process)."""
    from prefect.client.orchestration import get_client
    from prefect.client.schemas.actions import WorkPoolCreate
    from prefect.exceptions import ObjectAlreadyExists

    from lucid_core.errors import LucidInputError

    with get_client(sync_client=True) as client:
        try:
            client.create_work_pool(WorkPoolCreate(name=pool, type="process"))
            return True
        except ObjectAlreadyExists:
            kind = client.read_work_pool(pool).type
            if kind != "process":
                raise LucidInputError("pipeline.work_pool", f"work pool {pool!r} has type {kind!r}, not 'process'") from None
            return False


def deploy_to_pool(cfg, pool: str, config: Optional[str] = None, sets: Optional[list[str]] = None,
                   only: Optional[list[str]] = None, workdir: Optional[str] = None) -> list[str]:
    """Register the deployments of ``build_deployments`` to the process work pool ``pool`` (created
    if missing); returns the deployment names ("flow/deployment").

    No image and no code storage: each deployment's entrypoint is a module path
    (``flows.convert_scene.convert_scene``), so a ``lucid worker`` on a machine with this checkout
    (``lucid worker`` puts its own ``REPO_ROOT`` on ``PYTHONPATH``) imports the flow itself. Its runs
    start in ``workdir``, a path on the worker machines; unset, "." = each worker's own current
    folder, where relative config paths (``data/``, ``conf/``) resolve. Nothing of the deploying
    machine's file system goes into a deployment (the process worker overlays a deployment's env
    on its own, so a PYTHONPATH from here would override the worker's).
    """
    from prefect.deployments.runner import EntrypointType, deploy

    ensure_work_pool(pool)
    jv = {"working_dir": workdir or "."}
    deps = build_deployments(cfg, config, sets, only, entrypoint_type=EntrypointType.MODULE_PATH, job_variables=jv)
    deploy(*deps, work_pool_name=pool, build=False, push=False, print_next_steps_message=False, ignore_warnings=True)
    return [f"{d.flow_name}/{d.name}" for d in deps]
