"""The problem template: cfg(u) validation, seeded sampling, evaluate() on a grid."""

from __future__ import annotations

import numpy as np
import pytest

from lucid_core.config import LucidConfig
from lucid_core.errors import LucidInputError
from lucid_core.nav import NavGraph
from lucid_core.problem import OperatingPoint, largest_component, sample_starts_goals


def _grid(h=8, w=10, walls=()):
    free = np.ones((h, w), bool)
    for r, c in walls:
        free[r, c] = False
    return NavGraph.from_grid(free, cell_size=1.0)


def test_sampling_is_seeded_spread_and_reachable():
    free = np.ones((8, 10), bool)
    free[:, 5] = False  # two components: 8x5 each ...
    free[0, 5] = True   # ... joined by one cell
    free[:, 8:] = True
    g = NavGraph.from_grid(free, cell_size=1.0)
    a = sample_starts_goals(g, 6, seed=3, d_min_m=1.5)
    b = sample_starts_goals(g, 6, seed=3, d_min_m=1.5)
    c = sample_starts_goals(g, 6, seed=4, d_min_m=1.5)
    assert a == b and a != c
    starts, goals = a
    assert len(set(starts)) == 6 and len(set(goals)) == 6
    assert all(s != t for s, t in zip(starts, goals))
    for nodes in (starts, goals):
        p = g.positions[nodes]
        d = np.linalg.norm(p[:, None] - p[None], axis=2) + np.eye(6) * 99
        assert d.min() >= 1.5
    comp = set(largest_component(g).tolist())
    assert set(starts) <= comp and set(goals) <= comp


def test_impossible_robot_count_names_the_field():
    g = _grid(3, 3)
    with pytest.raises(LucidInputError, match=r"problem.robots: cannot place 5 robots"):
        sample_starts_goals(g, 5, seed=0)
    with pytest.raises(LucidInputError, match="problem.robots"):
        sample_starts_goals(g, 3, seed=0, d_min_m=2.5)


def test_operating_point_validation():
    cfg = LucidConfig()
    op = OperatingPoint.from_config(cfg, [0, 1], [5, 6], rate_mbps=6.0)
    assert op.robots == 2 and op.rate_mbps == 6.0
    assert np.allclose(op.rates_bps, 6e6)
    back = OperatingPoint.from_dict(op.to_dict())
    assert back.to_dict() == op.to_dict()
    with pytest.raises(LucidInputError, match=r"cfg.goals\[1\]"):
        OperatingPoint.from_config(cfg, [0, 1], [5, 5])
    with pytest.raises(LucidInputError, match=r"cfg.rates_bps\[1\]"):
        OperatingPoint(starts=[0, 1], goals=[2, 3], rates_bps=[1e6, -1], bandwidth_hz=1e6, rho_max=1e-8,
                       noise_psd=1e-20, lambda_power=0)
    with pytest.raises(LucidInputError, match="cfg.bandwidth_hz"):
        OperatingPoint(starts=[0], goals=[2], rates_bps=1e6, bandwidth_hz=0, rho_max=1e-8,
                       noise_psd=1e-20, lambda_power=0)
    with pytest.raises(LucidInputError, match=r"cfg.starts\[1\].*not in the nav graph"):
        OperatingPoint.from_config(cfg, [0, 500], [5, 6]).validate(graph=_grid())
    with pytest.raises(LucidInputError, match=r"cfg.bs\[0\]"):
        OperatingPoint.from_config(cfg, [0], [5], bs=[7]).validate(n_bs=4)
    with pytest.raises(LucidInputError, match="unknown field"):
        OperatingPoint.from_dict({**op.to_dict(), "colour": 1})


def _hard_env():
    from lucid_core.surrogate.synthetic import grid_twin

    env, _ = grid_twin("hard", shape=(10, 14), n_bs=2)
    return env


def test_separated_baseline_fails_where_wireless_cbs_reroutes():
    from lucid_core.eval import metrics, separated_tp_rrm
    from lucid_core.problem import evaluate

    cfg = LucidConfig()
    env = _hard_env()
    s, g = sample_starts_goals(env.graph, 8, seed=0, d_min_m=cfg.nav.d_min_m)
    op = OperatingPoint.from_config(cfg, s, g, rate_mbps=38.0)
    pc = cfg.planner.model_copy(update={"time_limit_s": 20.0})
    sep = separated_tp_rrm(env, op, planner_cfg=pc, rrm_cfg=cfg.rrm)
    assert sep.planner == "cbs" and not sep.feasible and sep.outcome == "rrm_infeasible"
    assert sep.failure_mode in ("interference_burst", "power_cap")
    assert 0 <= sep.culprit < 8 and not sep.slot_feasible[sep.slot] and sep.slot_feasible[: sep.slot].all()
    # Failed slots are charged a best-effort power, never zero.
    assert (sep.power_psd[~sep.slot_feasible] > 0).all()
    assert (sep.power_psd <= op.rho_max * (1 + 1e-9)).all()
    m = metrics(sep, op)
    assert m.rrm_infeasible_share == sep.rrm_infeasible_slots / sep.n_slots > 0

    w = evaluate(env, op, "wcbs", planner_cfg=pc, rrm_cfg=cfg.rrm)
    assert w.feasible and w.outcome == "verified" and w.slot_feasible.all()
    n_t = len(w.paths[0])
    assert w.association.shape == w.power_psd.shape == w.bandwidth_hz.shape == (n_t, 8)
    assert ((w.association >= 0) & (w.association < 2)).all()
    for t in range(n_t):  # per-BS bandwidth budget B holds in every slot
        for b in range(2):
            assert w.bandwidth_hz[t, w.association[t] == b].sum() <= op.bandwidth_hz * (1 + 1e-6)
    xy = env.graph.positions[np.asarray(w.paths)]
    dist = np.linalg.norm(np.diff(xy, axis=1), axis=2).sum()
    assert w.distance_m == pytest.approx(dist)
    assert w.objective == pytest.approx(dist + op.lambda_power * w.power_psd.sum())
    assert [p[0] for p in w.paths] == s and [p[-1] for p in w.paths] == g


def test_wireless_failure_is_diagnosed():
    from lucid_core.problem import evaluate

    cfg = LucidConfig()
    env = _hard_env()
    s, g = sample_starts_goals(env.graph, 6, seed=0, d_min_m=cfg.nav.d_min_m)
    op = OperatingPoint.from_config(cfg, s, g, rate_mbps=60.0)
    ev = evaluate(env, op, "wcbs", planner_cfg=cfg.planner.model_copy(update={"time_limit_s": 5.0}), rrm_cfg=cfg.rrm)
    assert not ev.feasible and ev.outcome == "planner_failed" and ev.planner_reason
    assert ev.failure_mode is not None and ev.paths == []
    with pytest.raises(LucidInputError, match="planner"):
        evaluate(env, op, "astar")
