"""Wireless CBS / ECBS: plans the RRM validator accepts at every slot where CBS's plan is rejected."""

import numpy as np
import pytest
from plan_check import check_plan

from lucid_core.channel import AnalyticChannel, ChannelModel, free_space_loss_db, grid_bs_layout
from lucid_core.config.rrm import RrmConfig
from lucid_core.nav import load_movingai_scen, scenario_nodes
from lucid_core.planning import RrmSlotValidator, WirelessFailure, plan
from lucid_core.rrm import solve_slot


def every_slot_feasible(g, ch, paths, rate, cfg) -> bool:
    """Independent of the validator's cache and certificate: solve_slot on every slot."""
    P = np.asarray(paths)
    for t in range(P.shape[1]):
        r = solve_slot(ch.gains(g.positions[P[:, t]]), np.full(P.shape[0], rate), bandwidth_hz=cfg.bandwidth_hz,
                       rho_max=cfg.rho_max, noise_psd=cfg.noise_psd, k_init=cfg.k_init, l_max=cfg.l_max,
                       seed=cfg.seed, method=cfg.method)
        if not r.feasible:
            return False
    return True


def test_analytic_channel():
    assert free_space_loss_db(5.8e9) == pytest.approx(47.71, abs=0.01)
    blocked = np.zeros((1, 10), bool)
    blocked[0, 3] = blocked[0, 6:8] = True
    ch = AnalyticChannel([[9.5, 0.5]], blocked=blocked, cell_size=1.0, wall_loss_db=5.0, dz_m=0.0, exponent=2.0)
    assert isinstance(ch, ChannelModel) and ch.n_bs == 1
    assert ch.walls(np.array([[0.5, 0.5], [4.5, 0.5], [8.5, 0.5]]))[:, 0].tolist() == [2, 1, 0]
    pl = ch.path_loss_db(np.array([[8.5, 0.5], [4.5, 0.5]]))[:, 0]
    assert pl[0] == pytest.approx(47.71, abs=0.01)                       # 1 m, no wall
    assert pl[1] == pytest.approx(47.71 + 20 * np.log10(5.0) + 5.0, abs=0.01)
    g = ch.gains(np.array([[8.5, 0.5]]))
    assert g.shape == (1, 1) and g[0, 0] == pytest.approx(10 ** (-pl[0] / 10))
    assert grid_bs_layout(80, 30, 4).shape == (4, 2)


@pytest.mark.parametrize("method", ["wcbs", "wecbs"])
@pytest.mark.parametrize("branching", ["paper", "culprit_pair", "window", "window_pair", "run", "penalty", "reserve",
                                       "lns", "staged", "shadow"])
def test_wireless_plans_accepted_where_cbs_rejected(world, method, branching):
    g, ch, starts, goals = world
    cfg = RrmConfig()
    rate = 50e6
    base = plan(g, starts, goals, "cbs")
    fail = RrmSlotValidator(g, ch, rate, cfg).validate(base.paths)
    assert isinstance(fail, WirelessFailure) and 0 < fail.slot < base.makespan
    assert not every_slot_feasible(g, ch, base.paths, rate, cfg)
    v = RrmSlotValidator(g, ch, rate, cfg)
    r = plan(g, starts, goals, method, validator=v, w=1.5, branching=branching, time_limit_s=60)
    assert r.solved, r.reason
    assert r.validator_calls >= 2 and r.wireless_rejections >= 1
    assert check_plan(g, starts, goals, r.paths) == r.sum_of_costs >= base.sum_of_costs
    assert every_slot_feasible(g, ch, r.paths, rate, cfg)
    allocs = v.allocate(r.paths)
    assert len(allocs) == r.makespan + 1 and all(a.feasible for a in allocs)
    if method == "wecbs":
        assert r.sum_of_costs <= 1.5 * r.lower_bound


def test_validator_caches_slots(world):
    g, ch, starts, goals = world
    v = RrmSlotValidator(g, ch, 20e6, RrmConfig())
    base = plan(g, starts, goals, "cbs")
    assert v.validate(base.paths) is None
    solves, cached = v.slot_solves, len(v.cache)
    assert cached >= 1 and v.certified + v.seed_solves + solves >= cached
    assert v.validate(base.paths) is None and v.slot_solves == solves  # all slots from the cache


def test_infeasible_start_is_reported_at_once(world):
    g, ch, starts, goals = world
    v = RrmSlotValidator(g, ch, 400e6, RrmConfig())
    r = plan(g, starts, goals, "wcbs", validator=v)
    assert not r.solved and r.reason == "wireless_infeasible_start" and r.expanded == 1


VARIANTS = [("wcbs", "paper"), ("wcbs", "culprit_pair"), ("wcbs", "window"), ("wcbs", "window_pair"),
            ("wcbs", "run"), ("wecbs", "paper"), ("wecbs", "window"), ("wecbs", "penalty"),
            ("wcbs", "reserve"), ("wcbs", "lns"), ("wecbs", "lns"), ("wcbs", "staged"), ("wecbs", "staged"),
            ("wecbs", "shadow")]


@pytest.mark.parametrize("method,branching", VARIANTS)
def test_every_variant_accepted_where_cbs_rejected(world, assets, method, branching):
    """6 robots at 40 Mbit/s: CBS's plan fails the validator; each variant's plan passes the
    independent checker and solve_slot at every slot (node-limited, deterministic)."""
    g, ch, _, _ = world
    starts, goals = scenario_nodes(g, load_movingai_scen(assets / "warehouse_small.scen", 6))
    cfg, rate = RrmConfig(), 40e6
    base = plan(g, starts, goals, "cbs")
    assert RrmSlotValidator(g, ch, rate, cfg).validate(base.paths) is not None
    r = plan(g, starts, goals, method, validator=RrmSlotValidator(g, ch, rate, cfg), w=1.5,
             branching=branching, node_limit=400, time_limit_s=120)
    if method == "wcbs" and branching in ("paper", "run"):
        # one-slot (paper) or failed-run-only (run) constraints do not escape within this node
        # limit: the robot waits and meets the interference again (see the next test)
        assert not r.solved and r.reason == "node_limit"
        return
    assert r.solved, r.reason
    assert check_plan(g, starts, goals, r.paths) == r.sum_of_costs >= base.sum_of_costs
    assert every_slot_feasible(g, ch, r.paths, rate, cfg)


def test_window_branching_solves_what_paper_rule_does_not(world, assets):
    """Same instance and node limit: the paper rule runs out of nodes, the window rule solves it."""
    g, ch, _, _ = world
    starts, goals = scenario_nodes(g, load_movingai_scen(assets / "warehouse_small.scen", 6))
    cfg, rate, limit = RrmConfig(), 40e6, 300
    paper = plan(g, starts, goals, "wcbs", validator=RrmSlotValidator(g, ch, rate, cfg), node_limit=limit,
                 time_limit_s=120)
    win = plan(g, starts, goals, "wcbs", validator=RrmSlotValidator(g, ch, rate, cfg), node_limit=limit,
               time_limit_s=120, branching="window", wireless_window=2)
    assert not paper.solved and paper.reason == "node_limit" and paper.expanded == limit
    assert win.solved and win.expanded < limit
    assert check_plan(g, starts, goals, win.paths) == win.sum_of_costs
    assert every_slot_feasible(g, ch, win.paths, rate, cfg)


def test_unknown_branching_is_rejected(world):
    g, ch, starts, goals = world
    from lucid_core.errors import LucidInputError

    with pytest.raises(LucidInputError, match="branching"):
        plan(g, starts, goals, "wcbs", validator=RrmSlotValidator(g, ch, 20e6, RrmConfig()), branching="nope")


def test_repairs_return_only_verified_plans_and_say_so(world, assets):
    """The lns repair solves the 6-robot / 40 Mbit/s instance on its first Type-II rejection (one
    expanded CT node more than the root), and its plan passes solve_slot at every slot."""
    g, ch, _, _ = world
    starts, goals = scenario_nodes(g, load_movingai_scen(assets / "warehouse_small.scen", 6))
    cfg, rate = RrmConfig(), 40e6
    r = plan(g, starts, goals, "wcbs", validator=RrmSlotValidator(g, ch, rate, cfg), branching="lns",
             node_limit=400, time_limit_s=60)
    assert r.solved and every_slot_feasible(g, ch, r.paths, rate, cfg)
    assert check_plan(g, starts, goals, r.paths) == r.sum_of_costs


def test_seed_certificate_agrees_with_the_full_verdict(world):
    """seeds_feasible (Alg. 1's deterministic seeds) never says feasible where solve_slot says not."""
    g, ch, _, _ = world
    rng = np.random.default_rng(3)
    v = RrmSlotValidator(g, ch, 30e6, RrmConfig())
    agree = 0
    for _ in range(200):
        nodes = rng.choice(g.n_nodes, size=int(rng.integers(2, 9)), replace=False)
        rates = np.full(nodes.size, float(rng.choice([5e6, 20e6, 40e6, 60e6])))
        full = solve_slot(ch.gains(g.positions[nodes]), rates, bandwidth_hz=20e6, rho_max=1e-8, noise_psd=2e-20).feasible
        seeds = v.seeds_feasible(nodes, rates)
        assert not seeds or full
        agree += seeds == full
    assert agree > 100  # and it is a useful certificate, not one that always says no
