"""The result files the report expects, in page order (``docs/results/<name>.csv`` + meta).

Each entry is a name or a ``prefix_*`` pattern with the intro line a reader needs (what it shows,
the paper's section and figure), the command that writes it and why it may be missing. A result
file that matches no entry is still shown, after these, under "Other results". One place to add
a new measured table: one ``Expected(...)`` line here.
"""

from __future__ import annotations

import fnmatch
from dataclasses import dataclass


@dataclass(frozen=True)
class Expected:
    pattern: str      # a result name, or a glob such as ``rescue_*``
    title: str
    intro: str
    refresh: str      # the command that writes it
    why_empty: str    # shown when no file matches


EXPECTED: tuple[Expected, ...] = (
    Expected("phases", "Four phases: LUCID against Separated TP/RRM and Fixed UE/QoS",
             "The paper's multi-phase scenario (Sec. VI, 'Multi-phase scenarios', the timeline figure): per phase "
             "(I: 10 robots at the highest rate, II: 5 more, III: the scene changes, IV: 15 Mbit/s fixed) the "
             "requested and chosen robot count and rate, goal-reaching ratio and job throughput of each design.",
             "lucid eval phases --twin TWIN --result-dir docs/results",
             "no four-phase result file yet: the multi_phase flow / `lucid eval phases` (issue 16, item 1) writes it"),
    Expected("runtime_qos_*", "Runtime and maximum achievable rate against the robot count",
             "The paper's runtime figure (mean time to decide a plan's feasibility) and QoS figure (maximum "
             "achievable uplink rate per robot) for 4 to 20 robots, CBS, ECBS, wireless CBS/ECBS, the default "
             "planner and FastConfigNet screening, with 95 % confidence intervals over seeds (Sec. VI, "
             "'Performance of FastConfigNet').",
             "python benchmarks/runtime_qos.py --env both --out docs/results",
             "no runtime/QoS result file yet: the runtime and QoS benchmark (issue 16, item 2) writes "
             "runtime_qos_<env> for the routes-matter twin and the MovingAI warehouse"),
    Expected("surrogate_loto", "FastConfigNet on layouts it never saw (leave one twin out)",
             "Accuracy and F1 of FastConfigNet trained on 7 of 8 twins and tested on the 8th, beside the random "
             "split and the paper's 0.9905 / 0.9822 (Sec. VI, 'Performance of FastConfigNet').",
             "python benchmarks/surrogate.py --loto",
             "no leave-one-twin-out result file yet (issue 16, item 3)"),
    Expected("surrogate_fewshot", "FastConfigNet few-shot adaptation to a changed scene",
             "The paper's few-shot figure (Fig. 'Few-shot learning for scene adaptation'): accuracy, F1 and test "
             "loss after fine-tuning on 0, 50, 200 and 500 samples of a changed layout, including the zero-shot "
             "drop on a layout the model never saw.",
             "python benchmarks/surrogate.py --loto (the few-shot part; not with --no-fewshot)",
             "no few-shot result file yet (issue 16, item 3)"),
    Expected("comparison_*", "Design comparison (benchmark runs)",
             "LUCID against Separated TP/RRM in closed-loop execution, from a benchmark run written as a result "
             "file (the lake's own trials are shown in the comparison section above).",
             "python benchmarks/compare.py --robots 8,16 --rates 3,9,15 --seeds 2 --results",
             "no comparison result file: the lake's trials above are the comparison of this installation"),
    Expected("rescue_*", "Rescue: wireless planners where planning routes alone fails",
             "Instances whose start and goal are radio-feasible but whose CBS plan fails the RRM validator: the "
             "share each wireless planner variant rescues with a plan verified at every slot, and its time "
             "(the paper's wireless CBS, Sec. V; docs/planning.md).",
             "python benchmarks/rescue.py --results",
             "no rescue result file yet"),
    Expected("rrm_oracle", "RRM validator against the exhaustive oracle",
             "The paper compares the RRM association search with a small-instance exhaustive oracle (Sec. VI): "
             "on random small slots, the share of oracle-feasible slots the search also solves and the gap of "
             "its sum-PSD objective.",
             "python benchmarks/rrm.py --results",
             "no RRM-versus-oracle result file yet"),
    Expected("intent_table1", "Intent-to-configuration reliability (the paper's Table I)",
             "How reliably a backend maps an operator's request to the intended configuration schema: overall "
             "accuracy, raw validator rejection, semantic escape, injection and ambiguous/conflicting accuracy, "
             "per request set and backend, beside the paper's Table I.",
             "python benchmarks/intent.py --results",
             "no intent reliability result file yet"),
)


def match(name: str) -> Expected | None:
    """The first entry whose pattern matches the result ``name``."""
    for e in EXPECTED:
        if fnmatch.fnmatchcase(name, e.pattern):
            return e
    return None
