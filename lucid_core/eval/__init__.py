"""Metrics and baselines of the experiments: Separated TP/RRM (CBS then RRM per slot) vs LUCID."""

from lucid_core.eval.baselines import BASELINES, lucid_wireless, separated_tp_rrm
from lucid_core.eval.metrics import EvalMetrics, metrics

__all__ = ["BASELINES", "EvalMetrics", "lucid_wireless", "metrics", "separated_tp_rrm"]
