"""Evaluation: one-shot metrics and baselines, closed-loop execution of a plan, and the design
comparison of the paper (LUCID against Separated TP/RRM, docs/evaluation.md)."""

from lucid_core.eval.baselines import BASELINES, lucid_wireless, separated_tp_rrm
from lucid_core.eval.compare import DESIGNS, Trial, compare_designs, run_comparison, run_trial, summarize
from lucid_core.eval.execution import Execution, execute_plan, serve_largest_subset
from lucid_core.eval.metrics import EvalMetrics, metrics

__all__ = ["BASELINES", "DESIGNS", "EvalMetrics", "Execution", "Trial", "compare_designs", "execute_plan",
           "lucid_wireless", "metrics", "run_comparison", "run_trial", "separated_tp_rrm", "serve_largest_subset",
           "summarize"]
