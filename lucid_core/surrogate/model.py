"""FastConfigNet (paper Sec. IV, Fig. 3): multimodal encoder + MLP head -> failure probability.

* Radio branch, DeepSets [Zaheer17]: one CNN ``phi`` shared by every BS's map, then mean and max
  over the BSs of a sample (both permutation invariant and defined for any BS count), then ``rho``.
* Graph branch, GraphSAGE [Hamilton17]: ``SAGEConv`` layers over the whole nav graph (full batch:
  the graphs of a batch are stacked block-diagonally), read out by mean, max and the path-visit
  weighted sum (the nodes the robots actually traverse).
* Global branch: an MLP over scene and configuration scalars.
* Head: MLP over the concatenation, one logit, plus a direct linear path from the global features
  to the logit (``global_skip``): the analytic slot-load proxies and the fixed-slot verdicts are
  nearly linearly separable on their own, and a deep-only path under-fitted them (train accuracy
  0.986 without it).
* Decision threshold: ``decision_threshold`` (a buffer, so it travels in the ``state_dict`` that
  MLflow stores) is the P(fail) above which the model says "fails", chosen on the validation split
  by ``train.choose_threshold`` (the class-weighted loss moves the best cut away from 0.5).
  ``predict_failure`` returns the probability re-centred on it, ``sigmoid(logit - logit(t))``, so
  every consumer that cuts at 0.5 (screening's ``surrogate.threshold`` on 1 - P(fail), the CLI)
  applies the validated cut without knowing it.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass
from typing import Sequence

import numpy as np
import torch
from torch import nn
from torch_geometric.nn import SAGEConv
from torch_geometric.utils import scatter

from lucid_core.surrogate.features import C_MAP, GLOBAL_FEATURES, NODE_FEATURES, FeatureSample


@dataclass
class ModelHParams:
    """Architecture sizes; stored with every logged model so it can be rebuilt."""

    map_channels: int = C_MAP
    node_features: int = NODE_FEATURES
    global_features: int = GLOBAL_FEATURES
    # Small on purpose: <= 5 ms per candidate on one CPU thread (benchmarks/surrogate.py); the
    # informative inputs (SNR maps, slot-load proxies) carry the signal, not the width.
    cnn_channels: tuple[int, ...] = (8, 16)
    hidden: int = 16
    gnn_layers: int = 2
    head_hidden: int = 32
    dropout: float = 0.1
    global_skip: bool = True  # direct path global features -> logit
    global_skip_hidden: int = 0  # 0: linear path; > 0: one hidden ReLU layer of this width

    def to_dict(self) -> dict:
        d = asdict(self)
        d["cnn_channels"] = list(self.cnn_channels)
        return d

    @classmethod
    def from_dict(cls, d: dict) -> "ModelHParams":
        d = dict(d)
        d["cnn_channels"] = tuple(d.get("cnn_channels", (8, 16, 32)))
        d.setdefault("global_skip", False)  # models logged before the skip existed
        d.setdefault("global_skip_hidden", 0)
        return cls(**d)


class FastConfigNet(nn.Module):
    """``forward(batch) -> logit [B]`` of the failure probability; see ``collate`` for ``batch``."""

    def __init__(self, hp: ModelHParams | None = None):
        super().__init__()
        self.hp = hp = hp or ModelHParams()
        H = hp.hidden
        layers: list[nn.Module] = []
        c_in = hp.map_channels
        for k, c in enumerate(hp.cnn_channels):
            layers += [nn.Conv2d(c_in, c, 3, padding=1), nn.ReLU()]
            layers.append(nn.MaxPool2d(2) if k < len(hp.cnn_channels) - 1 else nn.AdaptiveAvgPool2d(1))
            c_in = c
        self.phi = nn.Sequential(*layers, nn.Flatten(), nn.Linear(c_in, H), nn.ReLU())
        self.rho = nn.Sequential(nn.Linear(2 * H, H), nn.ReLU())
        self.node_in = nn.Sequential(nn.Linear(hp.node_features, H), nn.ReLU())
        self.convs = nn.ModuleList(SAGEConv(H, H) for _ in range(hp.gnn_layers))
        self.glob = nn.Sequential(nn.Linear(hp.global_features, H), nn.ReLU(), nn.Linear(H, H), nn.ReLU())
        self.head = nn.Sequential(
            nn.Linear(H + 3 * H + H, hp.head_hidden),
            nn.ReLU(),
            nn.Dropout(hp.dropout),
            nn.Linear(hp.head_hidden, hp.head_hidden // 2),
            nn.ReLU(),
            nn.Linear(hp.head_hidden // 2, 1),
        )
        G, K = hp.global_features, hp.global_skip_hidden
        self.skip = None
        if hp.global_skip:
            self.skip = nn.Sequential(nn.Linear(G, K), nn.ReLU(), nn.Linear(K, 1)) if K > 0 else nn.Linear(G, 1)
        self.register_buffer("decision_threshold", torch.tensor(0.5))

    def load_state_dict(self, state_dict, strict: bool = True, assign: bool = False):
        """As ``nn.Module``'s; a state without ``decision_threshold`` (older models) keeps 0.5."""
        if "decision_threshold" not in state_dict:
            state_dict = dict(state_dict)
            state_dict["decision_threshold"] = torch.tensor(0.5)
        return super().load_state_dict(state_dict, strict=strict, assign=assign)

    def set_threshold(self, t: float) -> None:
        """Set the P(fail) decision threshold (clipped to [0.01, 0.99])."""
        self.decision_threshold.fill_(float(min(max(t, 0.01), 0.99)))

    def forward(self, b: dict) -> torch.Tensor:
        n = b["glob"].shape[0]
        # Radio: shared phi per BS map, DeepSets pooling per sample.
        e = self.phi(b["maps"])
        r = torch.cat(
            [scatter(e, b["bs_batch"], 0, dim_size=n, reduce="mean"),
             scatter(e, b["bs_batch"], 0, dim_size=n, reduce="max")],
            dim=1,
        )
        r = self.rho(r)
        # Graph: samples on the same nav graph form one "static graph" batch [b, N, F] (PyG
        # propagates along the node axis, -2), which is the block-diagonal full batch without
        # copying the edge index b times.
        g = torch.zeros(n, 3 * self.hp.hidden, dtype=r.dtype)
        for grp in b["graphs"]:
            h = self.node_in(grp["node_x"])
            for conv in self.convs:
                h = torch.relu(conv(h, grp["edge_index"])) + h  # residual keeps node identity
            ro = torch.cat([h.mean(1), h.amax(1), (h * grp["path_w"][..., None]).sum(1)], dim=1)
            g = g.index_copy(0, grp["idx"], ro)
        z = torch.cat([r, g, self.glob(b["glob"])], dim=1)
        out = self.head(z).squeeze(1)
        if self.skip is not None:
            out = out + self.skip(b["glob"]).squeeze(1)
        return out

    @torch.inference_mode()
    def predict_failure(self, samples: Sequence[FeatureSample], batch_size: int = 256, *,
                        raw: bool = False) -> np.ndarray:
        """P(validator rejects) for each sample, float64 ``[len(samples)]`` (eval mode, no grad).

        Re-centred on ``decision_threshold`` t (>= 0.5 iff the raw probability >= t) unless ``raw``.
        """
        was = self.training
        self.eval()
        t = float(self.decision_threshold)
        shift = 0.0 if raw else float(np.log(t / (1.0 - t)))
        out = []
        for k in range(0, len(samples), batch_size):
            out.append(torch.sigmoid(self(collate(samples[k : k + batch_size])) - shift).double().numpy())
        self.train(was)
        return np.concatenate(out) if out else np.zeros(0)


def collate(samples: Sequence[FeatureSample]) -> dict:
    """Stack samples into one batch: the maps of all BSs, per-graph groups, per-sample scalars.

    Keys: ``maps [sum B, C, S, S]``, ``bs_batch [sum B]`` (sample of each map), ``glob [n, G]``,
    ``label [n]`` (nan where unknown), and ``graphs``: one dict per distinct nav graph in the batch
    with ``idx [b]`` (its samples), ``node_x [b, N, F]``, ``path_w [b, N]``, ``edge_index [2, E]``.
    """
    groups: dict[tuple, list[int]] = {}
    for k, s in enumerate(samples):
        groups.setdefault((s.env_id, s.node_x.shape[0], id(s.edge_index)), []).append(k)
    graphs = []
    for idx in groups.values():
        graphs.append({
            "idx": torch.tensor(idx, dtype=torch.int64),
            "node_x": torch.from_numpy(np.stack([samples[k].node_x for k in idx])),
            "path_w": torch.from_numpy(np.stack([samples[k].path_w for k in idx])),
            "edge_index": torch.from_numpy(samples[idx[0]].edge_index),
        })
    return {
        "maps": torch.from_numpy(np.concatenate([s.maps for s in samples])),
        "bs_batch": torch.from_numpy(np.concatenate([np.full(len(s.maps), k, dtype=np.int64)
                                                     for k, s in enumerate(samples)])),
        "glob": torch.from_numpy(np.stack([s.glob for s in samples])),
        "label": torch.tensor([s.label for s in samples], dtype=torch.float32),
        "graphs": graphs,
    }
