"""A multi-phase run as the report's result files: ``phases.csv`` + ``phases.meta.json`` and
``phases_timeline.png`` (``lucid_core.eval.results``), with the paper's description of each phase."""

from __future__ import annotations

from pathlib import Path
from typing import Any

#: the paper's Sec. VI, "Multi-phase scenarios" (it gives no table, only these outcomes)
PAPER = {
    "I": "10 UEs at the highest throughput; all schemes keep the uplink QoS above the threshold",
    "II": "5 more robots: 15 UEs at 15 Mbit/s infeasible; LUCID keeps all 15 robots at 8 Mbit/s",
    "III": "boxes removed / racks moved, twin re-converted and re-traced; baselines without a scene update miss "
           "the QoS, LUCID keeps 15 robots by lowering the QoS further",
    "IV": "15 Mbit/s fixed, count adjusted; both baselines fail to guarantee QoS in deep fading, LUCID reroutes",
    "fixed_baseline": "Fixed UE/QoS: 10 robots at 15 Mbit/s in every phase",
    "separated_baseline": "Separated TP/RRM: CBS then RRM at LUCID's count and QoS of each phase",
}

COLUMNS = ("phase_label", "request", "design", "scene", "schema", "requested_robots", "requested_rate_mbps",
           "chosen_robots", "chosen_rate_mbps", "search_feasible", "committed", "goal_ratio", "job_throughput",
           "service_throughput_mbps", "rrm_failure_rate", "outcome", "radio_map_id", "plan_radio_map_id", "run_id")


def write_phase_result(run: Any, out_dir: Path | str, *, command: str) -> Path:
    """Write ``run`` (a ``PhaseRun``) into ``out_dir`` (module docstring); returns the CSV path."""
    from lucid_core.eval.figures import plot_phase_timeline
    from lucid_core.eval.results import write_result

    out_dir = Path(out_dir)
    rows = [{"phase": r["phase_label"], **{c: r[c] for c in COLUMNS if c != "phase_label"}} for r in run.rows]
    png = plot_phase_timeline(out_dir / "phases_timeline.png", run.rows,
                              title=f"multi-phase scenario, run {run.run_id[:12]}")
    return write_result("phases", rows, title="Multi-phase scenario: LUCID vs Separated TP/RRM vs Fixed UE/QoS",
                        command=command, out_dir=out_dir, twin_ids=run.twin_ids, figures=[png.name], paper=PAPER,
                        notes="one closed-loop trial per phase and design, from the starts and goals LUCID's "
                              "search verified; baselines plan on the original twin from the first scene edit on",
                        extra={"run_id": run.run_id, "scenes": run.scenes})
