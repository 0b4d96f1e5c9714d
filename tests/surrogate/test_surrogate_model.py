"""FastConfigNet features and architecture: shapes, BS-permutation invariance, any BS count,
static-graph batching equal to one-by-one, clear errors on bad input."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from lucid_core.errors import LucidInputError
from lucid_core.surrogate.features import C_MAP, GLOBAL_FEATURES, MAP_SIZE, NODE_FEATURES, Candidate, SurrogateEnv, featurize
from lucid_core.surrogate.model import FastConfigNet, ModelHParams, collate
from lucid_core.surrogate.synthetic import grid_twin

from surrogate_helpers import random_candidates

torch.set_num_threads(1)


@pytest.fixture(scope="module")
def twin():
    return grid_twin("m0", shape=(12, 16), n_bs=4)


def test_feature_shapes(twin):
    _, senv = twin
    s = featurize(senv, random_candidates(senv, 1)[0])
    assert s.maps.shape == (4, C_MAP, MAP_SIZE, MAP_SIZE)
    assert s.node_x.shape == (senv.n_nodes, NODE_FEATURES)
    assert s.glob.shape == (GLOBAL_FEATURES,)
    assert abs(s.path_w.sum() - 1) < 1e-5
    assert np.isfinite(s.maps).all() and np.isfinite(s.node_x).all() and np.isfinite(s.glob).all()


def test_rate_changes_features(twin):
    _, senv = twin
    c = random_candidates(senv, 1)[0]
    hi = Candidate(senv.env_id, c.starts, c.goals, 30e6, 20e6, 1e-8, 2e-20)
    lo = Candidate(senv.env_id, c.starts, c.goals, 3e6, 20e6, 1e-8, 2e-20)
    assert not np.allclose(featurize(senv, hi).glob, featurize(senv, lo).glob)


def test_bs_permutation_invariance_and_any_bs_count(twin):
    _, senv = twin
    net = FastConfigNet(ModelHParams(hidden=8, cnn_channels=(4, 8), head_hidden=16)).eval()
    c = random_candidates(senv, 1)[0]
    s = featurize(senv, c)
    perm = SurrogateEnv("m0", senv.gain_db[[2, 0, 3, 1]], senv.origin_m, senv.cell_size_m,
                        senv.positions, senv.indptr, senv.indices, senv.lengths)
    sp = featurize(perm, c)
    assert np.allclose(net.predict_failure([s]), net.predict_failure([sp]), atol=1e-6)
    # 1, 2 and 4 BSs in one batch
    envs = [SurrogateEnv("m0", senv.gain_db[:k], senv.origin_m, senv.cell_size_m, senv.positions,
                         senv.indptr, senv.indices, senv.lengths) for k in (1, 2, 4)]
    p = net.predict_failure([featurize(e, c) for e in envs])
    assert p.shape == (3,) and np.all((p > 0) & (p < 1))


def test_batched_equals_one_by_one(twin):
    _, senv = twin
    _, other = grid_twin("m1", shape=(10, 14), n_bs=2)
    net = FastConfigNet(ModelHParams(hidden=8, cnn_channels=(4, 8), head_hidden=16)).eval()
    ss = [featurize(senv, c) for c in random_candidates(senv, 3)] + [featurize(other, c) for c in random_candidates(other, 2, seed=1)]
    ss = [ss[0], ss[3], ss[1], ss[4], ss[2]]  # interleave envs
    batched = net.predict_failure(ss)
    single = np.array([net.predict_failure([s])[0] for s in ss])
    assert np.allclose(batched, single, atol=1e-5)
    b = collate(ss)
    assert len(b["graphs"]) == 2


def test_gradients_reach_every_branch(twin):
    _, senv = twin
    net = FastConfigNet(ModelHParams(hidden=8, cnn_channels=(4, 8), head_hidden=16))
    b = collate([featurize(senv, c) for c in random_candidates(senv, 4)])
    net(b).sum().backward()
    for name in ("phi", "convs", "glob", "head"):
        grads = [p.grad for n, p in net.named_parameters() if n.startswith(name)]
        assert grads and all(g is not None and torch.isfinite(g).all() for g in grads), name
        assert any(g.abs().sum() > 0 for g in grads), name


def test_bad_inputs(twin):
    env, senv = twin
    g = env.graph
    # radio maps of another grid: the map does not cover the nav graph
    with pytest.raises(LucidInputError, match="another grid"):
        SurrogateEnv("x", senv.gain_db[:, :5, :5], (0.0, 0.0), 1.0, g.positions, g.indptr, g.indices, g.lengths)
    with pytest.raises(LucidInputError, match="radio_maps"):
        SurrogateEnv("x", np.zeros((2, 3)), (0.0, 0.0), 1.0, g.positions, g.indptr, g.indices, g.lengths)
    with pytest.raises(LucidInputError, match="nav_graph"):
        SurrogateEnv.from_objects("x", {"gain_db": senv.gain_db, "cell_size_m": 1.0, "origin_m": (0, 0)}, None)
    with pytest.raises(LucidInputError, match=r"starts\[0\]"):
        featurize(senv, Candidate("m0", [10_000], [1], 1e6, 20e6, 1e-8, 2e-20))
    assert len(Candidate("m0", [0, 1], [2, 3], [1e6], 20e6, 1e-8, 2e-20).rates_bps) == 2  # broadcast
    with pytest.raises(LucidInputError, match=r"rates_bps\[1\]"):
        Candidate("m0", [0, 1], [2, 3], [1e6, -1.0], 20e6, 1e-8, 2e-20)
