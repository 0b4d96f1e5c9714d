"""Training FastConfigNet with Lightning (paper Sec. IV, "Model Training and Integration").

Class-weighted binary cross-entropy (each class weighs half of the loss, because congested
settings produce mostly infeasible samples), the stable stratified split of ``dataset``, early
stopping on the validation loss with the best epoch's weights restored, and the metrics
accuracy / F1 / AUROC / test loss on the held-out test split. ``test_loss`` is the *unweighted*
BCE (the number the paper reports next to accuracy and F1); ``val_loss`` is the weighted one the
early stopping watches.

The decision threshold on P(fail) is chosen on the validation split after training
(``choose_threshold``: the cut with the best val accuracy, ties to the better F1, then nearest
0.5) and stored in the model (``FastConfigNet.decision_threshold``), because the class-weighted
loss moves the accuracy-optimal cut away from 0.5 (for a 0.2 failure share the weighted optimum
sits about log(4) in logit toward "fails"). Metrics are reported at that stored threshold.
"""

from __future__ import annotations

import copy
import logging
import math
from dataclasses import dataclass, field
from typing import Sequence

import numpy as np
import torch

from lucid_core.errors import LucidInputError
from lucid_core.surrogate.dataset import FeatureDataset, Split, check_trainable, stratified_split
from lucid_core.surrogate.features import FeatureSample
from lucid_core.surrogate.metrics import classification_metrics
from lucid_core.surrogate.model import FastConfigNet, ModelHParams, collate


def hparams_from_config(mcfg) -> ModelHParams:
    """Architecture sizes of a ``[surrogate.model]`` section (``SurrogateModelConfig``)."""
    return ModelHParams(
        cnn_channels=tuple(mcfg.cnn_channels), hidden=mcfg.hidden, gnn_layers=mcfg.gnn_layers,
        head_hidden=mcfg.head_hidden, dropout=mcfg.dropout, global_skip=mcfg.global_skip,
        global_skip_hidden=mcfg.global_skip_hidden,
    )


def choose_threshold(p_fail: np.ndarray, labels: np.ndarray) -> float:
    """The P(fail) cut maximising accuracy on (``p_fail``, ``labels``); ties -> better F1, then
    nearest 0.5 in logit. Cuts are midpoints between consecutive distinct scores; 0.5 if empty."""
    p = np.asarray(p_fail, dtype=np.float64)
    y = np.asarray(labels) > 0.5
    if len(p) == 0 or y.all() or not y.any():
        return 0.5
    u = np.unique(p)
    cuts = np.concatenate([[0.5], (u[1:] + u[:-1]) / 2.0]) if len(u) > 1 else np.array([0.5])
    o = np.argsort(p)
    ps, ys = p[o], y[o]
    k = np.searchsorted(ps, cuts, side="left")  # samples below the cut are predicted feasible
    pos_below = np.concatenate([[0], np.cumsum(ys)])[k]
    tp = ys.sum() - pos_below
    fp = (len(ys) - k) - tp
    tn = k - pos_below
    acc = (tp + tn) / len(ys)
    f1 = 2 * tp / np.maximum(2 * tp + fp + (ys.sum() - tp), 1)
    lc = np.log(np.clip(cuts, 1e-6, 1 - 1e-6) / (1 - np.clip(cuts, 1e-6, 1 - 1e-6)))
    best = np.lexsort((np.abs(lc), -f1, -acc))[0]
    return float(cuts[best])


def class_weights(labels: np.ndarray) -> tuple[float, float]:
    """(w_feasible, w_failure) so that each class carries half of the loss; 1 where a class is absent."""
    y = np.asarray(labels) > 0.5
    n, n1 = len(y), int(y.sum())
    n0 = n - n1
    if n1 == 0 or n0 == 0:
        return 1.0, 1.0
    return n / (2.0 * n0), n / (2.0 * n1)


def weighted_bce(logits: torch.Tensor, y: torch.Tensor, w0: float, w1: float) -> torch.Tensor:
    w = torch.where(y > 0.5, torch.as_tensor(w1, dtype=logits.dtype), torch.as_tensor(w0, dtype=logits.dtype))
    return torch.nn.functional.binary_cross_entropy_with_logits(logits, y, weight=w)


def _lightning_module(net: FastConfigNet, lr: float, weight_decay: float, w0: float, w1: float,
                      plateau_patience: int = 0, initial_val: float = math.inf):
    import lightning as L

    class LitFastConfigNet(L.LightningModule):
        """Lightning wrapper: weighted BCE on train and val; keeps the best-val-loss weights."""

        def __init__(self) -> None:
            super().__init__()
            self.net = net
            # The starting weights are a candidate too (val loss ``initial_val``): fine-tuning a
            # champion on a few samples returns the champion itself when no epoch beats it on val.
            self.best_val = initial_val
            self.best_state = copy.deepcopy(net.state_dict())
            self.history: list[dict] = []
            self._val_losses: list[tuple[float, int]] = []

        def training_step(self, batch, _):
            loss = weighted_bce(self.net(batch), batch["label"], w0, w1)
            self.log("train_loss", loss, batch_size=len(batch["label"]), prog_bar=True)
            return loss

        def validation_step(self, batch, _):
            loss = weighted_bce(self.net(batch), batch["label"], w0, w1)
            self._val_losses.append((float(loss), len(batch["label"])))
            self.log("val_loss", loss, batch_size=len(batch["label"]), prog_bar=True)

        def on_validation_epoch_end(self) -> None:
            if not self._val_losses or self.trainer.sanity_checking:
                self._val_losses.clear()
                return
            tot = sum(n for _, n in self._val_losses)
            v = sum(l * n for l, n in self._val_losses) / tot
            self._val_losses.clear()
            self.history.append({"epoch": int(self.current_epoch), "val_loss": v})
            if v < self.best_val:
                self.best_val = v
                self.best_state = copy.deepcopy(self.net.state_dict())

        def configure_optimizers(self):
            opt = torch.optim.AdamW(self.net.parameters(), lr=lr, weight_decay=weight_decay)
            if plateau_patience <= 0:
                return opt
            sch = torch.optim.lr_scheduler.ReduceLROnPlateau(opt, mode="min", factor=0.3, patience=plateau_patience)
            return {"optimizer": opt, "lr_scheduler": {"scheduler": sch, "monitor": "val_loss"}}

    return LitFastConfigNet()


@dataclass
class TrainResult:
    """A trained model, its metrics per split and the ids of each split."""

    model: FastConfigNet
    metrics: dict[str, float]  # test_accuracy, test_f1, test_auroc, test_loss, val_*, train_*, sizes
    split_ids: dict[str, list[str]]
    history: list[dict] = field(default_factory=list)
    epochs: int = 0


def evaluate_model(model: FastConfigNet, samples: Sequence[FeatureSample], threshold: float = 0.5) -> dict[str, float]:
    """``classification_metrics`` of ``model`` on labelled ``samples`` (failure = positive)."""
    if not samples:
        return {}
    p = model.predict_failure(samples)
    return classification_metrics(p, np.array([s.label for s in samples]), threshold)


def fit(
    model: FastConfigNet,
    train: Sequence[FeatureSample],
    val: Sequence[FeatureSample],
    tcfg,
    *,
    max_epochs: int | None = None,
    learning_rate: float | None = None,
    progress: bool = False,
) -> tuple[FastConfigNet, list[dict], int]:
    """Lightning fit with early stopping on val loss; returns the model at its best val epoch.

    ``tcfg`` is a ``[surrogate.train]`` section (``SurrogateTrainConfig``)."""
    import lightning as L
    from lightning.pytorch.callbacks import EarlyStopping
    from torch.utils.data import DataLoader

    torch.set_num_threads(tcfg.torch_threads)
    L.seed_everything(tcfg.seed, workers=True, verbose=False)
    for name in ("lightning.pytorch", "lightning.fabric", "pytorch_lightning"):
        logging.getLogger(name).setLevel(logging.ERROR)
    w0, w1 = class_weights(np.array([s.label for s in train]))
    g = torch.Generator().manual_seed(tcfg.seed)
    tl = DataLoader(FeatureDataset(train), batch_size=tcfg.batch_size, shuffle=True, collate_fn=collate, generator=g)
    vl = DataLoader(FeatureDataset(val), batch_size=max(tcfg.batch_size, 128), shuffle=False, collate_fn=collate)
    initial = _val_loss(model, vl, w0, w1)
    lit = _lightning_module(model, learning_rate or tcfg.learning_rate, tcfg.weight_decay, w0, w1,
                            tcfg.lr_plateau_patience, initial_val=initial)
    trainer = L.Trainer(
        accelerator="cpu", devices=1, max_epochs=max_epochs or tcfg.max_epochs,
        max_steps=-1 if tcfg.max_steps is None else tcfg.max_steps,  # -1 is Lightning's "no step limit"
        callbacks=[EarlyStopping("val_loss", patience=tcfg.patience, mode="min")],
        logger=False, enable_checkpointing=False, enable_model_summary=False,
        enable_progress_bar=progress, num_sanity_val_steps=0, deterministic=False,
    )
    trainer.fit(lit, tl, vl)
    model.load_state_dict(lit.best_state)
    model.eval()
    return model, [{"epoch": -1, "val_loss": initial}] + lit.history, int(trainer.current_epoch)


def _val_loss(model: FastConfigNet, loader, w0: float, w1: float) -> float:
    """Class-weighted BCE of ``model`` over ``loader`` (sample-weighted mean over batches)."""
    model.eval()
    tot, n = 0.0, 0
    with torch.no_grad():
        for batch in loader:
            k = len(batch["label"])
            tot += float(weighted_bce(model(batch), batch["label"], w0, w1)) * k
            n += k
    model.train()
    return tot / n if n else math.inf


def train_surrogate(
    data: FeatureDataset | Sequence[FeatureSample],
    scfg,
    *,
    init: FastConfigNet | None = None,
    progress: bool = False,
) -> TrainResult:
    """Split ``data`` (stable, stratified) by ``scfg.train`` (``scfg``: the ``[surrogate]`` section),
    train (from ``init``'s weights if given), test.

    Raises ``LucidInputError`` for too few samples or one class only (``check_trainable``).
    """
    samples = list(data.samples if isinstance(data, FeatureDataset) else data)
    # Unlabelled samples (planner time-outs, label nan) are no training data: drop them.
    samples = [s for s in samples if np.isfinite(s.label)]
    labels = np.array([s.label for s in samples], dtype=np.float64)
    check_trainable(labels, min_samples=scfg.train.min_samples)
    split = stratified_split([s.sample_id for s in samples], labels, val_frac=scfg.train.val_frac,
                             test_frac=scfg.train.test_frac, split_seed=scfg.train.split_seed)
    parts = {k: [samples[i] for i in getattr(split, k)] for k in ("train", "val", "test")}
    if not parts["val"] or len({s.label for s in parts["train"]}) < 2:
        raise LucidInputError("evaluations", f"split {split.sizes()} leaves no val set or one class in train")
    model, history, epochs = train_on(parts["train"], parts["val"], scfg, init=init, progress=progress)
    metrics: dict[str, float] = {"decision_threshold": float(model.decision_threshold)}
    for k, ss in parts.items():
        for m, v in evaluate_model(model, ss, scfg.threshold).items():
            metrics[f"{k}_{m}"] = v
    return TrainResult(model=model, metrics=metrics,
                       split_ids={k: [s.sample_id for s in v] for k, v in parts.items()},
                       history=history, epochs=epochs)


def train_on(
    train: Sequence[FeatureSample],
    val: Sequence[FeatureSample],
    scfg,
    *,
    init: FastConfigNet | None = None,
    progress: bool = False,
) -> tuple[FastConfigNet, list[dict], int]:
    """The training recipe on a given (train, val) pair: a fresh model (or a copy of ``init``),
    ``fit`` with early stopping on ``val``, then the decision threshold chosen on ``val``
    (``scfg.train.tune_threshold``) and stored in the model. ``scfg``: the ``[surrogate]`` section.
    Returns (model, val-loss history, last epoch). ``train_surrogate`` and the leave-one-twin-out
    benchmark both train through it, so their numbers come from the same recipe."""
    model = copy.deepcopy(init) if init is not None else FastConfigNet(hparams_from_config(scfg.model))
    model, history, epochs = fit(model, train, val, scfg.train, progress=progress)
    t = 0.5
    if scfg.train.tune_threshold:
        t = choose_threshold(model.predict_failure(val, raw=True), np.array([s.label for s in val]))
    model.set_threshold(t)
    return model, history, epochs


def split_of(samples: Sequence[FeatureSample], tcfg) -> Split:
    """The split ``train_surrogate`` uses for these samples (same ids, same seed -> same split);
    ``tcfg`` is the ``[surrogate.train]`` section."""
    return stratified_split([s.sample_id for s in samples], np.array([s.label for s in samples]),
                            val_frac=tcfg.val_frac, test_frac=tcfg.test_frac, split_seed=tcfg.split_seed)
