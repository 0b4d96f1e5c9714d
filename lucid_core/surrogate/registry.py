"""FastConfigNet in MLflow: one run per training, registry versions, the ``champion`` alias.

Model format: an MLflow **pyfunc** model whose artifacts are the ``state_dict`` (``torch.save``)
and the architecture ``hparams.json``; ``FastConfigNetPyfunc`` rebuilds the network from them.
We chose this over ``mlflow.pytorch`` because (a) MLflow 3's default pt2 export needs an input
example and ``torch.export`` of a network over variable-size graphs and BS sets is brittle, and
(b) a pickled ``nn.Module`` breaks whenever the class changes; a state dict plus sizes does not.
Loading needs this package importable (it holds the class), plus the explicit
``pip_requirements`` logged with the model.

Every run logs: params (config + sizes), metrics (train/val/test accuracy, F1, AUROC, loss and
class balance), tags ``lake_table``/``lake_version`` (the Delta version of ``evaluations`` it
trained on) and ``test_split_sha`` (hash of the test split's ids), and the test ids as an artifact.
"""

from __future__ import annotations

import contextlib
import hashlib
import json
import os
import tempfile
import warnings
from dataclasses import dataclass
from importlib import metadata
from typing import Any, Iterator, Sequence

import numpy as np

from lucid_core.errors import LucidInputError
from lucid_core.surrogate.model import FastConfigNet, ModelHParams

_HIGHER_BETTER = {"f1": True, "accuracy": True, "auroc": True, "test_loss": False}


def pip_requirements() -> list[str]:
    """Pinned requirements of the logged model (the versions installed here)."""
    out = []
    for dist in ("torch", "torch-geometric", "numpy", "scipy", "mlflow"):
        try:
            v = metadata.version(dist).split("+")[0]
            out.append(f"{dist}=={v}")
        except metadata.PackageNotFoundError:  # pragma: no cover - all are dependencies
            out.append(dist)
    return out


try:  # mlflow is a dependency; keep the import lazy-safe for type checkers
    import mlflow.pyfunc as _pyfunc

    _PythonModel = _pyfunc.PythonModel
except Exception:  # pragma: no cover
    _PythonModel = object  # type: ignore[assignment,misc]


# MLflow warns at class creation that ``predict`` has no type hints (it would then validate and
# convert the input); the input is a collated dict of arrays that must pass unchanged. The warning
# is raised under MLflow's own warning filters, so only recording it keeps it off stderr, where it
# broke the CLI's one-line errors of every command that imports this module.
with warnings.catch_warnings(record=True):
    class FastConfigNetPyfunc(_PythonModel):  # type: ignore[misc,valid-type]
        """pyfunc wrapper: ``predict(batch)`` with a ``collate``d batch (dict of arrays) -> P(fail),
        re-centred on the stored decision threshold (>= 0.5 means "fails")."""

        def load_context(self, context) -> None:
            import torch

            with open(context.artifacts["hparams"]) as f:
                hp = ModelHParams.from_dict(json.load(f))
            self.net = FastConfigNet(hp)
            self.net.load_state_dict(torch.load(context.artifacts["state"], map_location="cpu", weights_only=True))
            self.net.eval()

        def predict(self, context, model_input, params=None):  # noqa: D401 - MLflow's signature
            import torch

            batch = {k: torch.as_tensor(np.asarray(v)) for k, v in dict(model_input).items()}
            t = float(self.net.decision_threshold)  # re-centred like FastConfigNet.predict_failure
            with torch.no_grad():
                return torch.sigmoid(self.net(batch) - float(np.log(t / (1.0 - t)))).numpy()


@dataclass
class RegisteredModel:
    """A model from the registry with what screening and retraining need to know about it."""

    net: FastConfigNet
    name: str
    version: str
    run_id: str
    lake_version: int | None
    metrics: dict[str, float]
    uri: str


@contextlib.contextmanager
def tracking(mcfg) -> Iterator[Any]:
    """Point MLflow at ``mcfg.tracking_uri`` (``mcfg``: the ``[mlflow]`` section; the previous URI is
    restored after); yield a client."""
    import mlflow
    from mlflow.tracking import MlflowClient

    from lucid_core.surrogate.mlflow_server import check_reachable, is_server_uri

    uri = mcfg.tracking_uri
    if uri.startswith("sqlite:///"):
        path = uri.removeprefix("sqlite:///")
        d = os.path.dirname(os.path.abspath(path))
        os.makedirs(d, exist_ok=True)
    if is_server_uri(uri):  # fail in mlflow.timeout_s with one line, not after MLflow's minutes of retries
        check_reachable(uri, mcfg.timeout_s)
    prev = mlflow.get_tracking_uri()
    mlflow.set_tracking_uri(uri)
    mlflow.set_registry_uri(uri)
    try:
        yield MlflowClient(tracking_uri=uri, registry_uri=uri)
    finally:
        mlflow.set_tracking_uri(prev)


def _experiment_id(client, mcfg) -> str:
    from lucid_core.surrogate.mlflow_server import is_server_uri

    exp = client.get_experiment_by_name(mcfg.experiment_name)
    if exp is not None:
        return exp.experiment_id
    if is_server_uri(mcfg.tracking_uri):  # the server proxies artifacts to its own artifact root
        return client.create_experiment(mcfg.experiment_name)
    root = mcfg.artifact_root
    if "://" not in root:
        root = os.path.abspath(root)
        os.makedirs(root, exist_ok=True)
    return client.create_experiment(mcfg.experiment_name, artifact_location=root)


def _flat(prefix: str, d: dict) -> dict[str, Any]:
    """``{"a": {"b": 1}}`` -> ``{"<prefix>.a.b": 1}`` (nested config sections as MLflow params)."""
    out: dict[str, Any] = {}
    for k, v in d.items():
        out.update(_flat(f"{prefix}.{k}", v) if isinstance(v, dict) else {f"{prefix}.{k}": v})
    return out


def split_sha(ids: Sequence[str]) -> str:
    return hashlib.sha256("\n".join(sorted(ids)).encode()).hexdigest()[:16]


def log_training_run(
    net: FastConfigNet,
    metrics: dict[str, float],
    mcfg,
    *,
    surrogate_cfg: Any = None,
    test_ids: Sequence[str] = (),
    lake_version: int | None = None,
    params: dict[str, Any] | None = None,
    run_name: str | None = None,
) -> tuple[str, str]:
    """Log one training run (params, metrics, lake version, model) to the ``[mlflow]`` store
    ``mcfg``; return (run_id, model_uri). ``surrogate_cfg`` (the ``[surrogate]`` section) is logged
    as ``cfg.<key>`` params, sub-sections flattened (``cfg.train.max_epochs``)."""
    import mlflow
    import torch

    with tracking(mcfg) as client:
        exp_id = _experiment_id(client, mcfg)
        with mlflow.start_run(experiment_id=exp_id, run_name=run_name) as run, tempfile.TemporaryDirectory() as tmp:
            p = _flat("cfg", surrogate_cfg.model_dump()) if surrogate_cfg is not None else {}
            # the tracking URI is left out, as it always was: the run is already in that store
            p.update({f"mlflow.{k}": v for k, v in mcfg.model_dump().items() if k not in ("tracking_uri",)})
            p.update({f"hp.{k}": v for k, v in net.hp.to_dict().items()})
            p.update(params or {})
            mlflow.log_params({k: (json.dumps(v) if isinstance(v, (list, dict)) else v) for k, v in p.items()})
            mlflow.log_metrics({k: float(v) for k, v in metrics.items() if v == v})  # drop NaN
            mlflow.set_tags({
                "lake_table": "evaluations",
                "lake_version": "" if lake_version is None else str(int(lake_version)),
                "test_split_sha": split_sha(test_ids),
                "n_test": str(len(test_ids)),
            })
            state = os.path.join(tmp, "state_dict.pt")
            hpf = os.path.join(tmp, "hparams.json")
            torch.save(net.state_dict(), state)
            with open(hpf, "w") as f:
                json.dump(net.hp.to_dict(), f)
            ids = os.path.join(tmp, "test_ids.json")
            with open(ids, "w") as f:
                json.dump(sorted(test_ids), f)
            mlflow.log_artifact(ids)
            info = mlflow.pyfunc.log_model(
                name="model",
                python_model=FastConfigNetPyfunc(),
                artifacts={"state": state, "hparams": hpf},
                pip_requirements=pip_requirements(),
            )
            return run.info.run_id, info.model_uri


def register(mcfg, model_uri: str, *, alias: str | None = None) -> str:
    """Register ``model_uri`` as a new version of ``mcfg.model_name``; set ``alias`` if given."""
    import mlflow

    with tracking(mcfg) as client:
        mv = mlflow.register_model(model_uri, mcfg.model_name)
        if alias:
            client.set_registered_model_alias(mcfg.model_name, alias, mv.version)
        return str(mv.version)


def champion_version(mcfg) -> Any | None:
    """The registry ``ModelVersion`` behind ``@alias``, or None (no model / no alias yet)."""
    from mlflow.exceptions import MlflowException

    with tracking(mcfg) as client:
        try:
            return client.get_model_version_by_alias(mcfg.model_name, mcfg.alias)
        except MlflowException:
            return None


def load_registered(mcfg, version: str | None = None) -> RegisteredModel | None:
    """Load ``models:/<name>@<alias>`` (or ``models:/<name>/<version>``); None if there is none."""
    import mlflow

    with tracking(mcfg) as client:
        from mlflow.exceptions import MlflowException

        try:
            mv = (client.get_model_version(mcfg.model_name, version) if version is not None
                  else client.get_model_version_by_alias(mcfg.model_name, mcfg.alias))
        except MlflowException:
            return None
        uri = (f"models:/{mcfg.model_name}/{version}" if version is not None
               else f"models:/{mcfg.model_name}@{mcfg.alias}")
        pm = mlflow.pyfunc.load_model(uri).unwrap_python_model()
        run = client.get_run(mv.run_id) if mv.run_id else None
        lv = run.data.tags.get("lake_version", "") if run else ""
        return RegisteredModel(
            net=pm.net, name=mcfg.model_name, version=str(mv.version), run_id=mv.run_id or "",
            lake_version=int(lv) if lv else None, metrics=dict(run.data.metrics) if run else {}, uri=uri,
        )


def better(challenger: dict[str, float], champion: dict[str, float], metric: str) -> bool:
    """Whether ``challenger`` beats ``champion`` on ``metric`` (metrics of the same test split).

    ``metric`` is ``test_loss`` (lower wins) or ``f1``/``accuracy``/``auroc`` (higher wins);
    dicts are ``classification_metrics`` outputs (keys ``loss``, ``f1``, ...).
    """
    if metric not in _HIGHER_BETTER:
        raise LucidInputError("mlflow.promote_metric", f"unknown metric {metric!r}")
    key = "loss" if metric == "test_loss" else metric
    a, b = challenger.get(key, float("nan")), champion.get(key, float("nan"))
    if not np.isfinite(b):
        return bool(np.isfinite(a))
    if not np.isfinite(a):
        return False
    return a > b if _HIGHER_BETTER[metric] else a < b
