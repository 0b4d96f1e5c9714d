"""Retrain FastConfigNet from the lake, compare with the champion on the same test split, promote.

``retrain`` is the plain function under the nightly ``retrain_surrogate`` flow: it reads every
usable ``evaluations`` row (the rows added since the champion's logged ``lake_version`` plus the
old ones), trains a challenger, logs it as an MLflow run, scores the champion on the *challenger's*
test split (the stable hash split guarantees the champion never trained on those rows, except
rows the champion saw before a ``split_seed`` change) and promotes the challenger -- a new
registry version with the alias -- only if it is better on ``mlflow.promote_metric``.
"""

from __future__ import annotations

from typing import Any, Callable, Sequence

from lucid_core.errors import LucidInputError
from lucid_core.surrogate.features import FeatureSample


def train_log_promote(samples: Sequence[FeatureSample], cfg: Any, *, lake_version: int | None = None,
                      data_info: dict | None = None, progress: bool = False, run_name: str | None = None) -> dict:
    """Train on ``samples``, log the run, promote if better than the champion. JSON-ready result:

    ``decision`` ("promoted" | "kept"), ``reason``, ``run_id``, ``model_uri``, ``version`` (new
    registry version or None), ``champion_version`` (after the decision), ``metrics`` (challenger,
    all splits), ``champion_on_split`` (old champion's test metrics on the same split, or None).
    """
    from lucid_core.surrogate import registry as reg
    from lucid_core.surrogate.train import evaluate_model, train_surrogate

    scfg, mcfg = cfg.surrogate, cfg.mlflow
    res = train_surrogate(samples, scfg, progress=progress)
    by_id = {s.sample_id: s for s in samples}
    test = [by_id[i] for i in res.split_ids["test"]]
    params = {"n_samples": len(samples), **{f"n_{k}": len(v) for k, v in res.split_ids.items()}}
    params.update({f"data.{k}": v for k, v in (data_info or {}).items() if isinstance(v, (int, float, str))})
    run_id, uri = reg.log_training_run(res.model, res.metrics, mcfg, surrogate_cfg=scfg, test_ids=res.split_ids["test"],
                                       lake_version=lake_version, params=params, run_name=run_name)
    challenger = {k.removeprefix("test_"): v for k, v in res.metrics.items() if k.startswith("test_")}
    champ = reg.load_registered(mcfg)
    champ_on_split = None
    if champ is None:
        promote, reason = True, "no champion yet"
    else:
        champ_on_split = evaluate_model(champ.net, test, scfg.threshold)
        promote = reg.better(challenger, champ_on_split, mcfg.promote_metric)
        key = "loss" if mcfg.promote_metric == "test_loss" else mcfg.promote_metric
        reason = (f"{mcfg.promote_metric} {challenger.get(key):.4f} vs champion v{champ.version} "
                  f"{champ_on_split.get(key):.4f} on the same {len(test)}-sample test split")
    version = reg.register(mcfg, uri, alias=mcfg.alias) if promote else None
    return {
        "decision": "promoted" if promote else "kept",
        "reason": reason,
        "run_id": run_id,
        "model_uri": uri,
        "version": version,
        "champion_version": version if promote else (champ.version if champ else None),
        "previous_champion": champ.version if champ else None,
        "metrics": res.metrics,
        "champion_on_split": champ_on_split,
        "lake_version": lake_version,
        "epochs": res.epochs,
        "_model": res.model,
    }


def retrain(cfg: Any, lake: Any, *, env_loader: Callable | None = None, progress: bool = False) -> dict:
    """Retrain from every usable lake row; see the module docstring. Too few rows or one class:
    ``decision = "skipped"`` with the reason (the champion stays), never an exception."""
    from lucid_core.surrogate.dataset import load_lake_samples
    from lucid_core.surrogate.registry import load_registered

    samples, info = load_lake_samples(lake, env_loader=env_loader)
    champ = None
    try:
        champ = load_registered(cfg.mlflow)
    except Exception:  # a broken registry must not stop the retrain; comparison handles None
        champ = None
    since = champ.lake_version if champ else None
    n_new = None
    if since is not None:
        try:
            n_new = info["n_rows"] - lake.count("evaluations", version=since)
        except Exception:
            n_new = None
    base = {"lake_version": info["lake_version"], "champion_lake_version": since, "new_rows": n_new,
            "n_rows": info["n_rows"], "n_used": info["n_used"], "skipped_envs": info["skipped"]}
    try:
        out = train_log_promote(samples, cfg, lake_version=info["lake_version"],
                                data_info={"n_rows": info["n_rows"], "n_envs": len(info["envs"])},
                                progress=progress, run_name="retrain")
    except LucidInputError as e:
        return {**base, "decision": "skipped", "reason": str(e),
                "champion_version": champ.version if champ else None}
    out.pop("_model", None)
    return {**base, **out}
