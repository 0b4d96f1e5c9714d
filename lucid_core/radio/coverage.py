"""Channel statistics of a twin over its navigation graph: best-server gain, SIR, deep shadow.

Per nav-graph node i with path gains g[i, b] (linear |h|^2, one per AP b):

* best-server gain  G_i = max_b g[i, b], reported in dB;
* SIR_i = G_i / sum_{b != b*} g[i, b] in dB: the best server against all other APs at equal
  power (full-load downlink SIR; by reciprocity also how strongly robot i's uplink reaches the
  other APs, which is what eq. (2) of the paper counts as interference). +inf with one AP;
* deep shadow: G_i more than ``shadow_margin_db`` (default 20 dB) below the median of G over the
  nodes. Why relative: it is a property of the twin alone (no rate, bandwidth or fleet size), so
  two twins compare on the same footing, and 20 dB is the difference between an aisle in line of
  sight of its AP and one behind a loaded rack row (the 15-20 dB rack-row loss of warehouse Wi-Fi
  design guides, ``docs/twin_highbay.md``): a node that deep is where the route starts to matter;
* noise-limited (only when a rate is given): G_i below the gain at which a robot reaches
  ``rate_bps`` alone on a fair share ``bandwidth_hz / share`` of its AP's band at full PSD with no
  interference, g_min = N0 (2^(R share / B) - 1) / rho_max. A node below it fails that operating
  point on its own, whatever the other robots do (an upper bound on what the RRM can serve there
  only in the fair-share sense: Alg. 1 may give a shadowed robot more than 1/share of the band).

Percentiles are numpy's linear interpolation (``np.percentile`` default) over the nodes.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from lucid_core.errors import LucidInputError

PERCENTILES = (5, 25, 50, 75, 95)
DEFAULT_SHADOW_MARGIN_DB = 20.0
_BIG = 1e300  # stands for +inf inside np.percentile (inf - inf would interpolate to nan)


def _pct(x: np.ndarray, qs=PERCENTILES) -> dict[int, float]:
    y = np.where(np.isposinf(x), _BIG, x)
    vals = np.percentile(y, qs)
    return {int(q): (float("inf") if v >= _BIG / 10 else float(v)) for q, v in zip(qs, vals)}


@dataclass
class CoverageStats:
    """Per-node statistics (arrays over the N nodes) and the thresholds used, dB."""

    gain_db: np.ndarray          # [N] best-server path gain
    sir_db: np.ndarray           # [N] best server vs the sum of all others; +inf with one AP
    best_bs: np.ndarray          # [N] index of the best server
    deep_shadow: np.ndarray      # [N] bool
    shadow_threshold_db: float   # median(gain_db) - shadow_margin_db
    shadow_margin_db: float
    noise_limited: np.ndarray | None = None  # [N] bool, when a rate was given
    noise_threshold_db: float | None = None
    operating_point: dict | None = None
    n_aps: int = 0

    @property
    def n_nodes(self) -> int:
        return int(self.gain_db.shape[0])

    @property
    def n_bs(self) -> int:
        return self.n_aps

    @property
    def deep_shadow_share(self) -> float:
        return float(self.deep_shadow.mean()) if self.n_nodes else 0.0

    @property
    def noise_limited_share(self) -> float | None:
        return None if self.noise_limited is None else float(self.noise_limited.mean())

    def gain_percentiles(self) -> dict[int, float]:
        return _pct(self.gain_db)

    def sir_percentiles(self) -> dict[int, float]:
        return _pct(self.sir_db)

    @property
    def gain_span_db(self) -> float:
        """max - min of the best-server gain over the nodes (dB)."""
        return float(self.gain_db.max() - self.gain_db.min())

    def summary(self) -> dict:
        """JSON-ready: counts, percentiles (p5..p95), spans, shares and thresholds."""
        gp, sp = self.gain_percentiles(), self.sir_percentiles()
        fin = lambda v: None if not np.isfinite(v) else round(float(v), 3)  # noqa: E731
        out = {
            "nodes": self.n_nodes,
            "gain_db": {f"p{q}": fin(v) for q, v in gp.items()},
            "sir_db": {f"p{q}": fin(v) for q, v in sp.items()},
            "gain_span_db": round(self.gain_span_db, 3),
            "gain_p95_p5_db": round(gp[95] - gp[5], 3),
            "deep_shadow_share": round(self.deep_shadow_share, 4),
            "deep_shadow_threshold_db": round(self.shadow_threshold_db, 3),
            "deep_shadow_margin_db": self.shadow_margin_db,
            "best_server_share": (np.bincount(self.best_bs, minlength=self.n_bs) / self.n_nodes).round(4).tolist(),
        }
        if self.noise_limited is not None:
            out["noise_limited_share"] = round(float(self.noise_limited.mean()), 4)
            out["noise_threshold_db"] = round(float(self.noise_threshold_db), 3)
            out["operating_point"] = self.operating_point
        return out


def noise_limited_gain_db(rate_bps: float, bandwidth_hz: float, rho_max: float, noise_psd: float,
                          share: float = 1.0) -> float:
    """Smallest gain (dB) at which a robot reaches ``rate_bps`` alone on ``bandwidth_hz / share``
    at PSD ``rho_max`` (W/Hz) over noise ``noise_psd`` (W/Hz): N0 (2^(R share / B) - 1) / rho_max."""
    for name, v in (("rate_bps", rate_bps), ("bandwidth_hz", bandwidth_hz), ("rho_max", rho_max),
                    ("noise_psd", noise_psd), ("share", share)):
        if not (np.isfinite(v) and v > 0):
            raise LucidInputError(name, f"must be a finite number > 0, got {v}")
    w = bandwidth_hz / share
    return float(10 * np.log10(noise_psd * np.expm1(rate_bps / w * np.log(2)) / rho_max))


def coverage_stats(gains: np.ndarray, *, shadow_margin_db: float = DEFAULT_SHADOW_MARGIN_DB,
                   rate_bps: float | None = None, bandwidth_hz: float | None = None, rho_max: float | None = None,
                   noise_psd: float | None = None, share: float = 1.0) -> CoverageStats:
    """Statistics of linear gains ``gains`` [N, B] (|h|^2 per node and AP; >= 0). With
    ``rate_bps`` (bit/s) also the noise-limited share for bandwidth ``bandwidth_hz`` (Hz per AP),
    ``rho_max`` and ``noise_psd`` (W/Hz) and ``share`` robots per AP."""
    g = np.asarray(gains, dtype=np.float64)
    if g.ndim != 2 or g.shape[0] < 1 or g.shape[1] < 1:
        raise LucidInputError("gains", f"expected [nodes, APs] with both >= 1, got shape {g.shape}")
    if not np.isfinite(g).all() or (g < 0).any():
        raise LucidInputError("gains", "linear gains must be finite and >= 0")
    if not (np.isfinite(shadow_margin_db) and shadow_margin_db >= 0):
        raise LucidInputError("shadow_margin_db", f"must be >= 0 dB, got {shadow_margin_db}")
    best = np.argmax(g, axis=1)
    gb = g[np.arange(g.shape[0]), best]
    other = g.sum(axis=1) - gb
    with np.errstate(divide="ignore"):
        gain_db = 10 * np.log10(gb)
        sir_db = np.where(other > 0, 10 * np.log10(gb / np.where(other > 0, other, 1.0)), np.inf)
    if not np.isfinite(gain_db).all():
        raise LucidInputError("gains", "a node has no AP with a gain > 0 (set a gain floor)")
    thr = float(np.median(gain_db) - shadow_margin_db)
    st = CoverageStats(gain_db=gain_db, sir_db=sir_db, best_bs=best, deep_shadow=gain_db < thr,
                       shadow_threshold_db=thr, shadow_margin_db=float(shadow_margin_db), n_aps=int(g.shape[1]))
    if rate_bps is not None:
        if bandwidth_hz is None or rho_max is None or noise_psd is None:
            raise LucidInputError("rate_bps", "a noise-limited share needs bandwidth_hz, rho_max and noise_psd")
        t = noise_limited_gain_db(rate_bps, bandwidth_hz, rho_max, noise_psd, share)
        st.noise_limited = gain_db < t
        st.noise_threshold_db = t
        st.operating_point = {"rate_mbps": rate_bps / 1e6, "bandwidth_mhz": bandwidth_hz / 1e6, "rho_max": rho_max,
                              "noise_psd": noise_psd, "robots_per_ap": share}
    return st


def load_twin_maps(twin_dir: Path | str):
    """(RadioMap, NavGraph) written by ``lucid twin build`` into ``twin_dir``."""
    from lucid_core.nav.from_twin import load_nav_graph
    from lucid_core.radio.radio_map import RadioMap

    d = Path(twin_dir)
    missing = [n for n in ("radio_map.npz", "nav_graph.npz") if not (d / n).is_file()]
    if missing:
        raise LucidInputError("TWIN_DIR", f"{d} has no {', '.join(missing)}; run `lucid twin build {d}` first")
    return RadioMap.load(d / "radio_map.npz"), load_nav_graph(d / "nav_graph.npz")


def twin_coverage(radio_map, graph, *, floor_db: float = -150.0, **kw) -> CoverageStats:
    """``coverage_stats`` of the twin's channel (``SionnaChannel``: bilinear in dB, unreached
    cells at ``floor_db``) at every nav-graph node."""
    from lucid_core.radio.channel import SionnaChannel

    return coverage_stats(SionnaChannel(radio_map, floor_db=floor_db).gains(graph.positions), **kw)
