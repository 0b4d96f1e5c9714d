"""Turn (twin, candidate cfg(u)) into FastConfigNet's tensors (paper Sec. IV, Fig. 3).

Three modalities, one per encoder of the model:

* **radio** — one image per BS, shape ``[C_MAP, S, S]``: channel 0 the BS's path gain turned into
  the SNR a robot would get at the PSD cap (``gain_db + 10 log10(rho_max / N0)``, so the same map
  means something different under another power budget), channel 1 the density of the robots'
  shortest paths, channel 2 their starts and goals. The DeepSets CNN sees each BS's map *together
  with where the robots go*; the paper does not say how the candidate enters the radio branch, and
  a map that does not know the robots cannot tell two candidates on the same twin apart.
* **graph** — the nav graph with per-node features (position, best and second-best SNR at the
  node, spectral efficiency at the cap, how many robots start / end / pass / meet there, and the
  load the candidate's rate puts on a link of that quality) for the GraphSAGE encoder.
* **global** — robot count, rate, demand against the BS pool's bandwidth, BS count, power budget,
  path statistics.

Conventions: radio maps are ``gain_db[b, row, col]`` path gain in dB; cell ``(row, col)`` covers
``x in origin_x + [col, col+1) * cell``, ``y in origin_y + [row, row+1) * cell`` (metres). Shortest
paths (fewest moves) are per robot, ignoring the others (what CBS starts from); one move = one slot.

Label convention: ``1.0`` = the validator *rejected* the candidate (the head predicts the failure
probability, as the paper writes); feasibility = ``1 - p_fail``.
"""

from __future__ import annotations

import hashlib
from dataclasses import dataclass, field
from functools import cached_property
from typing import Any, Sequence

import numpy as np
import scipy.sparse as sp
from scipy.sparse.csgraph import dijkstra

from lucid_core.errors import LucidInputError

MAP_SIZE = 32  # S: every radio map is resampled to S x S cells, so twins of any size share a model
C_MAP = 3
NODE_FEATURES = 10
GLOBAL_FEATURES = 12 + 11 + 2  # scene/config scalars, analytic slot-load proxies, fixed-slot RRM verdicts
# SNR range that matters for a 20 MHz uplink: below -10 dB a link carries nothing, above 50 dB
# more SNR adds little. Features are mapped to about [0, 1] over it.
_SNR_LO_DB, _SNR_HI_DB = -10.0, 50.0
_ALL_PAIRS_MAX = 3000  # graphs up to this many nodes keep all-pairs predecessors (<= 72 MB)


def _snr01(snr_db: np.ndarray) -> np.ndarray:
    return (np.clip(snr_db, _SNR_LO_DB, _SNR_HI_DB) - _SNR_LO_DB) / (_SNR_HI_DB - _SNR_LO_DB)


@dataclass(eq=False)
class SurrogateEnv:
    """One evaluation environment ``env`` as the surrogate sees it: radio maps + nav graph.

    ``gain_db``: ``[B, ny, nx]`` path gain per BS in dB; ``origin_m``: (x, y) of the corner of cell
    (0, 0) in metres; ``cell_size_m``: map cell edge, metres. ``positions`` ``[N, 2]`` metres and the
    CSR arrays ``indptr``/``indices``/``lengths`` (metres) are the nav graph. ``env_id`` names it
    (the lake's radio-map id); samples refer to their env by this id.
    """

    env_id: str
    gain_db: np.ndarray
    origin_m: tuple[float, float]
    cell_size_m: float
    positions: np.ndarray
    indptr: np.ndarray
    indices: np.ndarray
    lengths: np.ndarray
    _sp_cache: dict = field(default_factory=dict, repr=False)

    def __post_init__(self) -> None:
        g = np.asarray(self.gain_db, dtype=np.float32)
        if g.ndim == 2:
            g = g[None]
        if g.ndim != 3 or g.shape[0] < 1 or min(g.shape[1:]) < 1:
            raise LucidInputError("radio_maps", f"expected [B, ny, nx] path gain in dB, got shape {g.shape}")
        if not np.all(np.isfinite(g)):
            b = int(np.argwhere(~np.isfinite(g))[0, 0])
            raise LucidInputError("radio_maps", "path gain has NaN/inf cells", index=b)
        self.gain_db = g
        if not self.cell_size_m > 0:
            raise LucidInputError("radio_maps.cell_size_m", f"must be > 0, got {self.cell_size_m}")
        self.positions = np.asarray(self.positions, dtype=np.float64).reshape(-1, 2)
        self.indptr = np.asarray(self.indptr, dtype=np.int64)
        self.indices = np.asarray(self.indices, dtype=np.int64)
        self.lengths = np.asarray(self.lengths, dtype=np.float64)
        n = len(self.positions)
        if n == 0:
            raise LucidInputError("nav_graph", f"env {self.env_id!r} has no nav graph (0 nodes)")
        if len(self.indptr) != n + 1 or len(self.indices) != len(self.lengths):
            raise LucidInputError("nav_graph", "CSR arrays do not match the node count")
        # Which map cell each node lies in; a node outside the map means the maps belong to
        # another grid than the graph (another twin, another cell size).
        cols = np.floor((self.positions[:, 0] - self.origin_m[0]) / self.cell_size_m).astype(np.int64)
        rows = np.floor((self.positions[:, 1] - self.origin_m[1]) / self.cell_size_m).astype(np.int64)
        ny, nx = g.shape[1:]
        bad = np.flatnonzero((cols < 0) | (cols >= nx) | (rows < 0) | (rows >= ny))
        if len(bad):
            i = int(bad[0])
            raise LucidInputError(
                "radio_maps",
                f"map grid {ny}x{nx} cells of {self.cell_size_m} m at origin {tuple(self.origin_m)} "
                f"does not cover nav node at {self.positions[i].tolist()} m (radio maps of another grid?)",
                index=i,
            )
        self._rows, self._cols = rows, cols

    # --- constructors -------------------------------------------------------------------------
    @classmethod
    def from_objects(cls, env_id: str, radio_map: Any, graph: Any) -> "SurrogateEnv":
        """Build from a twin's ``RadioMap`` and a ``NavGraph`` (duck-typed, see module docstring).

        ``radio_map`` needs ``gain_db`` (or ``path_gain_db``) ``[B, ny, nx]``, ``cell_size_m`` (or
        ``cell_size``) and ``origin_m`` (or ``origin``); ``graph`` needs ``positions``, ``indptr``,
        ``indices``, ``lengths``. ``graph=None`` (a twin without a nav graph) is an input error.
        """
        if graph is None:
            raise LucidInputError("nav_graph", f"twin {env_id!r} has no nav graph")
        gain = _first_attr(radio_map, ("gain_db", "path_gain_db"), "radio_map")
        cell = _first_attr(radio_map, ("cell_size_m", "cell_size"), "radio_map")
        origin = _first_attr(radio_map, ("origin_m", "origin"), "radio_map")
        return cls(
            env_id=env_id,
            gain_db=np.asarray(gain),
            origin_m=(float(origin[0]), float(origin[1])),
            cell_size_m=float(cell),
            positions=np.asarray(graph.positions),
            indptr=np.asarray(graph.indptr),
            indices=np.asarray(graph.indices),
            lengths=np.asarray(graph.lengths),
        )

    # --- derived, cached per env -----------------------------------------------------------------
    @property
    def n_bs(self) -> int:
        return int(self.gain_db.shape[0])

    @property
    def n_nodes(self) -> int:
        return int(len(self.positions))

    @cached_property
    def csr(self) -> sp.csr_matrix:
        n = self.n_nodes
        # Hop counts, not metres: planners count cost in slots (one move = one slot).
        w = np.ones(len(self.indices))
        return sp.csr_matrix((w, self.indices, self.indptr), shape=(n, n))

    @cached_property
    def edge_index(self) -> np.ndarray:
        """``[2, E]`` int64 (source, target) of every directed CSR edge."""
        src = np.repeat(np.arange(self.n_nodes), np.diff(self.indptr))
        return np.stack([src, self.indices]).astype(np.int64)

    @cached_property
    def node_gain_db(self) -> np.ndarray:
        """``[N, B]`` path gain (dB) of each BS at each node's map cell."""
        return self.gain_db[:, self._rows, self._cols].T.copy()

    @cached_property
    def node_gain_lin(self) -> np.ndarray:
        """``[N, B]`` linear |h|^2 of each BS at each node's map cell."""
        return (10.0 ** (self.node_gain_db.astype(np.float64) / 10.0))

    @cached_property
    def pooled_gain_db(self) -> np.ndarray:
        """``[B, S, S]`` path gain (dB) block-averaged onto the model's S x S grid."""
        import torch
        import torch.nn.functional as F

        t = torch.from_numpy(self.gain_db)[:, None]
        return F.adaptive_avg_pool2d(t, (MAP_SIZE, MAP_SIZE))[:, 0].numpy()

    @cached_property
    def node_cell_small(self) -> np.ndarray:
        """``[N]`` flat index of each node's cell on the S x S grid."""
        ny, nx = self.gain_db.shape[1:]
        r = np.minimum(self._rows * MAP_SIZE // ny, MAP_SIZE - 1)
        c = np.minimum(self._cols * MAP_SIZE // nx, MAP_SIZE - 1)
        return (r * MAP_SIZE + c).astype(np.int64)

    @cached_property
    def pos01(self) -> np.ndarray:
        """``[N, 2]`` node positions scaled to [0, 1] over the map extent."""
        ny, nx = self.gain_db.shape[1:]
        ext = np.array([nx, ny], dtype=np.float64) * self.cell_size_m
        return ((self.positions - np.asarray(self.origin_m)) / ext).astype(np.float32)

    def radio_at_cap(self, budget_db: float) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """Candidate-independent radio features under a power budget ``rho_max / N0`` (dB):
        per node best and second-best SNR (dB) and spectral efficiency at the cap (bit/s/Hz), and
        the ``[B, S, S]`` SNR maps scaled to [0, 1]. Cached per budget (one per twin and config)."""
        key = ("radio", round(float(budget_db), 6))
        hit = self._sp_cache.get(key)
        if hit is None:
            snr_nodes = self.node_gain_db + budget_db  # [N, B] dB
            srt = np.sort(snr_nodes, axis=1)
            best = srt[:, -1]
            second = srt[:, -2] if self.n_bs > 1 else np.full(self.n_nodes, _SNR_LO_DB)
            se_best = np.log2(1.0 + 10.0 ** (np.clip(best, -50, 80) / 10.0))
            maps0 = _snr01(self.pooled_gain_db + budget_db).astype(np.float32)
            hit = self._sp_cache[key] = (best, second, se_best, maps0)
        return hit

    def _pred_rows(self, src: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(dist [len(src), N], pred [len(src), N]) of hop-count shortest paths from ``src``.

        Candidate independent: rows are computed once per source node and kept on the env (all
        sources at once for graphs up to ``_ALL_PAIRS_MAX`` nodes), so featurizing a batch of
        candidates on one twin costs no Dijkstra run after the first."""
        if self.n_nodes <= _ALL_PAIRS_MAX:
            if "all" not in self._sp_cache:
                d, p = dijkstra(self.csr, directed=True, unweighted=True, return_predecessors=True)
                self._sp_cache["all"] = (d.astype(np.float32), p.astype(np.int32))
            d, p = self._sp_cache["all"]
            return d[src], p[src]
        rows = self._sp_cache.setdefault("rows", {})
        miss = np.array([s for s in np.unique(src) if int(s) not in rows], dtype=np.int64)
        if len(miss):
            if len(rows) + len(miss) > 4096:  # bounded memory on very large graphs
                rows.clear()
            d, p = dijkstra(self.csr, directed=True, unweighted=True, indices=miss, return_predecessors=True)
            for k, s in enumerate(miss):
                rows[int(s)] = (d[k].astype(np.float32), p[k].astype(np.int32))
        return (np.stack([rows[int(s)][0] for s in src]), np.stack([rows[int(s)][1] for s in src]))

    def shortest_paths(self, starts: np.ndarray, goals: np.ndarray) -> list[np.ndarray]:
        """Node sequence of each robot's shortest start->goal path (independent of the others)."""
        dist, pred = self._pred_rows(np.asarray(starts, dtype=np.int64))
        paths = []
        for i, g in enumerate(goals):
            if not np.isfinite(dist[i, g]):
                raise LucidInputError("goals", f"goal node {int(g)} unreachable from start {int(starts[i])}", index=i)
            seq = [int(g)]
            p = pred[i]
            s = int(starts[i])
            while seq[-1] != s:
                seq.append(int(p[seq[-1]]))
            paths.append(np.asarray(seq[::-1], dtype=np.int64))
        return paths


def _first_attr(obj: Any, names: Sequence[str], what: str) -> Any:
    for n in names:
        if isinstance(obj, dict) and n in obj:
            return obj[n]
        if hasattr(obj, n):
            return getattr(obj, n)
    raise LucidInputError(what, f"has none of {list(names)}")


@dataclass
class Candidate:
    """One candidate operating point cfg(u) on an env, as far as the surrogate reads it.

    ``starts``/``goals``: node ids per robot; ``rates_bps``: required uplink rate per robot, bit/s
    (a scalar is broadcast); ``bandwidth_hz`` B per BS; ``rho_max`` PSD cap, W/Hz; ``noise_psd`` N0,
    W/Hz. ``label``: 1.0 rejected, 0.0 feasible, None unknown. ``sample_id``: stable id (the lake's
    evaluation id); it decides the sample's split, so it must not change between retrains.
    """

    env_id: str
    starts: np.ndarray
    goals: np.ndarray
    rates_bps: np.ndarray | float
    bandwidth_hz: float
    rho_max: float
    noise_psd: float
    label: float | None = None
    sample_id: str | None = None
    failure_mode: str | None = None

    def __post_init__(self) -> None:
        self.starts = np.asarray(self.starts, dtype=np.int64).reshape(-1)
        self.goals = np.asarray(self.goals, dtype=np.int64).reshape(-1)
        n = len(self.starts)
        if n == 0:
            raise LucidInputError("starts", "a candidate needs at least one robot")
        if len(self.goals) != n:
            raise LucidInputError("goals", f"{len(self.goals)} goals for {n} starts")
        r = np.asarray(self.rates_bps, dtype=np.float64).reshape(-1)
        if len(r) == 1:
            r = np.full(n, float(r[0]))
        if len(r) != n:
            raise LucidInputError("rates_bps", f"{len(r)} rates for {n} robots")
        if np.any(~(r > 0)):
            raise LucidInputError("rates_bps", "rates must be > 0 bit/s", index=int(np.flatnonzero(~(r > 0))[0]))
        self.rates_bps = r
        for name in ("bandwidth_hz", "rho_max", "noise_psd"):
            if not getattr(self, name) > 0:
                raise LucidInputError(name, f"must be > 0, got {getattr(self, name)}")
        if self.sample_id is None:
            h = hashlib.sha1()
            for a in (self.env_id.encode(), self.starts.tobytes(), self.goals.tobytes(), r.tobytes(),
                      np.array([self.bandwidth_hz, self.rho_max, self.noise_psd]).tobytes()):
                h.update(a)
            self.sample_id = h.hexdigest()[:16]

    @property
    def robots(self) -> int:
        return int(len(self.starts))


@dataclass
class FeatureSample:
    """Tensors of one candidate (numpy, float32): see the module docstring for the channels."""

    maps: np.ndarray  # [B, C_MAP, S, S]
    node_x: np.ndarray  # [N, NODE_FEATURES]
    edge_index: np.ndarray  # [2, E] int64 (shared with the env; never mutated)
    path_w: np.ndarray  # [N] path-visit weights summing to 1 (attention-free readout)
    glob: np.ndarray  # [GLOBAL_FEATURES]
    label: float  # 1 rejected, 0 feasible, nan unknown
    sample_id: str = ""
    env_id: str = ""


def slot_load_features(env: SurrogateEnv, cand: Candidate, occ: np.ndarray, budget_db: float) -> np.ndarray:
    """8 analytic load proxies of the candidate's slots (no solver call), float32.

    ``occ`` ``[I, T]``: node of each robot in each slot of its independent shortest path (robots
    wait at their goals). Each robot takes its strongest BS; at the PSD cap rho_max a robot needs
    bandwidth ``w_i = r_i / log2(1 + SINR_i)`` Hz, and BS ``b`` is overloaded when
    ``sum_{i in b} w_i > B``. SINR counts the other cells' robots as interferers at the cap,
    weighted by the share ``w_j / B`` of the band they occupy (two fixed-point passes): an upper
    bound on interference, the noise-limited load is the lower bound. Returned (log2 of loads,
    i.e. 0 = exactly full): noise-limited max BS load at slot 0 (the starts, fixed in every plan),
    at the last slot (the goals, fixed too) and over all slots; the same three with interference;
    the share of slots whose interference-aware load exceeds 1; and the pooled load
    ``sum_i w_i / (n_bs B)`` over the worst slot (a bound no association can beat).
    Why: the validator's verdict is mostly decided by whether the start/goal configurations and
    the congested middle slots can be served; these are what the RRM would find, computed in
    microseconds instead of a solver call (paper: the surrogate reads maps + configuration).
    """
    I, T = occ.shape
    B = env.n_bs
    g = 10.0 ** (env.node_gain_db[occ] / 10.0)  # [I, T, B] linear |h|^2
    snr_cap = g * (cand.rho_max / cand.noise_psd)  # noise-limited SNR at the cap
    a = np.argmax(g, axis=2)  # [I, T] best BS
    r = cand.rates_bps[:, None]  # [I, 1] bit/s
    W = cand.bandwidth_hz
    own = np.take_along_axis(snr_cap, a[..., None], 2)[..., 0]  # [I, T]
    w = r / np.log2(1.0 + own)  # Hz, noise-limited
    onehot = np.eye(B, dtype=np.float64)[a]  # [I, T, B]

    def bs_load(w_):
        return np.einsum("it,itb->tb", w_, onehot) / W  # [T, B]

    load_n = bs_load(w)
    w_i = w.copy()
    for _ in range(2):
        # interference at BS b from robots of other cells: sum_j g_jb * rho_max * share_j
        share = np.minimum(w_i / W, 1.0)  # [I, T]
        inter_b = np.einsum("itb,it->tb", g, share) - np.einsum("itb,it,itb->tb", g, share, onehot)
        inter_own = np.take_along_axis(inter_b[None].repeat(I, 0), a[..., None], 2)[..., 0]  # [I, T]
        sinr = np.take_along_axis(g, a[..., None], 2)[..., 0] * cand.rho_max / (
            cand.noise_psd + inter_own * cand.rho_max)
        w_i = r / np.log2(1.0 + sinr)
    load_i = bs_load(w_i)
    mx_n, mx_i = load_n.max(1), load_i.max(1)  # [T]
    pooled = (w_i.sum(0) / (B * W)).max()
    lg = lambda x: float(np.clip(np.log2(max(x, 1e-6)), -8.0, 8.0)) / 4.0
    pw = _least_power_ratio(g, a, w, onehot, cand)  # [T]
    return np.array([lg(mx_n[0]), lg(mx_n[-1]), lg(mx_n.max()), lg(mx_i[0]), lg(mx_i[-1]), lg(mx_i.max()),
                     float((mx_i > 1.0).mean()), lg(pooled), lg(pw[0]), lg(pw[-1]), lg(pw.max())], dtype=np.float32)


def fixed_slot_verdicts(env: SurrogateEnv, cand: Candidate) -> np.ndarray:
    """[2] float32: 1.0 where the per-slot RRM (``lucid_core.rrm.solve_slot``, Alg. 1) serves the
    robots at their *starts* (slot 0) and at their *goals* (the last slot), else 0.0.

    Why this is an input and not solving: the start and goal configurations are fixed by cfg(u)
    and appear in every plan the planner could return, so their verdicts are a necessary
    condition known before any planning (wireless CBS itself stops on them:
    ``wireless_infeasible_start/goals``). Two slot checks cost ~1 ms; the planner's search over
    the middle slots, which the network must still judge, is what the surrogate saves.
    """
    from lucid_core.rrm import solve_slot

    lin = env.node_gain_lin
    out = np.empty(2, dtype=np.float32)
    for k, nodes in enumerate((cand.starts, cand.goals)):
        r = solve_slot(lin[nodes], cand.rates_bps, bandwidth_hz=cand.bandwidth_hz, rho_max=cand.rho_max,
                       noise_psd=cand.noise_psd)
        out[k] = float(bool(r.feasible))
    return out


def _least_power_ratio(g: np.ndarray, a: np.ndarray, w: np.ndarray, onehot: np.ndarray, cand: Candidate) -> np.ndarray:
    """Per slot: max_i rho*_i / rho_max of the validator's power control (eq. 6, ``rrm.power``)
    for the best-BS association and each BS's band split in proportion to the noise-limited
    needs ``w`` ``[I, T]``; ``inf`` where no finite nonnegative PSD exists (rho(TS) >= 1, an
    interference burst). Batched over the slots (``rrm.least_power_batch``, the planner's
    certificate uses the same function)."""
    from lucid_core.rrm.power import least_power_batch

    I, T, B = g.shape
    W = cand.bandwidth_hz
    per_bs = np.einsum("it,itb->tb", w, onehot)  # [T, B]
    share = w / np.take_along_axis(per_bs.T[None].repeat(I, 0).transpose(0, 2, 1), a[..., None], 2)[..., 0]
    beta = np.maximum(W * share, 1.0)  # Hz, [I, T]
    rho = least_power_batch(g.transpose(1, 0, 2), cand.rates_bps[None, :], a.T, beta.T, cand.noise_psd)  # [T, I]
    return rho.max(axis=1) / cand.rho_max  # inf where no finite PSD vector exists


def featurize(env: SurrogateEnv, cand: Candidate) -> FeatureSample:
    """Features of ``cand`` on ``env``; raises ``LucidInputError`` on ids outside the graph."""
    if cand.env_id != env.env_id:
        raise LucidInputError("env_id", f"candidate is for env {cand.env_id!r}, got env {env.env_id!r}")
    n = env.n_nodes
    for name, arr in (("starts", cand.starts), ("goals", cand.goals)):
        bad = np.flatnonzero((arr < 0) | (arr >= n))
        if len(bad):
            raise LucidInputError(name, f"node id {int(arr[bad[0]])} outside the nav graph (0..{n - 1})", index=int(bad[0]))
    I = cand.robots
    B = env.n_bs
    budget_db = 10.0 * np.log10(cand.rho_max / cand.noise_psd)  # SNR at the cap for 0 dB path gain
    paths = env.shortest_paths(cand.starts, cand.goals)
    lens = np.array([len(p) - 1 for p in paths], dtype=np.float64)
    T = int(lens.max()) + 1
    # Slot-by-slot occupancy (robots wait at their goals after arriving): (node, slot) pairs.
    occ = np.empty((I, T), dtype=np.int64)
    for i, p in enumerate(paths):
        occ[i, : len(p)] = p
        occ[i, len(p):] = p[-1]
    visits = np.bincount(np.concatenate(paths), minlength=n).astype(np.float64)
    # max over slots of the robots sharing a node in the same slot (congestion where CBS must act)
    flat = (np.arange(T)[None, :] * n + occ).ravel()
    uniq, cnt = np.unique(flat, return_counts=True)
    meet = np.zeros(n)
    np.maximum.at(meet, uniq % n, cnt.astype(np.float64))
    meet = np.where(meet > 1, meet, 0.0)
    n_start = np.bincount(cand.starts, minlength=n).astype(np.float64)
    n_goal = np.bincount(cand.goals, minlength=n).astype(np.float64)

    best, second, se_best, maps0 = env.radio_at_cap(budget_db)  # dB, dB, bit/s/Hz at the cap, [B,S,S]
    r_mean = float(cand.rates_bps.mean())
    # Load a robot at this node puts on its BS if the BS shares B equally among I/B robots:
    # required bit/s/Hz over achievable bit/s/Hz (> 1 means that node cannot carry the rate).
    need_se = r_mean * max(I / B, 1.0) / cand.bandwidth_hz
    load = need_se / np.maximum(se_best, 1e-3)
    node_x = np.column_stack(
        [
            env.pos01[:, 0],
            env.pos01[:, 1],
            _snr01(best),
            _snr01(second),
            np.minimum(se_best / 10.0, 2.0),
            n_start / I,
            n_goal / I,
            visits / I,
            meet / I,
            np.minimum(load, 4.0) * (visits > 0),
        ]
    ).astype(np.float32)

    path_nodes = np.concatenate(paths)
    pw = visits / visits.sum()

    # Radio images: per-BS SNR map + shared path-density and start/goal channels.
    S = MAP_SIZE
    dens = np.bincount(env.node_cell_small[occ.ravel()], minlength=S * S).astype(np.float32) / (I * T)
    sg = np.bincount(env.node_cell_small[np.concatenate([cand.starts, cand.goals])], minlength=S * S).astype(np.float32)
    sg /= 2.0 * I
    # Scale densities up so a single robot's trace is visible next to SNR values in [0, 1].
    dens = np.minimum(dens * 16.0, 1.0).reshape(S, S)
    sg = np.minimum(sg * 16.0, 1.0).reshape(S, S)
    maps = np.empty((B, C_MAP, S, S), dtype=np.float32)
    maps[:, 0] = maps0
    maps[:, 1] = dens
    maps[:, 2] = sg

    se_path = se_best[path_nodes]
    glob = np.array(
        [
            I / 20.0,
            r_mean / 15e6,
            float(cand.rates_bps.max()) / 15e6,
            I * r_mean / (B * cand.bandwidth_hz),  # demand over the BS pool's bandwidth (bit/s/Hz)
            B / 8.0,
            budget_db / 120.0,
            np.log10(cand.bandwidth_hz) / 8.0,
            n / 2000.0,
            lens.mean() / 50.0,
            lens.max() / 50.0,
            need_se / max(float(se_path.min()), 1e-3) / 4.0,  # worst node on any path
            float((load[path_nodes] > 1.0).mean()),
        ],
        dtype=np.float32,
    )
    glob = np.concatenate([glob, slot_load_features(env, cand, occ, budget_db), fixed_slot_verdicts(env, cand)])
    return FeatureSample(
        maps=maps,
        node_x=node_x,
        edge_index=env.edge_index,
        path_w=pw.astype(np.float32),
        glob=glob,
        label=float("nan") if cand.label is None else float(cand.label),
        sample_id=str(cand.sample_id),
        env_id=env.env_id,
    )


def featurize_many(envs: dict[str, SurrogateEnv], cands: Sequence[Candidate]) -> list[FeatureSample]:
    """``featurize`` for each candidate; unknown env ids are an input error naming the index."""
    out = []
    for k, c in enumerate(cands):
        env = envs.get(c.env_id)
        if env is None:
            raise LucidInputError("env_id", f"no env {c.env_id!r} loaded", index=k)
        out.append(featurize(env, c))
    return out
