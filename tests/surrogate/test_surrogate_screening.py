"""Screening reorders solver calls but never changes the validator's verdict on the chosen point;
no champion / bad twin -> no screening, never a crash."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from lucid_core.problem import OperatingPoint, evaluate, sample_starts_goals
from lucid_core.problem.search import SearchState, search
from lucid_core.surrogate.model import FastConfigNet, ModelHParams
from lucid_core.surrogate.screening import candidate_factory, make_screen
from lucid_core.surrogate.synthetic import grid_twin

from surrogate_helpers import tiny_cfg

torch.set_num_threads(1)


@pytest.fixture(scope="module")
def setup(tmp_path_factory):
    cfg = tiny_cfg(tmp_path_factory.mktemp("sg_screen"), extra=["problem.rate_max_mbps=40.0", "problem.rate_grid_mbps=2.5"])
    env, senv = grid_twin("sc0", shape=(10, 14), n_bs=2)
    sg = {}

    def starts_goals(n):
        if n not in sg:
            sg[n] = sample_starts_goals(env.graph, n, seed=7, d_min_m=cfg.nav.d_min_m)
        return sg[n]

    calls = {"n": 0}
    verdicts = {}

    def evaluate_point(n, r):
        calls["n"] += 1
        s, g = starts_goals(n)
        ev = evaluate(env, OperatingPoint.from_config(cfg, s, g, rate_mbps=r), "wcbs",
                      planner_cfg=cfg.planner.model_copy(update={"time_limit_s": 5.0}), rrm_cfg=cfg.rrm)
        verdicts.setdefault((n, r), ev.feasible)
        assert verdicts[(n, r)] == ev.feasible  # the solver is deterministic
        return ev

    make = candidate_factory("sc0", starts_goals, bandwidth_hz=cfg.rrm.bandwidth_hz, rho_max=cfg.rrm.rho_max,
                             noise_psd=cfg.rrm.noise_psd)
    return cfg, env, senv, evaluate_point, make, calls, verdicts


def _state(cfg):
    p = cfg.problem
    return SearchState("max_rate_fixed_count", robots=5, rate_min_mbps=p.rate_min_mbps,
                       rate_max_mbps=p.rate_max_mbps, rate_grid_mbps=p.rate_grid_mbps)


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_screening_never_changes_the_verdict(setup, seed):
    cfg, env, senv, evaluate_point, make, calls, verdicts = setup
    plain = search(_state(cfg), evaluate_point)
    # an untrained network: arbitrary (wrong) probabilities are the hardest case for the search
    torch.manual_seed(seed)
    net = FastConfigNet(ModelHParams(hidden=8, cnn_channels=(4, 8), head_hidden=16))
    screen, why = make_screen(cfg, senv, make, model=net)
    assert screen is not None, why
    screened = search(_state(cfg), evaluate_point, screen, screen_threshold=0.0 if seed == 2 else 0.5)
    assert screen.scored > 0
    assert plain.feasible == screened.feasible
    if screened.feasible:
        # the chosen point was confirmed by the solver, and it is the same point
        assert screened.chosen.feasible and screened.chosen.evaluation.feasible
        assert (screened.robots, screened.rate_mbps) == (plain.robots, plain.rate_mbps)
    for rec in screened.evaluations:  # every verdict in the screened search is the solver's own
        assert rec.feasible == verdicts[(rec.robots, rec.rate_mbps)]


def test_no_champion_means_no_screening(setup):
    cfg, env, senv, evaluate_point, make, _, _ = setup
    screen, why = make_screen(cfg, senv, make)  # fresh, empty MLflow store
    assert screen is None and "no 'champion'" in why
    res = search(_state(cfg), evaluate_point, screen)
    assert res.screened == 0


def test_bad_twin_means_no_screening(setup):
    from lucid_core.errors import LucidInputError
    from lucid_core.surrogate.features import SurrogateEnv

    cfg, env, senv, _, make, _, _ = setup
    g = env.graph

    def other_grid():
        return SurrogateEnv("sc0", senv.gain_db[:, :4, :4], (0.0, 0.0), 1.0, g.positions, g.indptr, g.indices, g.lengths)

    screen, why = make_screen(cfg, other_grid, make, model=FastConfigNet())
    assert screen is None and "another grid" in why

    def no_graph():
        return SurrogateEnv.from_objects("sc0", {"gain_db": senv.gain_db, "cell_size_m": 1.0, "origin_m": (0, 0)}, None)

    screen, why = make_screen(cfg, no_graph, make, model=FastConfigNet())
    assert screen is None and "nav graph" in why
    with pytest.raises(LucidInputError):
        no_graph()
