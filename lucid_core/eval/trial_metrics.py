"""The paper's closed-loop metrics of one executed trial (Sec. VI, "Comparison with Separated TP/RRM").

Notation: I the robots of the trial (committed, or requested for the *_requested variants), T_x the
executed slots, dt the slot length (s), R_i the required rate (bit/s), s_i(t) = 1 when robot i was
served in slot t, rho_i(t) its PSD (W/Hz) and beta_i(t) its bandwidth (Hz). A trial's duration
T_job is the slot at whose end its last robot reached its goal when every robot did, else the
execution horizon (a deadlocked fleet completes nothing more until then). The paper gives the
metric names, not their formulas; these are the choices, written down in docs/evaluation.md.
"""

from __future__ import annotations

import numpy as np


def transmit_power_dbm(ex) -> float:
    """Mean transmit power per robot and executed slot, in dBm:
    10 log10(1e3 * (1 / (|I| T_x)) sum_t sum_i s_i(t) rho_i(t) beta_i(t)); an unserved robot sends 0 W.
    -inf when nothing was sent."""
    watts = [p * b for s in ex.slots for p, b in zip(s.power_psd, s.bandwidth_hz)]
    if not watts:
        return float("nan")
    mean_w = float(np.mean(watts))
    return 10 * np.log10(mean_w * 1e3) if mean_w > 0 else float("-inf")


def distance_travelled_m(ex) -> float:
    """Mean distance travelled per robot, metres: (1 / |I|) sum_i sum_t ||x_i(t+1) - x_i(t)||."""
    return float(np.mean(ex.travelled_m)) if ex.travelled_m else 0.0


def distance_remaining_m(ex, graph, goals: list[int]) -> float:
    """Mean shortest-path distance left to the goal at the end, metres: (1 / |I|) sum_i d(x_i(T_x), g_i)
    along the nav graph's edge lengths."""
    from scipy.sparse import csr_matrix
    from scipy.sparse.csgraph import dijkstra

    if not goals:
        return 0.0
    n = graph.n_nodes
    M = csr_matrix((np.asarray(graph.lengths, float), np.asarray(graph.indices), np.asarray(graph.indptr)),
                   shape=(n, n))
    uniq = sorted(set(int(g) for g in goals))
    D = dijkstra(M, directed=False, indices=uniq)
    row = {g: k for k, g in enumerate(uniq)}
    return float(np.mean([D[row[int(g)], int(x)] for x, g in zip(ex.final_nodes, goals)]))


def job_duration_s(ex, slot_s: float) -> float:
    """T_job * dt, seconds (module docstring)."""
    if all(ex.reached):
        return max(max(ex.arrival_slot) + 1, 1) * slot_s
    return max(ex.horizon, 1) * slot_s


def qos_job_throughput(ex, rates_bps: np.ndarray, slot_s: float) -> float:
    """QoS-weighted job throughput, Mbit/s per minute: 60 * sum_{i reached} R_i / 1e6 / (T_job dt).
    Each completed job counts with the uplink rate it was guaranteed."""
    done = np.asarray(ex.reached, bool)
    return float(60.0 * np.asarray(rates_bps, float)[done].sum() / 1e6 / job_duration_s(ex, slot_s))


def qos_service_throughput(ex, rates_bps: np.ndarray) -> float:
    """QoS-weighted service throughput, Mbit/s: (1 / T_x) sum_t sum_i s_i(t) R_i / 1e6, the uplink
    the fleet actually received per slot at its required rates."""
    if not ex.slots:
        return 0.0
    R = np.asarray(rates_bps, float)
    served = np.array([s.served for s in ex.slots], bool)
    return float((served * R[None, :]).sum(axis=1).mean() / 1e6)


def rrm_failure_rate(ex) -> float:
    """Deadlock-aware RRM failure rate: 1 for a trial that deadlocked or ran out of horizon (the
    penalty), else the share of executed slots in which the RRM could not serve every robot."""
    if ex.deadlocked or ex.horizon_hit:
        return 1.0
    if not ex.slots:
        return 0.0
    return float(np.mean([not all(s.served) for s in ex.slots]))


def goal_reaching_ratio(ex, n_robots: int | None = None) -> float:
    """Robots at their goals at the end / robots (the trial's own, or ``n_robots`` requested)."""
    n = len(ex.reached) if n_robots is None else n_robots
    return float(sum(ex.reached)) / n if n else 0.0


def trial_metrics(ex, graph, goals: list[int], rates_bps: np.ndarray, slot_s: float, requested: int) -> dict:
    """Every metric of one trial (committed robots), plus the ratios over the requested robots."""
    m = {
        "transmit_power_dbm": transmit_power_dbm(ex),
        "distance_travelled_m": distance_travelled_m(ex),
        "distance_remaining_m": distance_remaining_m(ex, graph, goals),
        "qos_job_throughput": qos_job_throughput(ex, rates_bps, slot_s),
        "qos_service_throughput_mbps": qos_service_throughput(ex, rates_bps),
        "rrm_failure_rate": rrm_failure_rate(ex),
        "goal_reaching_ratio": goal_reaching_ratio(ex),
        "goal_reaching_ratio_requested": goal_reaching_ratio(ex, requested),
        "deadlocked": bool(ex.deadlocked),
        "horizon_hit": bool(ex.horizon_hit),
        "executed_slots": ex.n_slots,
        "committed": len(ex.reached),
        "requested": int(requested),
    }
    m["qos_service_throughput_per_requested_mbps"] = (m["qos_service_throughput_mbps"] / requested) if requested else 0.0
    return m
