"""Decision threshold chosen on the validation split: the cut maximises accuracy, it travels in
the state_dict (so MLflow stores it), and predict_failure cuts at 0.5 exactly where the raw
probability reaches it."""

from __future__ import annotations

import numpy as np
import torch

from lucid_core.surrogate.features import featurize
from lucid_core.surrogate.model import FastConfigNet, ModelHParams
from lucid_core.surrogate.synthetic import grid_twin
from lucid_core.surrogate.train import choose_threshold

from surrogate_helpers import random_candidates

torch.set_num_threads(1)


def test_choose_threshold_maximises_accuracy():
    rng = np.random.default_rng(0)
    y = rng.random(400) < 0.25
    # scores of a model biased toward "fails" (as a class-weighted loss makes it): the best cut is high
    p = np.clip(np.where(y, 0.85, 0.55) + rng.normal(0, 0.05, 400), 0, 1)
    t = choose_threshold(p, y)
    acc = lambda c: float(((p >= c) == y).mean())
    grid = np.linspace(0.01, 0.99, 197)
    assert acc(t) >= max(acc(c) for c in grid) - 1e-12
    assert acc(t) > acc(0.5) + 0.3 and 0.6 < t < 0.85
    assert choose_threshold(p, np.zeros(400, bool)) == 0.5  # one class only: keep 0.5
    assert choose_threshold(np.array([]), np.array([])) == 0.5


def test_threshold_in_state_dict_and_predict():
    _, senv = grid_twin("t0", shape=(10, 12), n_bs=2)
    ss = [featurize(senv, c) for c in random_candidates(senv, 12)]
    torch.manual_seed(0)
    net = FastConfigNet(ModelHParams())
    raw = net.predict_failure(ss, raw=True)
    t = float(np.median(raw))
    net.set_threshold(t)
    p = net.predict_failure(ss)
    assert np.array_equal(p >= 0.5, raw >= float(net.decision_threshold))
    assert np.argsort(p).tolist() == np.argsort(raw).tolist()  # re-centring keeps the ranking
    other = FastConfigNet(ModelHParams())
    other.load_state_dict(net.state_dict())
    assert float(other.decision_threshold) == float(net.decision_threshold)
    assert np.allclose(other.predict_failure(ss), p, atol=1e-6)
    # a state saved before the buffer existed loads with the neutral 0.5
    old = {k: v for k, v in net.state_dict().items() if k != "decision_threshold"}
    other.load_state_dict(old)
    assert float(other.decision_threshold) == 0.5
