"""The coverage figure of ``lucid twin stats``: CDFs of best-server gain and SIR over the nav
nodes, and a top-down map of the best-server gain with deep-shadow nodes and APs marked."""

from __future__ import annotations

from pathlib import Path

import numpy as np


def _cdf(ax, x: np.ndarray, label: str, **kw) -> None:
    v = np.sort(np.where(np.isfinite(x), x, np.nan))
    v = v[np.isfinite(v)]
    if v.size:
        ax.step(v, np.arange(1, v.size + 1) / x.size, where="post", label=label, **kw)


def plot_coverage(stats, graph, radio_map, path: Path, *, title: str = "", floor_db: float = -150.0) -> Path:
    """Write the three-panel PNG to ``path`` and return it. ``stats``: ``CoverageStats`` of
    ``graph``'s nodes; ``radio_map``: the twin's ``RadioMap`` (background of the map panel)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axs = plt.subplots(1, 3, figsize=(16, 4.8), dpi=100, gridspec_kw={"width_ratios": [1, 1, 1.25]})
    ax = axs[0]
    _cdf(ax, stats.gain_db, "best-server gain", color="tab:blue")
    ax.axvline(stats.shadow_threshold_db, color="tab:red", ls="--", lw=1,
               label=f"deep shadow < {stats.shadow_threshold_db:.1f} dB ({stats.deep_shadow_share:.1%})")
    if stats.noise_threshold_db is not None:
        ax.axvline(stats.noise_threshold_db, color="tab:purple", ls=":", lw=1,
                   label=f"noise-limited < {stats.noise_threshold_db:.1f} dB ({stats.noise_limited_share:.1%})")
    ax.set_xlabel("best-server path gain [dB]")
    ax.set_ylabel("share of nav nodes")
    ax.set_title("CDF of best-server gain")
    ax.legend(fontsize=7, loc="upper left")
    ax.grid(alpha=0.3)
    ax = axs[1]
    sir = stats.sir_db
    _cdf(ax, np.clip(sir, -40, 100), "SIR (best vs all other APs)", color="tab:green")
    ax.set_xlabel("SIR [dB] (clipped to [-40, 100])")
    ax.set_title(f"CDF of SIR, {stats.n_bs} APs")
    ax.grid(alpha=0.3)
    ax = axs[2]
    best_map = radio_map.path_gain_db(floor_db).max(axis=0)
    shown = best_map[best_map > floor_db]
    vmin, vmax = (float(np.percentile(shown, 1)), float(shown.max())) if shown.size else (floor_db, floor_db + 1)
    ax.imshow(best_map, origin="lower", extent=radio_map.extent(), cmap="Greys_r", vmin=vmin, vmax=vmax, alpha=0.6)
    sc = ax.scatter(graph.positions[:, 0], graph.positions[:, 1], c=stats.gain_db, s=7, cmap="viridis",
                    vmin=max(vmin, float(np.percentile(stats.gain_db, 1))), vmax=vmax)
    ds = stats.deep_shadow
    ax.scatter(graph.positions[ds, 0], graph.positions[ds, 1], marker="x", s=10, c="tab:red", lw=0.8,
               label=f"deep shadow ({ds.sum()} nodes)")
    bs = radio_map.bs_positions
    ax.scatter(bs[:, 0], bs[:, 1], marker="^", s=90, c="white", edgecolors="k", label="AP", zorder=4)
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_title("best-server gain at the nav nodes")
    fig.colorbar(sc, ax=ax, label="best-server gain [dB]")
    ax.legend(fontsize=7, loc="upper right")
    if title:
        fig.suptitle(title)
    fig.tight_layout()
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path)
    plt.close(fig)
    return path
