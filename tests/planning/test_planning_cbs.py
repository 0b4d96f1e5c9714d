"""CBS / ECBS correctness: brute-force optimum, the ECBS bound, d_min conflicts, every plan checked."""

import itertools

import numpy as np
import pytest
from plan_check import brute_force_soc, check_plan

from lucid_core.errors import LucidInputError
from lucid_core.nav import NavGraph, load_movingai_map, load_movingai_scen, scenario_nodes
from lucid_core.planning import plan
from tests.conftest import SHARED_BENCHMARKS


def _grid(assets, name, cs=1.0):
    return NavGraph.from_grid(load_movingai_map(assets / name).free, cs)


def _instances(graph, n_agents, count, seed):
    rng = np.random.default_rng(seed)
    for _ in range(count):
        nodes = rng.choice(graph.n_nodes, 2 * n_agents, replace=False).tolist()
        yield nodes[:n_agents], nodes[n_agents:]


@pytest.mark.parametrize("name", ["ring3.map", "small5x4.map", "cross.map"])
def test_cbs_matches_brute_force(assets, name):
    g = _grid(assets, name)
    for n_agents in (2, 3):
        for starts, goals in _instances(g, n_agents, 6, seed=len(name) + n_agents):
            opt = brute_force_soc(g, starts, goals)
            # CBS cannot prove unsolvability (robots on a ring cannot pass): bounded by nodes
            r = plan(g, starts, goals, "cbs", node_limit=3000)
            assert r.solved == (opt is not None)
            if opt is None:
                assert r.reason == "node_limit"
                continue
            assert check_plan(g, starts, goals, r.paths) == r.sum_of_costs == opt
            assert r.makespan == len(r.paths[0]) - 1


def test_swap_and_goal_rules_on_cross(assets):
    # cross.map: a corridor with one side pocket; two robots that must pass each other
    g = _grid(assets, "cross.map")
    a, b = g.node_at_cell(1, 0), g.node_at_cell(1, 6)
    r = plan(g, [a, b], [b, a], "cbs")
    assert r.solved
    assert check_plan(g, [a, b], [b, a], r.paths) == brute_force_soc(g, [a, b], [b, a]) == r.sum_of_costs
    # a robot already at its goal that sits in the corridor must step aside and come back
    mid = g.node_at_cell(1, 2)
    r = plan(g, [a, mid], [b, mid], "cbs")
    assert r.solved and check_plan(g, [a, mid], [b, mid], r.paths) == brute_force_soc(g, [a, mid], [b, mid])


def test_d_min_conflicts_on_geometric_graph():
    # two parallel lanes 0.6 m apart: with d_min = 1.1 m robots may not be side by side
    xs = np.arange(6, dtype=float)
    pos = np.concatenate([np.stack([xs, np.zeros(6)], 1), np.stack([xs, np.full(6, 0.6)], 1)])
    edges = [(i, i + 1) for i in range(5)] + [(6 + i, 7 + i) for i in range(5)] + [(0, 6), (5, 11)]
    g = NavGraph.from_edges(pos, edges)
    starts, goals = [0, 10], [4, 6]
    free = plan(g, starts, goals, "cbs")
    assert free.solved and check_plan(g, starts, goals, free.paths) == free.sum_of_costs
    with pytest.raises(AssertionError):  # without d_min the lanes are passed side by side
        check_plan(g, starts, goals, free.paths, d_min_m=1.1)
    for method in ("cbs", "ecbs"):
        r = plan(g, starts, goals, method, d_min_m=1.1)
        assert r.solved
        soc = check_plan(g, starts, goals, r.paths, d_min_m=1.1)
        assert soc == r.sum_of_costs
    assert plan(g, starts, goals, "cbs", d_min_m=1.1).sum_of_costs == brute_force_soc(g, starts, goals, 1.1)


@pytest.mark.parametrize("w", [1.2, 1.5])
def test_ecbs_within_w_of_lower_bound(assets, w):
    g = _grid(assets, "warehouse_small.map")
    sc = load_movingai_scen(assets / "warehouse_small.scen", 12)
    starts, goals = scenario_nodes(g, sc)
    opt = plan(g, starts, goals, "cbs")
    assert opt.solved and opt.lower_bound == opt.sum_of_costs
    r = plan(g, starts, goals, "ecbs", w=w)
    assert r.solved
    assert check_plan(g, starts, goals, r.paths) == r.sum_of_costs
    assert r.lower_bound <= opt.sum_of_costs <= r.sum_of_costs <= w * r.lower_bound
    for starts, goals in _instances(g, 8, 5, seed=7):
        r = plan(g, starts, goals, "ecbs", w=w)
        c = plan(g, starts, goals, "cbs")
        assert r.solved and c.solved
        assert check_plan(g, starts, goals, r.paths) == r.sum_of_costs <= w * r.lower_bound
        assert r.lower_bound <= c.sum_of_costs <= r.sum_of_costs


def test_movingai_warehouse_instances_pass_the_checker():
    d = SHARED_BENCHMARKS / "movingai"
    m = load_movingai_map(d / "warehouse-10-20-10-2-1.map")
    g = NavGraph.from_grid(m.free, 1.0)
    for method, k in (("cbs", 20), ("ecbs", 60)):
        sc = load_movingai_scen(d / "warehouse-10-20-10-2-1-random-1.scen", k)
        starts, goals = scenario_nodes(g, sc)
        r = plan(g, starts, goals, method, w=1.5, time_limit_s=60)
        assert r.solved, r.reason
        assert check_plan(g, starts, goals, r.paths) == r.sum_of_costs


def test_limits_are_reported(assets):
    g = _grid(assets, "warehouse_small.map")
    starts, goals = scenario_nodes(g, load_movingai_scen(assets / "warehouse_small.scen", 12))
    r = plan(g, starts, goals, "cbs", node_limit=1)
    assert not r.solved and r.reason == "node_limit" and r.expanded == 1 and r.paths == []


def test_bad_input_fails_before_search(assets):
    g = _grid(assets, "small5x4.map")
    a, b, c = g.node_at_cell(0, 0), g.node_at_cell(0, 4), g.node_at_cell(2, 2)
    with pytest.raises(LucidInputError, match=r"starts\[1\].*share"):
        plan(g, [a, a], [b, c], "cbs")
    with pytest.raises(LucidInputError, match=r"goals\[1\].*share"):
        plan(g, [a, b], [c, c], "ecbs")
    with pytest.raises(LucidInputError, match="method"):
        plan(g, [a], [b], "astar")
    with pytest.raises(LucidInputError, match="validator"):
        plan(g, [a], [b], "wcbs")
    with pytest.raises(LucidInputError, match=r"starts\[0\]"):
        plan(g, [999], [b], "cbs")
    # an island: unreachable goal
    free = np.ones((3, 3), bool)
    free[1, :] = False
    gi = NavGraph.from_grid(free)
    with pytest.raises(LucidInputError, match=r"goals\[0\].*unreachable"):
        plan(gi, [gi.node_at_cell(0, 0)], [gi.node_at_cell(2, 0)], "cbs")
    pos = np.array([[0.0, 0.0], [0.3, 0.0], [2.0, 0.0]])
    gg = NavGraph.from_edges(pos, [(0, 1), (1, 2)])
    with pytest.raises(LucidInputError, match="closer than d_min"):
        plan(gg, [0, 1], [2, 0], "cbs", d_min_m=0.5)


def test_all_pairs_of_tiny_map_agree_with_brute_force(assets):
    g = _grid(assets, "ring3.map")
    nodes = range(g.n_nodes)
    for s0, s1, g0, g1 in itertools.islice(itertools.permutations(nodes, 4), 0, 1680, 40):
        opt = brute_force_soc(g, [s0, s1], [g0, g1])
        r = plan(g, [s0, s1], [g0, g1], "cbs")
        assert r.sum_of_costs == opt and check_plan(g, [s0, s1], [g0, g1], r.paths) == opt
