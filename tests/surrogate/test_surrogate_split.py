"""Stable stratified split and training-set guards."""

from __future__ import annotations

import numpy as np
import pytest

from lucid_core.errors import LucidInputError
from lucid_core.surrogate.dataset import check_trainable, stratified_split
from lucid_core.surrogate.metrics import auroc, classification_metrics


def test_split_is_stratified_and_stable():
    rng = np.random.default_rng(0)
    ids = [f"e{k}" for k in range(3000)]
    y = (rng.random(3000) < 0.3).astype(float)
    sp = stratified_split(ids, y, val_frac=0.15, test_frac=0.15)
    assert len(set(sp.train) | set(sp.val) | set(sp.test)) == 3000
    for part in (sp.val, sp.test):
        assert abs(len(part) / 3000 - 0.15) < 0.03
        assert abs(y[part].mean() - 0.3) < 0.05
    # growing the data set never moves an old row to another split
    ids2 = ids + [f"new{k}" for k in range(1000)]
    y2 = np.concatenate([y, (rng.random(1000) < 0.5).astype(float)])
    sp2 = stratified_split(ids2, y2, val_frac=0.15, test_frac=0.15)
    assert set(sp.test) <= set(sp2.test) and set(sp.train) <= set(sp2.train)


def test_rare_class_reaches_every_split():
    ids = [f"r{k}" for k in range(40)]
    y = np.zeros(40)
    y[:4] = 1
    sp = stratified_split(ids, y, val_frac=0.15, test_frac=0.15)
    for part in (sp.train, sp.val, sp.test):
        assert y[part].sum() >= 1


def test_too_few_or_one_class():
    with pytest.raises(LucidInputError, match="at least 20"):
        check_trainable(np.array([0, 1] * 5))
    with pytest.raises(LucidInputError, match="one class"):
        check_trainable(np.zeros(100))


def test_metrics():
    y = np.array([0, 0, 1, 1])
    assert auroc(np.array([0.1, 0.2, 0.8, 0.9]), y) == 1.0
    assert auroc(np.array([0.9, 0.8, 0.2, 0.1]), y) == 0.0
    m = classification_metrics(np.array([0.1, 0.6, 0.8, 0.4]), y)
    assert m["accuracy"] == 0.5 and abs(m["f1"] - 0.5) < 1e-12
