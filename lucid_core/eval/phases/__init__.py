"""The paper's multi-phase scenario (Sec. VI, Fig. 3): requests one a phase (``requests``), the
Phase III scene change as a real, cached edit of the twin (``edited_twin``), the agent, the search
and the closed-loop execution of LUCID and both baselines (``run``), the transcript (``transcript``)."""

from lucid_core.eval.phases.requests import (
    DEFAULT_REQUESTS,
    MAX_PHASES,
    PhaseRequest,
    SceneEdit,
    parse_requests,
    read_requests,
)
from lucid_core.eval.phases.run import DESIGNS, FIXED_RATE_MBPS, FIXED_ROBOTS, PhaseRun, run_id_of, run_phases
from lucid_core.eval.phases.transcript import format_transcript, read_run

__all__ = ["DEFAULT_REQUESTS", "DESIGNS", "FIXED_RATE_MBPS", "FIXED_ROBOTS", "MAX_PHASES", "PhaseRequest", "PhaseRun",
           "SceneEdit", "format_transcript", "parse_requests", "read_requests", "read_run", "run_id_of", "run_phases"]
