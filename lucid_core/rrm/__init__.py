"""Per-slot RRM validator of the paper (Sec. III-A, Alg. 1) and its exhaustive oracle.

Units: gains |h|^2 linear, rates bit/s, bandwidth Hz, PSDs and noise W/Hz. See docs/rrm.md.
"""

from lucid_core.rrm.association import solve_slot, validate_inputs
from lucid_core.rrm.bandwidth import allocate_bandwidth, optimal_beta
from lucid_core.rrm.diagnostics import Diagnosis, diagnose
from lucid_core.rrm.instance import RrmInstance, parse_instance, parse_instances
from lucid_core.rrm.oracle import oracle
from lucid_core.rrm.power import coupling, least_power, least_power_batch, spectral_radius
from lucid_core.rrm.result import RrmResult

__all__ = [
    "Diagnosis",
    "RrmInstance",
    "RrmResult",
    "allocate_bandwidth",
    "coupling",
    "diagnose",
    "least_power",
    "least_power_batch",
    "optimal_beta",
    "oracle",
    "parse_instance",
    "parse_instances",
    "solve_slot",
    "spectral_radius",
    "validate_inputs",
]
