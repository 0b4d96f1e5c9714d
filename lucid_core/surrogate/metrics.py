"""Classification metrics of the surrogate: accuracy, F1, AUROC, BCE loss (numpy, no sklearn).

Positive class = *failure* (label 1), as the head predicts the failure probability; F1 is the F1
of the failure class, matching the paper's reporting of a model that must catch infeasible points.
"""

from __future__ import annotations

import numpy as np
from scipy.stats import rankdata


def bce(p_fail: np.ndarray, y: np.ndarray, eps: float = 1e-7) -> float:
    """Mean (unweighted) binary cross-entropy, nats."""
    p = np.clip(np.asarray(p_fail, dtype=np.float64), eps, 1 - eps)
    y = np.asarray(y, dtype=np.float64)
    return float(-np.mean(y * np.log(p) + (1 - y) * np.log(1 - p))) if len(y) else float("nan")


def auroc(p_fail: np.ndarray, y: np.ndarray) -> float:
    """Area under the ROC curve (Mann-Whitney U with tie-averaged ranks); nan with one class."""
    y = np.asarray(y) > 0.5
    n1, n0 = int(y.sum()), int((~y).sum())
    if n1 == 0 or n0 == 0:
        return float("nan")
    r = rankdata(p_fail)
    return float((r[y].sum() - n1 * (n1 + 1) / 2) / (n1 * n0))


def classification_metrics(p_fail: np.ndarray, y: np.ndarray, threshold: float = 0.5) -> dict[str, float]:
    """``accuracy``, ``f1`` (failure class), ``precision``, ``recall``, ``auroc``, ``loss`` and
    ``n``, ``pos_frac`` (share of failures) of predictions ``p_fail`` against labels ``y``."""
    p = np.asarray(p_fail, dtype=np.float64)
    y = np.asarray(y, dtype=np.float64) > 0.5
    yhat = p >= threshold
    tp = int((yhat & y).sum())
    fp = int((yhat & ~y).sum())
    fn = int((~yhat & y).sum())
    prec = tp / (tp + fp) if tp + fp else 0.0
    rec = tp / (tp + fn) if tp + fn else 0.0
    f1 = 2 * prec * rec / (prec + rec) if prec + rec else 0.0
    return {
        "accuracy": float((yhat == y).mean()) if len(y) else float("nan"),
        "f1": float(f1),
        "precision": float(prec),
        "recall": float(rec),
        "auroc": auroc(p, y),
        "loss": bce(p, y),
        "n": float(len(y)),
        "pos_frac": float(y.mean()) if len(y) else float("nan"),
    }
