"""LUCID's figures: a twin's radio maps and nav graph, an evaluation's radio map (best-server path
gain, dB) with robot trajectories, the design comparison, and a per-method sweep (grouped bars
with confidence intervals, e.g. runtime or max rate against the robot count). Each function writes one PNG (or one
per BS) with matplotlib's Agg backend and returns its path."""

from __future__ import annotations

from pathlib import Path
from typing import Sequence

import numpy as np


def save_figure(fig, out_path: str | Path, dpi: float | None = None) -> Path:
    """Write ``fig`` as one PNG at ``out_path`` atomically (a reader never sees half a file; the
    folder is created), close it, and return the path."""
    import io

    import matplotlib.pyplot as plt

    from lucid_core.io_atomic import atomic_write_bytes

    buf = io.BytesIO()
    fig.savefig(buf, format="png", **({"dpi": dpi} if dpi else {}))
    plt.close(fig)
    out = Path(out_path)
    out.parent.mkdir(parents=True, exist_ok=True)
    atomic_write_bytes(out, buf.getvalue())
    return out


def plot_radio_maps(rm, floor_db: float, out_dir: Path) -> list[Path]:
    """One PNG per BS (``path_gain_bs<b>.png``): path gain in dB (cells at or below ``floor_db``
    blank), every BS marked and the one shown highlighted."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    db = rm.path_gain_db(floor_db)
    shown = db[db > floor_db]
    vmin, vmax = (float(shown.min()), float(shown.max())) if shown.size else (floor_db, floor_db + 1)
    paths = []
    for b in range(rm.n_bs):
        fig, ax = plt.subplots(figsize=(7, 4.5), dpi=110)
        im = ax.imshow(db[b], origin="lower", extent=rm.extent(), cmap="viridis", vmin=vmin, vmax=vmax)
        ax.scatter(rm.bs_positions[:, 0], rm.bs_positions[:, 1], marker="^", s=60, c="white", edgecolors="k",
                   label="BS")
        ax.scatter(rm.bs_positions[b, 0], rm.bs_positions[b, 1], marker="^", s=120, c="red", edgecolors="k",
                   label=f"BS {b}")
        ax.set_xlabel("x [m]")
        ax.set_ylabel("y [m]")
        ax.set_title(f"path gain, BS {b} at z = {rm.bs_positions[b, 2]:.1f} m (plane z = {rm.z_m:.2f} m)")
        fig.colorbar(im, ax=ax, label="path gain [dB]")
        ax.legend(loc="upper right", fontsize=7)
        p = Path(out_dir) / f"path_gain_bs{b}.png"
        fig.tight_layout()
        paths.append(save_figure(fig, p))
    return paths


def plot_nav_graph(hm, free: np.ndarray, graph, out_dir: Path) -> Path:
    """``nav_graph.png``: the navigable mask (white) with the graph's nodes and edges on top."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.collections import LineCollection

    fig, ax = plt.subplots(figsize=(7, 4.5), dpi=110)
    ax.imshow(free, origin="lower", extent=hm.extent(), cmap="gray", vmin=0, vmax=1)
    src = np.repeat(np.arange(graph.n_nodes), np.diff(graph.indptr))
    segs = [(graph.positions[u], graph.positions[v]) for u, v in zip(src, graph.indices) if u < v]
    ax.add_collection(LineCollection(segs, colors="tab:blue", linewidths=0.6))
    ax.scatter(graph.positions[:, 0], graph.positions[:, 1], s=6, c="tab:orange", zorder=3)
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_title(f"navigation graph: {graph.n_nodes} nodes, {graph.n_edges} edges (white = navigable)")
    p = Path(out_dir) / "nav_graph.png"
    fig.tight_layout()
    return save_figure(fig, p)


def plot_radio_map_paths(
    out_path: str | Path,
    gain_db: np.ndarray,
    extent_m: Sequence[float],
    positions: np.ndarray,
    paths: Sequence[Sequence[int]],
    *,
    bs_xy: np.ndarray | None = None,
    slot_feasible: np.ndarray | None = None,
    title: str = "",
) -> Path:
    """Write a PNG: max over BSs of ``gain_db`` [B, ny, nx] (or [ny, nx]) on ``extent_m``
    (x0, x1, y0, y1 in metres), one line per robot path (node ids into ``positions`` [N, 2] m),
    start o / goal *, BSs as triangles, RRM-infeasible slots marked with red x."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    g = np.asarray(gain_db, float)
    best = g.max(axis=0) if g.ndim == 3 else g
    fig, ax = plt.subplots(figsize=(8, 5.5), dpi=110)
    im = ax.imshow(best, origin="lower", extent=tuple(extent_m), cmap="viridis", aspect="equal",
                   vmin=np.percentile(best, 2), vmax=best.max())
    fig.colorbar(im, ax=ax, label="best-server path gain (dB)")
    pos = np.asarray(positions, float)
    cmap = plt.get_cmap("tab10")
    for i, p in enumerate(paths):
        xy = pos[np.asarray(p, int)]
        c = cmap(i % 10)
        ax.plot(xy[:, 0], xy[:, 1], "-", color=c, lw=1.8)
        ax.plot(xy[0, 0], xy[0, 1], "o", color=c, ms=6, mec="k")
        ax.plot(xy[-1, 0], xy[-1, 1], "*", color=c, ms=11, mec="k")
        if slot_feasible is not None and len(slot_feasible) == len(p):
            bad = ~np.asarray(slot_feasible, bool)
            ax.plot(xy[bad, 0], xy[bad, 1], "x", color="red", ms=5)
    if bs_xy is not None and len(bs_xy):
        b = np.asarray(bs_xy, float)
        ax.plot(b[:, 0], b[:, 1], "^", color="white", ms=10, mec="k", label="BS")
        ax.legend(loc="upper right", fontsize=8)
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_title(title, fontsize=10)
    fig.tight_layout()
    return save_figure(fig, out_path)


COMPARISON_PANELS = (("transmit_power_dbm", "transmit power (dBm)"),
                     ("distance_travelled_m", "distance travelled per robot (m)"),
                     ("qos_job_throughput", "QoS-weighted job throughput\n(Mbit/s x jobs / min)"),
                     ("qos_service_throughput_mbps", "QoS-weighted service throughput (Mbit/s)"),
                     ("rrm_failure_rate", "deadlock-aware RRM failure rate"))


def plot_comparison(out_path: str | Path, rows: list[dict], title: str = "") -> Path:
    """The paper's comparison figure: one row of 5 panels per robot count (power, distance, job
    throughput, service throughput, failure rate against the rate in Mbit/s), one line per design
    with its 95 % confidence band over the seeds. ``rows``: ``compare.summarize`` output."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    counts = sorted({r["robots"] for r in rows})
    designs = sorted({r["design"] for r in rows})
    fig, axes = plt.subplots(len(counts), len(COMPARISON_PANELS), figsize=(4 * len(COMPARISON_PANELS), 3.2 * len(counts)),
                             squeeze=False)
    style = {"lucid": ("tab:blue", "LUCID"), "separated": ("tab:red", "Separated TP/RRM")}
    for i, k in enumerate(counts):
        for j, (m, label) in enumerate(COMPARISON_PANELS):
            ax = axes[i, j]
            for d in designs:
                rs = sorted((r for r in rows if r["robots"] == k and r["design"] == d), key=lambda r: r["rate_mbps"])
                x = np.array([r["rate_mbps"] for r in rs])
                y = np.array([r[m] for r in rs], float)
                ci = np.nan_to_num(np.array([r[m + "_ci95"] for r in rs], float))
                color, name = style.get(d, (None, d))
                ax.plot(x, y, "o-", color=color, label=name)
                ax.fill_between(x, y - ci, y + ci, color=color, alpha=0.2)
            ax.set_xlabel("required rate (Mbit/s)")
            ax.set_ylabel(label)
            ax.set_title(f"{k} robots", fontsize=9)
            ax.grid(alpha=0.3)
    axes[0, 0].legend(fontsize=8)
    if title:
        fig.suptitle(title)
    fig.tight_layout()
    return save_figure(fig, out_path, dpi=110)


def plot_evaluation(lake, evaluation_id: str, path: str | Path, title: str | None = None) -> Path:
    """Write the PNG of one archived evaluation: the best-server radio map of its ``radio_maps``
    row with the robots' trajectories, BSs and RRM-infeasible slots (``plot_radio_map_paths``).

    Everything comes from lake rows and their array files (checked against their SHA-256): the
    ``evaluations`` row ``evaluation_id`` and the ``radio_maps`` row it names. ``title`` defaults
    to "PLANNER, N robots @ R Mbit/s: OUTCOME". ``LucidInputError`` when either row is missing.
    """
    from lucid_core.errors import LucidInputError

    row = lake.get("evaluations", evaluation_id=evaluation_id)
    if row is None:
        raise LucidInputError("evaluation_id", f"no evaluation {evaluation_id!r} in the lake at {lake.root}")
    rm = lake.get("radio_maps", radio_map_id=row["radio_map_id"]) if row["radio_map_id"] else None
    if rm is None:
        raise LucidInputError("evaluation_id", f"evaluation {evaluation_id[:12]} names no radio map in the lake "
                              f"({row['radio_map_id']!r})")
    arr = lake.read_arrays(rm["tensor_uri"], rm["tensor_sha256"])
    nav = lake.read_arrays(rm["nav_graph_uri"], rm["nav_graph_sha256"])
    bs = np.asarray(rm["bs_positions_m"], float)[:, :2] if rm["bs_positions_m"] else None
    feas = lake.read_arrays(row["rrm_uri"], row["rrm_sha256"])["slot_feasible"] if row["rrm_uri"] else None
    if title is None:
        title = f"{row['planner']}, {row['n_robots']} robots @ {row['rate_mbps']:g} Mbit/s: {row['outcome']}"
    return plot_radio_map_paths(path, arr["gain_db"], arr["extent_m"].tolist(), nav["positions"], row["paths"] or [],
                                bs_xy=bs, slot_feasible=feas, title=title)


PHASE_STYLE = {"lucid": ("tab:blue", "LUCID"), "separated": ("tab:red", "Separated TP/RRM"),
               "fixed": ("tab:gray", "Fixed UE/QoS")}


def plot_phase_timeline(out_path: str | Path, rows: list[dict], title: str = "") -> Path:
    """The paper's multi-phase figure (Fig. 3): four panels against the phase, one line per design
    (``PHASE_STYLE``): the robot count and the rate (Mbit/s) each design ran at, with the operator's
    requested count and rate as black crosses (none where the request left it to the search), the
    goal-reaching ratio (reached / deployed robots) and the QoS-weighted job throughput (Mbit/s per
    minute). ``rows``: the ``phases`` rows of one run (``lucid_core.eval.phases``)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    phases = sorted({int(r["phase"]) for r in rows})
    labels = {int(r["phase"]): r.get("phase_label") or str(r["phase"]) for r in rows}
    panels = (("chosen_robots", "requested_robots", "robots"), ("chosen_rate_mbps", "requested_rate_mbps", "rate (Mbit/s)"),
              ("goal_ratio", None, "goal-reaching ratio"), ("job_throughput", None, "QoS job thr. (Mbit/s/min)"))
    fig, axes = plt.subplots(len(panels), 1, figsize=(7, 8.5), sharex=True)
    for ax, (col, req, ylabel) in zip(axes, panels):
        designs = [d for d in PHASE_STYLE if any(r["design"] == d for r in rows)]
        for j, d in enumerate(designs):
            by = {int(r["phase"]): r for r in rows if r["design"] == d}
            y = np.array([np.nan if by.get(k, {}).get(col) is None else float(by[k][col]) for k in phases])
            color, name = PHASE_STYLE[d]
            # a small horizontal offset per design keeps equal values of several designs visible
            ax.plot(np.array(phases) + (j - 1) * 0.06, y, "o-", color=color, label=name, alpha=0.9)
        if req is not None:
            by = {int(r["phase"]): r for r in rows if r["design"] == "lucid"}
            yr = np.array([np.nan if by.get(k, {}).get(req) is None else float(by[k][req]) for k in phases])
            if np.isfinite(yr).any():
                ax.plot(phases, yr, "kx", ms=9, mew=2, label="requested")
        ax.set_ylabel(ylabel)
        ax.grid(alpha=0.3)
    for k in phases:
        scene_rows = [r for r in rows if int(r["phase"]) == k]
        if k > phases[0] and scene_rows and any(r.get("scene") != p.get("scene") for r in scene_rows
                                                for p in rows if int(p["phase"]) == k - 1):
            for ax in axes:
                ax.axvline(k - 0.5, color="tab:green", ls="--", lw=1)
            axes[0].annotate("scene edit", (k - 0.5, 1.0), xycoords=("data", "axes fraction"), color="tab:green",
                             fontsize=8, ha="center", va="bottom")
    for k in phases:  # LUCID's search found nothing: every design ran at the state it kept
        if any(int(r["phase"]) == k and r["design"] == "lucid" and r.get("search_feasible") is False for r in rows):
            axes[0].annotate("no feasible point:\nstate kept", (k, 0.05), xycoords=("data", "axes fraction"),
                             color="tab:red", fontsize=7, ha="center", va="bottom")
    axes[-1].set_xticks(phases, [f"Phase {labels[k]}" for k in phases])
    axes[0].legend(fontsize=8, loc="best")
    if title:
        fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    return save_figure(fig, out_path, dpi=110)


def _num(v) -> float:
    try:
        return float(v)
    except (TypeError, ValueError):
        return float("nan")


def method_sweep_bars(rows: list[dict], value: str, *, ci: str | None = None, x: str = "robots",
                      method: str = "method", width: float = 0.8) -> tuple[list, dict[str, dict[str, np.ndarray]]]:
    """The layout of ``plot_method_sweep``: (sorted ``x`` values, {method: {"pos", "value", "err"}})
    with methods in first-seen order. Group i is centred on i; the methods share ``width``. A row
    whose ``value`` is missing or not finite gives no bar; a missing/NaN ``ci`` gives error 0.
    Values may be strings (rows read back from a CSV). Raises ``ValueError`` for no rows or
    rows that lack ``x``, ``method`` or ``value``."""
    if not rows:
        raise ValueError("plot_method_sweep: no rows")
    missing = sorted({k for r in rows for k in (x, method, value) if k not in r})
    if missing:
        raise ValueError(f"plot_method_sweep: rows lack {missing}")
    xs = sorted({r[x] for r in rows}, key=lambda v: (_num(v), str(v)))
    methods = list(dict.fromkeys(r[method] for r in rows))
    cell = {(r[x], r[method]): r for r in rows}
    w = width / max(len(methods), 1)
    out = {}
    for j, m in enumerate(methods):
        pos, val, err = [], [], []
        for i, xv in enumerate(xs):
            r = cell.get((xv, m))
            v = _num(r[value]) if r is not None else float("nan")
            if not np.isfinite(v):
                continue
            e = _num(r.get(ci)) if ci else float("nan")
            pos.append(i + (j - (len(methods) - 1) / 2) * w)
            val.append(v)
            err.append(e if np.isfinite(e) else 0.0)
        out[m] = {"pos": np.asarray(pos), "value": np.asarray(val), "err": np.asarray(err)}
    return xs, out


def plot_method_sweep(out_path: str | Path, rows: list[dict], value: str, *, ci: str | None = None,
                      x: str = "robots", method: str = "method", labels: dict[str, str] | None = None,
                      log_y: bool = False, ylabel: str = "", xlabel: str = "robots", title: str = "") -> Path:
    """Grouped bars: one group per ``x`` value (sorted), one bar per ``method`` (first-seen order,
    named by ``labels``), height ``row[value]``, error bar ``row[ci]`` (a 95 % CI half-width);
    layout and input rules of ``method_sweep_bars``. ``log_y``: logarithmic y axis, for runtimes
    spanning decades (the lower whisker is clipped at 10 % of the bar so it stays on the axis;
    values <= 0 get no bar). Writes one PNG (dpi 110) and returns its path."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    xs, bars = method_sweep_bars(rows, value, ci=ci, x=x, method=method)
    labels = labels or {}
    w = 0.8 / max(len(bars), 1)
    fig, ax = plt.subplots(figsize=(max(6.0, 1.1 * len(xs) + 0.25 * len(xs) * len(bars)), 4.2))
    cmap = plt.get_cmap("tab10")
    for j, (m, b) in enumerate(bars.items()):
        keep = b["value"] > 0 if log_y else np.ones(len(b["value"]), bool)
        if not keep.any():
            continue
        v, e = b["value"][keep], b["err"][keep]
        lo = np.minimum(e, 0.9 * v) if log_y else e
        ax.bar(b["pos"][keep], v, w * 0.95, color=cmap(j % 10), label=labels.get(m, m), yerr=np.vstack([lo, e]),
               capsize=2, error_kw={"elinewidth": 0.8})
    ax.set_xticks(range(len(xs)))
    ax.set_xticklabels([str(v) for v in xs])
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel or value)
    if log_y:
        ax.set_yscale("log")
    ax.grid(axis="y", alpha=0.3, which="both" if log_y else "major")
    ax.legend(fontsize=8, ncol=min(len(bars), 3))
    if title:
        ax.set_title(title, fontsize=10)
    fig.tight_layout()
    return save_figure(fig, out_path, dpi=110)


FEWSHOT_PANELS = (("accuracy", "Accuracy"), ("f1", "F1 score (failure class)"), ("loss", "Test loss (BCE)"))


def plot_fewshot(out_path: str | Path, groups: dict[str, dict[int, dict]], *, reference: dict[str, dict] | None = None,
                 title: str = "") -> Path:
    """The paper's few-shot figure: accuracy, F1 and test loss against the number of fine-tuning
    samples (0 = the model as trained, zero-shot), one bar per group (a scene or layout) per size.

    ``groups``: label -> {samples: {"accuracy", "f1", "loss"}} (sizes may differ between groups;
    the x axis is their union, a missing size leaves a gap). ``reference``: label -> the same three
    metrics, drawn as dashed lines across each panel (e.g. the paper's original model, the random
    split). The accuracy / F1 axes start just below the lowest value so near-1 bars stay apart.
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    sizes = sorted({k for g in groups.values() for k in g})
    fig, axs = plt.subplots(1, len(FEWSHOT_PANELS), figsize=(13, 4.6))
    w = 0.8 / max(len(groups), 1)
    colors = plt.get_cmap("tab10")
    for ax, (key, label) in zip(axs, FEWSHOT_PANELS):
        vals = []
        for j, (name, g) in enumerate(groups.items()):
            xs = [i for i, k in enumerate(sizes) if k in g]
            ys = [g[sizes[i]][key] for i in xs]
            vals += ys
            ax.bar(np.array(xs) + (j - (len(groups) - 1) / 2) * w, ys, w, label=name, color=colors(j))
        for j, (name, ref) in enumerate((reference or {}).items()):
            if key in ref:
                ax.axhline(ref[key], ls="--", lw=1, color=("k", "gray", "tab:brown")[j % 3], label=name)
                vals.append(ref[key])
        ax.set_xticks(range(len(sizes)), [str(k) for k in sizes])
        ax.set_xlabel("Number of fine-tuning samples (0 = zero-shot)")
        ax.set_ylabel(label)
        finite = [v for v in vals if np.isfinite(v)]
        if key != "loss" and finite:
            lo = max(0.0, np.floor((min(finite) - 0.01) * 50) / 50)
            ax.set_ylim(lo, 1.0)
        ax.grid(axis="y", alpha=0.3)
    # One legend under the panels: inside a panel it hides the near-1 bars.
    handles, labels = axs[0].get_legend_handles_labels()
    rows = -(-len(labels) // 3)
    fig.legend(handles, labels, loc="lower center", ncol=3, fontsize=8, frameon=False)
    if title:
        fig.suptitle(title, fontsize=10)
    fig.tight_layout(rect=(0, 0.05 * rows + 0.02, 1, 1))
    return save_figure(fig, out_path, dpi=110)
