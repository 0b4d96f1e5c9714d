"""Labels and the analytic slot-load features: a planner time-out is no training label, lake rows
of time-outs are skipped, cached shortest paths equal fresh ones, loads grow with the rate."""

from __future__ import annotations

import json

import numpy as np
import pytest

from lucid_core.problem.evaluate import Evaluation
from lucid_core.surrogate.features import GLOBAL_FEATURES, Candidate, featurize, slot_load_features
from lucid_core.surrogate.samples import TIMEOUT, candidate_from_evaluation, candidates_from_rows, is_timeout
from lucid_core.surrogate.synthetic import grid_twin
from lucid_core.surrogate.train import train_surrogate

from surrogate_helpers import random_candidates, tiny_cfg


class _Op:
    starts, goals, rates_bps = [0, 5], [9, 14], np.array([5e6, 5e6])
    bandwidth_hz, rho_max, noise_psd = 20e6, 1e-8, 2e-20


@pytest.fixture(scope="module")
def twin():
    return grid_twin("l0", shape=(12, 16), n_bs=3)


def test_timeout_is_no_label():
    to = Evaluation("wecbs", False, "planner_failed", failure_mode="interference_burst", planner_reason="time_limit")
    radio = Evaluation("wecbs", False, "planner_failed", failure_mode="interference_burst",
                       planner_reason="wireless_infeasible_start")
    ok = Evaluation("wecbs", True, "verified")
    assert is_timeout(to) and not is_timeout(radio) and not is_timeout(ok)
    c = candidate_from_evaluation("e", _Op, to)
    assert c.label is None and c.failure_mode == TIMEOUT
    assert candidate_from_evaluation("e", _Op, radio).label == 1.0
    assert candidate_from_evaluation("e", _Op, ok).label == 0.0


def test_lake_timeout_rows_skipped():
    cfg = json.dumps({"bandwidth_hz": 20e6, "rho_max": 1e-8, "noise_psd": 2e-20})
    base = dict(env_id="e", planner="wcbs", starts=[0, 1], goals=[2, 3], rate_mbps=5.0, cfg_json=cfg)
    rows = [dict(base, evaluation_id="a", feasible=False, outcome="planner_failed", failure_mode="time_limit"),
            dict(base, evaluation_id="b", feasible=False, outcome="planner_failed", failure_mode="wireless_infeasible_start"),
            dict(base, evaluation_id="c", feasible=True, outcome="verified", failure_mode=None)]
    got = candidates_from_rows(rows)
    assert [c.sample_id for c in got] == ["b", "c"] and [c.label for c in got] == [1.0, 0.0]


def test_training_drops_unlabelled(twin):
    _, senv = twin
    cfg = tiny_cfg(extra=["surrogate.train.max_epochs=1"])
    cands = random_candidates(senv, 40, seed=1)
    for c in cands[:8]:
        c.label = None  # time-outs
    ss = [featurize(senv, c) for c in cands]
    res = train_surrogate(ss, cfg.surrogate)
    assert sum(len(v) for v in res.split_ids.values()) == 32


def test_cached_paths_equal_fresh(twin):
    _, senv = twin
    _, fresh = grid_twin("l0", shape=(12, 16), n_bs=3)
    for c in random_candidates(senv, 5, seed=4):
        a, b = senv.shortest_paths(c.starts, c.goals), fresh.shortest_paths(c.starts, c.goals)
        assert all(np.array_equal(x, y) for x, y in zip(a, b))
        for p, s, g in zip(a, c.starts, c.goals):
            assert p[0] == s and p[-1] == g
            assert all(int(v) in senv.indices[senv.indptr[u]:senv.indptr[u + 1]] for u, v in zip(p[:-1], p[1:]))


def test_slot_loads_grow_with_rate(twin):
    _, senv = twin
    c = random_candidates(senv, 1, seed=2)[0]
    f = {}
    for r in (5e6, 50e6):
        cc = Candidate(senv.env_id, c.starts, c.goals, r, 20e6, 1e-8, 2e-20)
        s = featurize(senv, cc)
        assert s.glob.shape == (GLOBAL_FEATURES,)
        f[r] = s.glob[-13:-2]
    # log2 loads (all but the overloaded-slot share) shift by log2(10)/4 in the noise-limited case
    assert np.allclose(f[50e6][[0, 1, 2]] - f[5e6][[0, 1, 2]], np.log2(10) / 4, atol=1e-4)
    assert np.all(f[50e6][[3, 4, 5, 7]] >= f[5e6][[3, 4, 5, 7]])
