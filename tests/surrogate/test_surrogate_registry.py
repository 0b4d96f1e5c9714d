"""Must show: train a few steps on a small lake generated with the real solver, log to a temporary
MLflow store, register, alias @champion, load models:/fastconfignet@champion, same predictions."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from lucid_core.lake import Lake, evaluation_record
from lucid_core.surrogate.dataset import load_lake_samples
from lucid_core.surrogate.samples import draw_points, label_points
from lucid_core.surrogate.synthetic import grid_twin

from surrogate_helpers import tiny_cfg

torch.set_num_threads(1)


@pytest.fixture(scope="module")
def small_lake(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("sg_lake")
    cfg = tiny_cfg(tmp)
    env, senv = grid_twin("rt0", shape=(10, 14), n_bs=2)
    pts = draw_points(env.graph, cfg.surrogate.samples, 48, seed=3, d_min_m=cfg.nav.d_min_m)
    labelled = label_points(env, pts, cfg)
    lake = Lake.from_config(cfg)
    lake.upsert("evaluations", [evaluation_record(lake, ev, op, env, source="test") for op, ev in labelled])
    return cfg, lake, senv, labelled


def test_lake_has_both_verdicts(small_lake):
    _, lake, senv, labelled = small_lake
    samples, info = load_lake_samples(lake, env_loader=lambda eid: senv)
    assert info["n_used"] == len(labelled) == len(samples)
    y = np.array([s.label for s in samples])
    assert 0 < y.sum() < len(y), "the generated lake must hold feasible and infeasible points"
    assert {s.sample_id for s in samples} == set(lake.read("evaluations", columns=["evaluation_id"]).column(0).to_pylist())


def test_train_register_alias_roundtrip(small_lake):
    import mlflow

    from lucid_core.surrogate.registry import champion_version, load_registered, tracking
    from lucid_core.surrogate.retrain import train_log_promote

    cfg, lake, senv, _ = small_lake
    assert load_registered(cfg.mlflow) is None  # empty registry: no champion, no crash
    samples, info = load_lake_samples(lake, env_loader=lambda eid: senv)
    out = train_log_promote(samples, cfg, lake_version=info["lake_version"])
    assert out["decision"] == "promoted" and out["reason"] == "no champion yet"
    for k in ("test_accuracy", "test_f1", "test_auroc", "test_loss"):
        assert k in out["metrics"]
    reg = load_registered(cfg.mlflow)  # models:/fastconfignet@champion
    assert reg is not None and reg.version == out["version"] == str(champion_version(cfg.mlflow).version)
    assert reg.lake_version == info["lake_version"]
    want = out["_model"].predict_failure(samples)
    assert np.allclose(reg.net.predict_failure(samples), want, atol=1e-6)
    # the generic pyfunc loader gives the same network; requirements are explicit pins
    with tracking(cfg.mlflow):
        pm = mlflow.pyfunc.load_model(f"models:/{cfg.mlflow.model_name}@champion")
        run = mlflow.get_run(reg.run_id)
        local = mlflow.artifacts.download_artifacts(reg.uri)
    assert np.allclose(pm.unwrap_python_model().net.predict_failure(samples), want, atol=1e-6)
    assert run.data.tags["lake_version"] == str(info["lake_version"])
    reqs = open(f"{local}/requirements.txt").read()
    assert "torch==" in reqs and "torch-geometric==" in reqs

    # a second run on the same rows is compared on the same test split: the decision is explicit
    out2 = train_log_promote(samples, cfg, lake_version=info["lake_version"])
    assert out2["decision"] in ("promoted", "kept") and "same" in out2["reason"]
    now = load_registered(cfg.mlflow)
    assert now.version == (out2["version"] if out2["decision"] == "promoted" else out["version"])

