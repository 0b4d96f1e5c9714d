"""Fine-tuning keeps the starting weights when no epoch beats them on validation: a champion
fine-tuned on a handful of samples is never returned worse (on val) than it came in."""

from __future__ import annotations

import copy

import torch

from lucid_core.surrogate.features import featurize
from lucid_core.surrogate.synthetic import grid_twin
from lucid_core.surrogate.train import class_weights, fit, hparams_from_config, _val_loss
from lucid_core.surrogate.model import FastConfigNet, collate

from surrogate_helpers import random_candidates, tiny_cfg

torch.set_num_threads(1)


def _samples(n, seed):
    _, senv = grid_twin("ft", shape=(10, 12), n_bs=2)
    # label: many robots at a high rate fail (learnable from the global features)
    return [featurize(senv, c) for c in random_candidates(senv, n, seed=seed, label_fn=lambda i, r: i * r > 120e6)]


def test_fit_returns_initial_weights_when_training_only_hurts():
    cfg = tiny_cfg()
    train, val = _samples(40, 0), _samples(20, 1)
    torch.manual_seed(0)
    net = FastConfigNet(hparams_from_config(cfg.surrogate.model))
    net, hist, _ = fit(net, train, val, cfg.surrogate.train, max_epochs=6)  # a reasonable starting model
    start = copy.deepcopy(net.state_dict())
    # a destructive fine-tune: a huge learning rate on labels flipped w.r.t. val
    flipped = [copy.copy(s) for s in train]
    for s in flipped:
        s.label = 1.0 - s.label
    out, hist2, _ = fit(copy.deepcopy(net), flipped, val, cfg.surrogate.train, max_epochs=3, learning_rate=1.0)
    assert hist2[0]["epoch"] == -1  # the starting weights were scored first
    assert min(h["val_loss"] for h in hist2[1:]) > hist2[0]["val_loss"]  # every epoch made val worse
    for k, v in start.items():
        assert torch.equal(out.state_dict()[k], v), k
    w0, w1 = class_weights([s.label for s in flipped])
    loader = [collate(val)]
    assert _val_loss(out, loader, w0, w1) <= hist2[0]["val_loss"] + 1e-9
