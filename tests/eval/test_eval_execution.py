"""The closed-loop execution model on a hand-built corridor, metrics against hand-computed values."""

import math

import numpy as np
import pytest

from lucid_core.config.rrm import RrmConfig
from lucid_core.eval.execution import execute_plan
from lucid_core.eval import trial_metrics as M
from lucid_core.nav import NavGraph

W, RHO, N0 = 20e6, 1e-8, 2e-20


@pytest.fixture()
def corridor():
    """8 nodes in a row, 1 m apart; one BS; node 3 is a deep shadow (no usable link)."""
    g = NavGraph.from_grid(np.ones((1, 8), bool), cell_size=1.0)
    G = np.full((g.n_nodes, 1), 1e-9)
    G[g.node_at_cell(0, 3)] = 0.0
    return g, G


def _n(g, *cols):
    return [g.node_at_cell(0, c) for c in cols]


def test_unserved_robot_halts_follower_waits_deadlock(corridor):
    g, G = corridor
    # a collision-free plan: robot 0 2->5, robot 1 follows it 1->4, robot 2 alone 6->7
    paths = [_n(g, 2, 3, 4, 5), _n(g, 1, 2, 3, 4), _n(g, 6, 7, 7, 7)]
    R = np.full(3, 1e6)
    ex = execute_plan(g, G, paths, R, RrmConfig(), bandwidth_hz=W, rho_max=RHO, noise_psd=N0, d_min_m=0.5,
                      deadlock_slots=3, horizon_factor=3.0)
    # t=0 everyone served and moves; t=1.. robot 0 sits in the shadow (unserved, halts), robot 1
    # behind it may not enter its node (waits), robot 2 is home: nobody advances for 3 slots
    assert [s.served for s in ex.slots] == [[True, True, True]] + [[False, True, True]] * 3
    assert [s.nodes for s in ex.slots] == [_n(g, 2, 1, 6)] + [_n(g, 3, 2, 7)] * 3
    assert ex.deadlocked and not ex.horizon_hit
    assert ex.n_slots == 4
    assert ex.reached == [False, False, True]
    assert ex.arrival_slot == [-1, -1, 0]
    assert ex.travelled_m == [1.0, 1.0, 1.0]
    assert ex.horizon == 9  # ceil(3.0 x makespan 3)
    # metrics by hand
    assert M.goal_reaching_ratio(ex) == pytest.approx(1 / 3)
    assert M.goal_reaching_ratio(ex, 6) == pytest.approx(1 / 6)
    assert M.distance_travelled_m(ex) == pytest.approx(1.0)
    assert M.distance_remaining_m(ex, g, [paths[i][-1] for i in range(3)]) == pytest.approx((2 + 2 + 0) / 3)
    assert M.rrm_failure_rate(ex) == 1.0  # deadlocked: the penalty
    assert M.qos_service_throughput(ex, R) == pytest.approx((3 + 2 + 2 + 2) / 4)  # Mbit/s
    assert M.qos_job_throughput(ex, R, 1.0) == pytest.approx(60 * 1.0 / 9)  # one 1 Mbit/s job over 9 s
    # served robots meet their rate per eq. (2) (single BS: no interference), unserved send nothing
    for s in ex.slots:
        for i in range(3):
            if s.served[i]:
                gi = G[s.nodes[i], 0]
                assert s.bandwidth_hz[i] * math.log2(1 + s.power_psd[i] * gi / N0) >= 1e6 * (1 - 1e-9)
            else:
                assert s.power_psd[i] == 0.0 and s.association[i] == -1
    watts = [s.power_psd[i] * s.bandwidth_hz[i] for s in ex.slots for i in range(3)]
    assert M.transmit_power_dbm(ex) == pytest.approx(10 * math.log10(1e3 * sum(watts) / 12))


def test_plan_without_shadow_runs_as_planned(corridor):
    g, G = corridor
    G = np.full_like(G, 1e-9)
    paths = [_n(g, 2, 3, 4, 5), _n(g, 1, 2, 3, 4), _n(g, 6, 7, 7, 7)]
    R = np.full(3, 1e6)
    ex = execute_plan(g, G, paths, R, RrmConfig(), bandwidth_hz=W, rho_max=RHO, noise_psd=N0, d_min_m=0.5)
    assert not ex.deadlocked and all(ex.reached)
    assert ex.arrival_slot == [2, 2, 0]
    assert [s.nodes for s in ex.slots] == [_n(g, 2, 1, 6), _n(g, 3, 2, 7), _n(g, 4, 3, 7)]
    assert M.rrm_failure_rate(ex) == 0.0
    # all three jobs (3 Mbit/s of QoS) done at the end of slot 2: 3 s
    assert M.qos_job_throughput(ex, R, 1.0) == pytest.approx(60 * 3.0 / 3)


def test_robot_halted_in_a_shadow_stays_others_finish(corridor):
    g, G = corridor
    G = np.full_like(G, 1e-9)
    G[g.node_at_cell(0, 3)] = 0.0
    G[g.node_at_cell(0, 4)] = 1e-9
    # robot 0 passes through the shadow node 3 only on the way: it halts there for ever (its link
    # is gone while it stands there), so it never resumes; robot 1 elsewhere finishes
    paths = [_n(g, 2, 3, 4), _n(g, 6, 7)]
    ex = execute_plan(g, G, paths, np.full(2, 1e6), RrmConfig(), bandwidth_hz=W, rho_max=RHO, noise_psd=N0,
                      d_min_m=0.5, deadlock_slots=2)
    assert ex.reached == [False, True] and ex.deadlocked
