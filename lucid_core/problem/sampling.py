"""Seeded start and goal sampling on a nav graph.

Starts are distinct nodes at least ``d_min_m`` apart (so slot 0 already satisfies the safety
distance of Eq. (2)); goals likewise; each robot's goal differs from its start and lies in the
start's connected component (the largest one, so every robot can reach every goal).
"""

from __future__ import annotations

import numpy as np
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import connected_components

from lucid_core.errors import LucidInputError


def largest_component(graph) -> np.ndarray:
    """Node ids of the graph's largest connected component (sorted)."""
    n = graph.n_nodes
    adj = csr_matrix((np.ones(len(graph.indices)), graph.indices, graph.indptr), shape=(n, n))
    _, labels = connected_components(adj, directed=False)
    biggest = np.bincount(labels).argmax()
    return np.flatnonzero(labels == biggest)


def _spread(candidates: np.ndarray, n: int, positions: np.ndarray, d_min: float, forbid=None) -> list[int]:
    """Greedily take nodes from ``candidates`` (already shuffled) keeping pairwise >= d_min."""
    chosen: list[int] = []
    for v in candidates:
        if forbid is not None and forbid(len(chosen), int(v)):
            continue
        if chosen:
            d = np.linalg.norm(positions[chosen] - positions[v], axis=1)
            if np.any(d < d_min - 1e-9):
                continue
        chosen.append(int(v))
        if len(chosen) == n:
            break
    return chosen


def sample_starts_goals(graph, n_robots: int, *, seed: int = 0, d_min_m: float = 0.0,
                        field: str = "problem.robots") -> tuple[list[int], list[int]]:
    """``n_robots`` (start, goal) node pairs, reproducible from ``seed``.

    Raises ``LucidInputError(field)`` when the graph cannot hold that many robots at ``d_min_m``.
    """
    if n_robots < 1:
        raise LucidInputError(field, f"need at least 1 robot, got {n_robots}")
    comp = largest_component(graph)
    if len(comp) < 2 * n_robots:
        raise LucidInputError(
            field, f"cannot place {n_robots} robots: the nav graph's largest component has "
            f"{len(comp)} nodes (need at least {2 * n_robots} for distinct starts and goals)")
    rng = np.random.default_rng(seed)
    pos = np.asarray(graph.positions, float)
    starts = _spread(rng.permutation(comp), n_robots, pos, d_min_m)
    goals = _spread(rng.permutation(comp), n_robots, pos, d_min_m,
                    forbid=lambda i, v: i < len(starts) and v == starts[i])
    if len(starts) < n_robots or len(goals) < n_robots:
        raise LucidInputError(
            field, f"cannot place {n_robots} robots {d_min_m} m apart on the nav graph "
            f"(found room for {min(len(starts), len(goals))})")
    return starts, goals
