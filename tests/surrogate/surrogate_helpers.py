"""Shared helpers of the surrogate tests: a tiny analytic twin and a tiny model config."""

from __future__ import annotations

import numpy as np

from lucid_core.config import load_config

TINY = [
    "surrogate.model.hidden=8", "surrogate.model.cnn_channels=[4, 8]", "surrogate.model.head_hidden=16",
    "surrogate.model.gnn_layers=1", "surrogate.train.max_epochs=3", "surrogate.train.batch_size=16",
    "surrogate.train.min_samples=12", "surrogate.train.torch_threads=1", "surrogate.train.patience=2",
    "surrogate.samples.robots_min=2", "surrogate.samples.robots_max=8", "surrogate.samples.rate_min_mbps=2.0",
    "surrogate.samples.rate_max_mbps=90.0", "surrogate.samples.time_limit_s=5.0",
]


def tiny_cfg(tmp=None, extra=()):
    sets = list(TINY) + list(extra)
    if tmp is not None:
        sets += [f'mlflow.tracking_uri="sqlite:///{tmp}/mlflow.db"',
                 f'mlflow.artifact_root="{tmp}/artifacts"', f'pipeline.lake_root="{tmp}/lake"']
    return load_config(None, sets)


def random_candidates(senv, n, seed=0, label_fn=None):
    from lucid_core.surrogate.features import Candidate

    rng = np.random.default_rng(seed)
    out = []
    for k in range(n):
        I = int(rng.integers(2, 9))
        nodes = rng.choice(senv.n_nodes, 2 * I, replace=False)
        r = float(rng.uniform(2, 40)) * 1e6
        lab = float(label_fn(I, r)) if label_fn else float(k % 2)
        out.append(Candidate(senv.env_id, nodes[:I], nodes[I:], r, 20e6, 1e-8, 2e-20, label=lab))
    return out
