"""Leave-one-twin-out evaluation of FastConfigNet: how it does on a warehouse layout it never saw.

For each twin, a fresh model is trained on the other twins' samples with the same recipe as the
random split (``train.train_on``: early stopping on a stratified val split drawn from the training
twins, the decision threshold chosen on that val split) and tested on every sample of the held-out
twin. The random split's test rows share twins with its training rows, so it measures
interpolation between seen layouts; a fold's test here measures transfer to a new one.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from typing import Callable, Mapping, Sequence

import numpy as np

from lucid_core.surrogate.dataset import check_trainable, leave_one_twin_out, train_val_split
from lucid_core.surrogate.features import FeatureSample
from lucid_core.surrogate.metrics import classification_metrics
from lucid_core.surrogate.model import FastConfigNet


@dataclass
class FoldResult:
    """One held-out twin: test metrics (``classification_metrics`` keys), the fold's model, sizes,
    the last epoch, the training wall time (s) and the test predictions P(fail) with labels."""

    held_out: str
    metrics: dict[str, float]
    model: FastConfigNet
    n_train: int
    n_val: int
    epochs: int
    train_s: float
    p_fail: np.ndarray = field(repr=False, default_factory=lambda: np.zeros(0))
    labels: np.ndarray = field(repr=False, default_factory=lambda: np.zeros(0))


def run_loto(samples_by_twin: Mapping[str, Sequence[FeatureSample]], scfg, *, val_frac: float | None = None,
             only: Sequence[str] | None = None, on_fold: Callable[[FoldResult], None] | None = None) -> list[FoldResult]:
    """Train and test one model per held-out twin (``only``: a subset of the twins to hold out).

    ``scfg``: the ``[surrogate]`` section (model sizes, ``train.*`` recipe, ``threshold`` the
    cut on the re-centred P(fail)); ``val_frac`` (default ``scfg.train.val_frac``) of the training
    twins' samples, stratified by the id hash, picks the epoch and the threshold; the held-out
    twin is never looked at before its test. ``on_fold`` is called after each fold (progress).
    Raises ``LucidInputError`` when a fold's training set is too small or one class only.
    """
    vf = scfg.train.val_frac if val_frac is None else val_frac
    from lucid_core.surrogate.train import train_on

    out = []
    for held, train, test in leave_one_twin_out(samples_by_twin):
        if only is not None and held not in only:
            continue
        check_trainable(np.array([s.label for s in train]), min_samples=scfg.train.min_samples)
        tr, va = train_val_split(train, val_frac=vf, split_seed=scfg.train.split_seed)
        t0 = time.perf_counter()
        model, _, epochs = train_on(tr, va, scfg)
        secs = time.perf_counter() - t0
        p = model.predict_failure(test)
        y = np.array([s.label for s in test])
        res = FoldResult(held, classification_metrics(p, y, scfg.threshold), model, len(tr), len(va), epochs, secs,
                         p, y)
        out.append(res)
        if on_fold is not None:
            on_fold(res)
    return out


def pooled_metrics(folds: Sequence[FoldResult], threshold: float = 0.5) -> dict[str, float]:
    """Metrics over every fold's test predictions together (each sample once: a micro average)."""
    p = np.concatenate([f.p_fail for f in folds])
    y = np.concatenate([f.labels for f in folds])
    return classification_metrics(p, y, threshold)
