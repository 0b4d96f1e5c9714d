"""Datasets for FastConfigNet: from in-memory candidates or from the lake's ``evaluations`` table.

The split is *stratified and stable*: each sample goes to train / val / test by a hash of its id
(the lake's ``evaluation_id``) and ``split_seed``, drawn separately within each class, so each
split holds about the same share of failures, and a row never moves between splits when the lake
grows. That is what lets the retrain flow compare a new model with the champion "on the same
test split": the champion never trained on any row of the challenger's test split.
"""

from __future__ import annotations

import hashlib
from dataclasses import dataclass
from typing import Iterator, Mapping, Sequence

import numpy as np
import torch
from torch.utils.data import Dataset

from lucid_core.errors import LucidInputError
from lucid_core.surrogate.features import Candidate, FeatureSample, SurrogateEnv, featurize_many

MIN_SAMPLES = 20
MIN_PER_CLASS = 4


class FeatureDataset(Dataset):
    """A list of ``FeatureSample``; use ``model.collate`` as the DataLoader's ``collate_fn``."""

    def __init__(self, samples: Sequence[FeatureSample]):
        self.samples = list(samples)

    def __len__(self) -> int:
        return len(self.samples)

    def __getitem__(self, k: int) -> FeatureSample:
        return self.samples[k]

    @property
    def labels(self) -> np.ndarray:
        return np.array([s.label for s in self.samples], dtype=np.float64)


def _u01(sample_id: str, split_seed: int) -> float:
    h = hashlib.blake2b(f"{split_seed}:{sample_id}".encode(), digest_size=8).digest()
    return int.from_bytes(h, "little") / 2.0**64


@dataclass
class Split:
    train: np.ndarray
    val: np.ndarray
    test: np.ndarray

    def sizes(self) -> dict[str, int]:
        return {"train": len(self.train), "val": len(self.val), "test": len(self.test)}


def stratified_split(
    sample_ids: Sequence[str], labels: np.ndarray, *, val_frac: float = 0.15, test_frac: float = 0.15,
    split_seed: int = 0,
) -> Split:
    """Index arrays of the train/val/test split (see module docstring).

    Within each class, a row whose id hashes to ``u < test_frac`` is a test row, ``u < test_frac +
    val_frac`` a val row, else a train row: per-class shares match the fractions up to sampling
    noise, and a row's split depends on its id only. A class too small to get one test and one val
    row that way (< ~1/test_frac rows) is split by hash rank instead, so each split still sees it.
    """
    labels = np.asarray(labels, dtype=np.float64)
    if len(sample_ids) != len(labels):
        raise LucidInputError("labels", f"{len(labels)} labels for {len(sample_ids)} samples")
    if np.any(np.isnan(labels)):
        raise LucidInputError("labels", "unlabelled samples in a training set", index=int(np.flatnonzero(np.isnan(labels))[0]))
    u = np.array([_u01(s, split_seed) for s in sample_ids])
    parts: dict[str, list[np.ndarray]] = {"train": [], "val": [], "test": []}
    for cls in (0.0, 1.0):
        idx = np.flatnonzero(labels == cls)
        uu = u[idx]
        test = uu < test_frac
        val = (uu >= test_frac) & (uu < test_frac + val_frac)
        if (test.sum() == 0 or val.sum() == 0) and len(idx) >= 3:
            # Rare class: guarantee one of each by rank (deterministic in the hashes).
            order = np.argsort(uu)
            test = np.zeros(len(idx), bool)
            val = np.zeros(len(idx), bool)
            n_te = max(1, int(round(test_frac * len(idx))))
            n_va = max(1, int(round(val_frac * len(idx))))
            test[order[:n_te]] = True
            val[order[n_te : n_te + n_va]] = True
        parts["test"].append(idx[test])
        parts["val"].append(idx[val])
        parts["train"].append(idx[~test & ~val])
    return Split(**{k: np.sort(np.concatenate(v)) for k, v in parts.items()})


def check_trainable(labels: np.ndarray, *, min_samples: int = MIN_SAMPLES, min_per_class: int = MIN_PER_CLASS) -> None:
    """Raise ``LucidInputError`` if a data set is too small or (nearly) one class only."""
    labels = np.asarray(labels)
    n = len(labels)
    n_fail = int((labels > 0.5).sum())
    if n < min_samples:
        raise LucidInputError("evaluations", f"{n} samples; training needs at least {min_samples}")
    if min(n_fail, n - n_fail) < min_per_class:
        raise LucidInputError(
            "evaluations",
            f"{n_fail} failures and {n - n_fail} feasible samples; training needs at least "
            f"{min_per_class} of each class (one class only?)",
        )


def build_dataset(envs: dict[str, SurrogateEnv], cands: Sequence[Candidate]) -> FeatureDataset:
    """Featurize labelled candidates into a ``FeatureDataset`` (in-memory samples)."""
    for k, c in enumerate(cands):
        if c.label is None:
            raise LucidInputError("label", "candidate has no validator verdict", index=k)
    return FeatureDataset(featurize_many(envs, cands))


def tensors_to_device(batch: dict[str, torch.Tensor], device: torch.device | str) -> dict[str, torch.Tensor]:
    return {k: v.to(device) for k, v in batch.items()}


def load_lake_samples(lake, *, env_loader=None, planners: Sequence[str] | None = None) -> tuple[list[FeatureSample], dict]:
    """Featurized, labelled samples of the lake's ``evaluations`` (wireless-planner rows).

    ``env_loader(env_id) -> SurrogateEnv`` (default: ``samples.env_from_lake``). Rows whose env
    cannot be loaded (no radio-map row, no nav graph, maps of another grid) are skipped and
    reported in ``info["skipped"]`` rather than failing the whole retrain. ``info`` also holds
    ``lake_version`` (Delta version of ``evaluations`` read), ``n_rows``, ``n_used``, ``envs``.
    """
    from lucid_core.surrogate.features import featurize
    from lucid_core.surrogate.samples import LABEL_PLANNERS, candidates_from_rows, env_from_lake

    version = lake.version("evaluations")
    cols = ["evaluation_id", "env_id", "planner", "cfg_json", "rate_mbps", "starts", "goals", "feasible", "failure_mode"]
    rows = lake.read("evaluations", columns=cols).to_pylist()
    cands = candidates_from_rows(rows, planners or LABEL_PLANNERS)
    loader = env_loader or (lambda eid: env_from_lake(lake, eid))
    envs: dict[str, SurrogateEnv | None] = {}
    skipped: dict[str, str] = {}
    out: list[FeatureSample] = []
    for c in cands:
        if c.env_id not in envs:
            try:
                envs[c.env_id] = loader(c.env_id)
            except LucidInputError as e:
                envs[c.env_id] = None
                skipped[c.env_id] = str(e)
        env = envs[c.env_id]
        if env is None:
            continue
        try:
            out.append(featurize(env, c))
        except LucidInputError as e:
            skipped[c.sample_id] = str(e)
    info = {"lake_version": version, "n_rows": len(rows), "n_used": len(out),
            "envs": sorted(k for k, v in envs.items() if v is not None), "skipped": skipped}
    return out, info


def leave_one_twin_out(samples_by_twin: Mapping[str, Sequence[FeatureSample]]
                       ) -> Iterator[tuple[str, list[FeatureSample], list[FeatureSample]]]:
    """Leave-one-twin-out folds: for each twin (in the mapping's order) ``(held-out name, train, test)``
    where ``test`` is every sample of that twin and ``train`` every sample of the other twins.

    No sample of the held-out twin's layout reaches ``train``, so a fold's test metrics say how
    the model does on a layout it never saw. Unlabelled samples (label nan: planner time-outs) are
    left out of both. Raises ``LucidInputError`` for fewer than 2 twins or a twin without labelled
    samples (its fold would be empty), and for a sample id found in two twins (it would leak).
    """
    clean = {k: [s for s in v if np.isfinite(s.label)] for k, v in samples_by_twin.items()}
    if len(clean) < 2:
        raise LucidInputError("twins", f"leave-one-twin-out needs at least 2 twins, got {len(clean)}")
    seen: dict[str, str] = {}
    for k, ss in clean.items():
        if not ss:
            raise LucidInputError("twins", f"twin {k!r} has no labelled samples")
        for s in ss:
            if seen.setdefault(s.sample_id, k) != k:
                raise LucidInputError("sample_id", f"{s.sample_id!r} is in twins {seen[s.sample_id]!r} and {k!r}")
    for held in clean:
        train = [s for k, ss in clean.items() if k != held for s in ss]
        yield held, train, list(clean[held])


def train_val_split(samples: Sequence[FeatureSample], *, val_frac: float, split_seed: int = 0
                    ) -> tuple[list[FeatureSample], list[FeatureSample]]:
    """``(train, val)`` of labelled ``samples``: the stable stratified hash split with no test part
    (a row whose id hashes below ``val_frac`` within its class is val), e.g. to pick the epoch and
    the threshold inside a leave-one-twin-out fold's training twins. A class with fewer rows than
    one val row's share still gives val one row (the rank rule of ``stratified_split``)."""
    labels = np.array([s.label for s in samples], dtype=np.float64)
    u = np.array([_u01(s.sample_id, split_seed) for s in samples])
    val = np.zeros(len(samples), bool)
    for cls in (0.0, 1.0):
        idx = np.flatnonzero(labels == cls)
        pick = u[idx] < val_frac
        if not pick.any() and len(idx) >= 2 and val_frac > 0:
            pick[np.argmin(u[idx])] = True
        val[idx[pick]] = True
    return [s for s, v in zip(samples, val) if not v], [s for s, v in zip(samples, val) if v]
