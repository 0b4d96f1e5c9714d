"""The operating point cfg(u) and the environment env of the problem template P[env, cfg(u)].

Paper Sec. II: cfg(u) collects the active robots I (with starts and goals), the active BS set B,
the slots T and the slot duration dt, v_max and d_min, the per-robot rates R_i, the limits B
(bandwidth per BS) and rho_max (PSD cap), the noise density N0, and the objective weight lambda.
Obstacles K are static in LUCID's twins: they are already carved out of the nav graph.
Units: metres, seconds, Hz, W/Hz, bit/s.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Sequence

import numpy as np

from lucid_core.errors import LucidInputError


@dataclass(eq=False)
class Environment:
    """env: the nav graph and the channel (h_{i,b} at any position) of one twin and BS layout.

    ``channel`` implements ``lucid_core.channel.ChannelModel`` (``n_bs``, ``gains(positions)``);
    ``env_id`` is a content hash naming this environment in the lake (e.g. the radio-map id).
    """

    graph: Any
    channel: Any
    env_id: str = ""
    scene_id: str | None = None
    twin_id: str | None = None
    radio_map_id: str | None = None


@dataclass(eq=False)
class OperatingPoint:
    """cfg(u): one candidate operating point (paper Sec. II).

    starts, goals: nav-graph node ids, one per active robot (I = len(starts)).
    rates_bps: R_i per robot, bit/s. bs: indices of the active BSs (None = every BS of env).
    slots: horizon T in slots; 0 = as long as the plan needs (robots wait at their goals).
    slot_s: dt, s. v_max_mps: m/s. d_min_m: metres. bandwidth_hz: B per BS, Hz.
    rho_max: PSD cap, W/Hz. noise_psd: N0, W/Hz. lambda_power: lambda, metres per (W/Hz).
    """

    starts: list[int]
    goals: list[int]
    rates_bps: np.ndarray
    bandwidth_hz: float
    rho_max: float
    noise_psd: float
    lambda_power: float
    slot_s: float = 1.0
    v_max_mps: float = 1.0
    d_min_m: float = 0.5
    slots: int = 0
    bs: list[int] | None = None
    meta: dict = field(default_factory=dict)

    def __post_init__(self) -> None:
        self.starts = [int(s) for s in self.starts]
        self.goals = [int(g) for g in self.goals]
        r = np.asarray(self.rates_bps, dtype=np.float64)
        if r.ndim == 0:
            r = np.full(len(self.starts), float(r))
        self.rates_bps = r
        self.validate()

    @property
    def robots(self) -> int:
        """I: number of active robots."""
        return len(self.starts)

    @property
    def rate_mbps(self) -> float:
        """The common per-robot rate in Mbit/s (the maximum when rates differ)."""
        return float(self.rates_bps.max()) / 1e6 if self.robots else 0.0

    def validate(self, graph: Any | None = None, n_bs: int | None = None) -> None:
        """Raise ``LucidInputError`` naming the field (and index) of anything out of range."""
        if len(self.starts) == 0:
            raise LucidInputError("cfg.starts", "at least one robot is needed")
        if len(self.goals) != len(self.starts):
            raise LucidInputError("cfg.goals", f"{len(self.goals)} goals for {len(self.starts)} starts")
        if self.rates_bps.shape != (len(self.starts),):
            raise LucidInputError("cfg.rates_bps", f"need one rate per robot ({len(self.starts)})")
        bad = np.flatnonzero(~np.isfinite(self.rates_bps) | (self.rates_bps <= 0))
        if bad.size:
            raise LucidInputError("cfg.rates_bps", "rates must be positive bit/s", index=int(bad[0]))
        for name in ("bandwidth_hz", "rho_max", "noise_psd", "slot_s", "v_max_mps", "d_min_m"):
            v = getattr(self, name)
            if not (np.isfinite(v) and v > 0):
                raise LucidInputError(f"cfg.{name}", f"must be positive, got {v}")
        if not (np.isfinite(self.lambda_power) and self.lambda_power >= 0):
            raise LucidInputError("cfg.lambda_power", f"must be >= 0, got {self.lambda_power}")
        if self.slots < 0:
            raise LucidInputError("cfg.slots", "must be >= 0")
        for field_name, nodes in (("cfg.starts", self.starts), ("cfg.goals", self.goals)):
            seen: dict[int, int] = {}
            for i, v in enumerate(nodes):
                if v in seen:
                    raise LucidInputError(field_name, f"node {v} used by robots {seen[v]} and {i}", index=i)
                seen[v] = i
                if graph is not None and not (0 <= v < graph.n_nodes):
                    raise LucidInputError(field_name, f"node {v} not in the nav graph ({graph.n_nodes} nodes)", index=i)
        if self.bs is not None:
            if len(self.bs) == 0:
                raise LucidInputError("cfg.bs", "at least one BS must be active")
            for j, b in enumerate(self.bs):
                if n_bs is not None and not (0 <= b < n_bs):
                    raise LucidInputError("cfg.bs", f"BS {b} not in the environment ({n_bs} BSs)", index=j)

    # ------------------------------------------------------------------ construction
    @classmethod
    def from_config(
        cls,
        cfg: Any,
        starts: Sequence[int],
        goals: Sequence[int],
        *,
        rate_mbps: float | None = None,
        bs: Sequence[int] | None = None,
    ) -> "OperatingPoint":
        """cfg(u) from a ``LucidConfig``: rates from ``rate_mbps`` (default cfg.problem.rate_mbps)."""
        rate = cfg.problem.rate_mbps if rate_mbps is None else float(rate_mbps)
        return cls(
            starts=list(starts),
            goals=list(goals),
            rates_bps=np.full(len(starts), rate * 1e6),
            bandwidth_hz=cfg.rrm.bandwidth_hz,
            rho_max=cfg.rrm.rho_max,
            noise_psd=cfg.rrm.noise_psd,
            lambda_power=cfg.problem.lambda_power,
            slot_s=cfg.nav.slot_s,
            v_max_mps=cfg.nav.v_max_mps,
            d_min_m=cfg.nav.d_min_m,
            # the operating point keeps its own 0 = "as long as the plan needs": it is part of the
            # hashed evaluation record, so ids of existing evaluations stay the same
            slots=0 if cfg.problem.slots is None else cfg.problem.slots,
            bs=list(bs) if bs is not None else None,
        )

    def to_dict(self) -> dict:
        """JSON-ready cfg(u) (what the lake's ``cfg_json`` column holds)."""
        return {
            "robots": self.robots,
            "starts": self.starts,
            "goals": self.goals,
            "rates_bps": self.rates_bps.tolist(),
            "bs": self.bs,
            "slots": self.slots,
            "slot_s": self.slot_s,
            "v_max_mps": self.v_max_mps,
            "d_min_m": self.d_min_m,
            "bandwidth_hz": self.bandwidth_hz,
            "rho_max": self.rho_max,
            "noise_psd": self.noise_psd,
            "lambda_power": self.lambda_power,
        }

    @classmethod
    def from_dict(cls, d: dict) -> "OperatingPoint":
        """Inverse of ``to_dict``; malformed input raises ``LucidInputError``."""
        if not isinstance(d, dict):
            raise LucidInputError("cfg", "must be a JSON object")
        known = {"starts", "goals", "rates_bps", "bs", "slots", "slot_s", "v_max_mps", "d_min_m",
                 "bandwidth_hz", "rho_max", "noise_psd", "lambda_power", "meta"}
        unknown = set(d) - known - {"robots"}
        if unknown:
            raise LucidInputError("cfg", f"unknown field(s) {sorted(unknown)}")
        for req in ("starts", "goals", "rates_bps", "bandwidth_hz", "rho_max", "noise_psd", "lambda_power"):
            if req not in d:
                raise LucidInputError(f"cfg.{req}", "missing")
        try:
            return cls(**{k: v for k, v in d.items() if k in known})
        except (TypeError, ValueError) as e:
            if isinstance(e, LucidInputError):
                raise
            raise LucidInputError("cfg", str(e)) from None
