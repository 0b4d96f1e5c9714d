"""Leave-one-twin-out: the split never lets a held-out twin's sample into training, and the fold
loop trains one model per twin with the random split's recipe."""

from __future__ import annotations

import math

import numpy as np
import pytest
import torch

from lucid_core.errors import LucidInputError
from lucid_core.surrogate.dataset import leave_one_twin_out, train_val_split
from lucid_core.surrogate.features import FeatureSample, featurize
from lucid_core.surrogate.loto import pooled_metrics, run_loto
from lucid_core.surrogate.synthetic import grid_twin

from surrogate_helpers import random_candidates, tiny_cfg

torch.set_num_threads(1)


def _stub(env, k, label):
    z = np.zeros(1, np.float32)
    return FeatureSample(z, z, np.zeros((2, 0), np.int64), z, z, float(label), sample_id=f"{env}:{k}", env_id=env)


def test_every_twin_is_held_out_once_and_never_trained_on():
    data = {t: [_stub(t, k, k % 2) for k in range(n)] for t, n in (("A", 5), ("B", 7), ("C", 3))}
    data["B"].append(_stub("B", 99, math.nan))  # a planner time-out: in no fold
    folds = list(leave_one_twin_out(data))
    assert [h for h, _, _ in folds] == ["A", "B", "C"]
    for held, train, test in folds:
        assert {s.env_id for s in test} == {held}
        assert held not in {s.env_id for s in train}
        assert len(train) + len(test) == 15
        assert all(np.isfinite(s.label) for s in train + test)
    assert sum(len(t) for _, _, t in folds) == 15  # each labelled sample is tested exactly once


def test_bad_twin_sets_are_input_errors():
    with pytest.raises(LucidInputError, match="at least 2 twins"):
        list(leave_one_twin_out({"A": [_stub("A", 0, 1)]}))
    with pytest.raises(LucidInputError, match="no labelled samples"):
        list(leave_one_twin_out({"A": [_stub("A", 0, 1)], "B": [_stub("B", 0, math.nan)]}))
    dup = _stub("A", 0, 1)
    with pytest.raises(LucidInputError, match="in twins"):
        list(leave_one_twin_out({"A": [dup], "B": [dup]}))


def test_train_val_split_is_stable_stratified_and_disjoint():
    rng = np.random.default_rng(1)
    ss = [_stub("A", k, rng.random() < 0.3) for k in range(2000)]
    tr, va = train_val_split(ss, val_frac=0.1)
    assert len(tr) + len(va) == 2000 and not {s.sample_id for s in tr} & {s.sample_id for s in va}
    assert abs(len(va) / 2000 - 0.1) < 0.02
    assert abs(np.mean([s.label for s in va]) - np.mean([s.label for s in ss])) < 0.05
    tr2, va2 = train_val_split(ss[::-1], val_frac=0.1)  # order does not matter, only the ids
    assert {s.sample_id for s in va2} == {s.sample_id for s in va}
    # a rare class still reaches val
    rare = [_stub("A", k, k < 3) for k in range(20)]
    tr3, va3 = train_val_split(rare, val_frac=0.01)
    assert any(s.label == 1 for s in va3) and any(s.label == 1 for s in tr3)


def test_run_loto_trains_one_model_per_held_out_twin():
    cfg = tiny_cfg(extra=["surrogate.train.max_epochs=2"])
    data = {}
    for k, t in enumerate("ABC"):
        _, senv = grid_twin(t, shape=(8, 10), n_bs=2)
        cands = random_candidates(senv, 24, seed=k, label_fn=lambda i, r: i * r > 120e6)
        data[t] = [featurize(senv, c) for c in cands]
    seen = []
    folds = run_loto(data, cfg.surrogate, val_frac=0.2, only=["A", "C"], on_fold=lambda f: seen.append(f.held_out))
    assert seen == ["A", "C"] == [f.held_out for f in folds]  # `only` skips B's fold
    assert folds[0].model is not folds[1].model  # a fresh model per fold
    for f in folds:
        assert f.metrics["n"] == 24 and f.n_train + f.n_val == 48 and f.n_val > 0
        assert 0.0 <= f.metrics["accuracy"] <= 1.0 and len(f.p_fail) == 24
    assert pooled_metrics(folds)["n"] == 48
