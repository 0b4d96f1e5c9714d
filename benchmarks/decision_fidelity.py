"""Decision-level twin fidelity (issue 18): does decimation change LUCID's answers?

    .venv/bin/python benchmarks/decision_fidelity.py --dirs data/bench/fid18_small_base,data/bench/fid18_small_render
        [--robots 4,8,12,16,20] [--rates 3,6,9,12,15] [--seeds 1,2] [--time-limit 5] [--out-csv ...]

Input: the ``--out`` folders of ``benchmarks/fidelity.py`` (their ``twin_<ratio>`` twins). For each
folder, every decimated twin is compared with its 100 % twin as LUCID uses them:

* Radio map of each twin at the twin's operating point (``radio.samples_per_tx`` rays per BS,
  ``radio.seed``: what ``lucid twin build`` traces), the study's 4 automatic ceiling BSs, one
  ``SionnaChannel`` per twin (cached in ``<dir>/decision_map_<ratio>.npz``).
* The nav graph of the 100 % twin is used for every twin of the pair, so both see the same starts
  and goals (``sample_starts_goals`` with the operating point's seed); the nav graph each twin would
  build itself is reported beside it (node count, share of the 100 % nodes it keeps).
* Operating points: robot counts x rates (Mbit/s, the same rate for every robot) x seeds. Verdict =
  the LUCID default planner (``planner.method``, ``planner.branching``, ``planner.w``) with the
  ``RrmSlotValidator`` of that twin's channel finds a plan that the validator accepts at every slot.
  Share of points whose verdict agrees with the 100 % twin's. "Transfer": a plan found on the
  decimated twin that the 100 % twin's validator also accepts (share of the decimated twin's
  feasible points).
* Maximum achievable rate per robot count: the largest rate on the 0.5 Mbit/s grid in (0, 30]
  with a verified plan (bisection between the grid verdicts, as ``benchmarks/max_rate.py``),
  per seed; agreement = |max rate (decimated) - max rate (100 %)| <= 0.5 Mbit/s (one grid step).
* Best-server SINR error at the nav nodes: per node, the linear gain of each BS averaged over a
  robot-sized footprint (the AMR asset's 1.0 x 0.7 m, 5 x 5 points), SINR = G_best / (sum of the
  other BSs' G + N0 / rho_max) (all APs at the PSD cap: the downlink-style best-server SINR that
  ``lucid twin stats`` reports as SIR, plus the RRM's noise), error = decimated - 100 % in dB:
  mean, RMSE, 95th percentile of |error|.

Planner time limit per plan: ``--time-limit`` (the configured 60 s would make the grid hours long on
two CPU cores; a plan that runs out counts as infeasible on both twins alike).
"""

from __future__ import annotations

import argparse
import csv
import os
import statistics
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

RATE_STEP = 0.5  # Mbit/s grid of the maximum achievable rate
RATE_MAX = 30.0


def _ints(t: str) -> list[int]:
    return [int(x) for x in t.split(",") if x]


def twin_dirs(d: Path) -> dict[float, Path]:
    """{ratio: twin folder} of one fidelity output folder."""
    out = {}
    for p in sorted(d.glob("twin_[0-9][0-9][0-9]")):
        if (p / "scene.xml").exists():
            out[int(p.name.split("_")[1]) / 100.0] = p
    return out


def radio_maps(d: Path, twins: dict[float, Path], cfg, bbox: np.ndarray, bs: np.ndarray) -> dict[float, object]:
    """RadioMap per ratio at the operating point; traced once, cached as ``d/decision_map_<ratio>.npz``."""
    from lucid_core.radio.radio_map import RadioMap
    from lucid_core.radio.solver import trace_radio_map

    maps = {}
    for r, t in twins.items():
        cache = d / f"decision_map_{int(round(r * 100)):03d}.npz"
        if (t / "radio_map_set0.npz").exists():  # fidelity.py's ray set 0 at samples_per_tx is this very map
            cache = t / "radio_map_set0.npz"
        if cache.exists():
            maps[r] = RadioMap.load(cache)
            continue
        t0 = time.perf_counter()
        maps[r], tm = trace_radio_map(t / "scene.xml", bs, cfg.radio, bbox=bbox, z_m=cfg.radio.robot_antenna_height_m)
        maps[r].save(cache)
        print(f"  traced {t.name}: load {tm['load_s']:.2f} s + solve {tm['solve_s']:.2f} s "
              f"({time.perf_counter() - t0:.1f} s)", flush=True)
    return maps


RESEED = "100_reseed"  # the pseudo-ratio of the noise-floor row


def reseeded_map(d: Path, twin: Path, cfg, bbox: np.ndarray, bs: np.ndarray):
    """The 100 % twin's RadioMap from an independent ray set of the operating density: seed
    ``radio.seed + 1`` and a different Fibonacci direction lattice (``samples_per_tx`` + 2 %, as
    ``benchmarks/fidelity.py``'s ray set 1: a new seed alone keeps every ray direction); cached as
    ``d/decision_map_100_set1.npz``."""
    from benchmarks.fidelity import lattice_samples
    from lucid_core.radio.radio_map import RadioMap
    from lucid_core.radio.solver import trace_radio_map

    cache = d / "decision_map_100_set1.npz"
    if cache.exists():
        return RadioMap.load(cache)
    n = lattice_samples(cfg.radio.samples_per_tx, 1)
    m, tm = trace_radio_map(twin / "scene.xml", bs, cfg.radio, bbox=bbox, z_m=cfg.radio.robot_antenna_height_m,
                            seed=int(cfg.radio.seed) + 1, samples_per_tx=n)
    m.save(cache)
    print(f"  traced {twin.name} with ray set 1 ({n:,} rays per BS): load {tm['load_s']:.2f} s + solve {tm['solve_s']:.2f} s", flush=True)
    return m


def footprint_gains(ch, pos: np.ndarray, size=(1.0, 0.7), n: int = 5) -> np.ndarray:
    """Linear gains [N, B] averaged over an axis-aligned ``size`` (m) footprint (n x n points) at each node."""
    ox, oy = np.meshgrid(np.linspace(-size[0] / 2, size[0] / 2, n), np.linspace(-size[1] / 2, size[1] / 2, n))
    off = np.stack([ox.ravel(), oy.ravel()], 1)
    acc = 0.0
    for o in off:
        acc = acc + ch.gains(pos[:, :2] + o)
    return acc / len(off)


def best_server_sinr_db(G: np.ndarray, noise_over_rho: float) -> np.ndarray:
    """SINR (dB) of the best BS per row of linear gains [N, B] against the others plus noise."""
    best = G.max(axis=1)
    return 10 * np.log10(best / (G.sum(axis=1) - best + noise_over_rho))


def verdict(g, ch, G, st, go, rate_mbps, cfg, d_min, limit) -> tuple[bool, list | None]:
    """(feasible, paths): the default planner with the twin's RRM validator at ``rate_mbps``."""
    from lucid_core.planning import RrmSlotValidator, plan

    v = RrmSlotValidator(g, ch, rate_mbps * 1e6, cfg.rrm, node_gains=G)
    pc = cfg.planner
    res = plan(g, st, go, pc.method, w=pc.w, validator=v if pc.method.startswith("w") else None, d_min_m=d_min,
               time_limit_s=limit, node_limit=pc.node_limit, branching=pc.branching,
               wireless_window=pc.wireless_window)
    if not res.solved:
        return False, None
    return v.validate(res.paths) is None, res.paths


def max_rate(grid: dict[float, bool], fn) -> float:
    """Largest rate on the 0.5 Mbit/s grid with fn(rate) true, bisecting between the grid verdicts
    ``grid`` {rate: feasible} (feasibility assumed to fall with the rate, as in max_rate.py)."""
    ok = [r for r, f in grid.items() if f]
    bad = [r for r, f in grid.items() if not f]
    lo = max(ok) if ok else 0.0
    hi = min([r for r in bad if r > lo], default=RATE_MAX + RATE_STEP)
    a, b = int(round(lo / RATE_STEP)), int(round(hi / RATE_STEP)) - 1  # answer index in [a, b]
    while a < b:
        mid = (a + b + 1) // 2
        if fn(mid * RATE_STEP):
            a = mid
        else:
            b = mid - 1
    return a * RATE_STEP


def study(d: Path, cfg, args) -> tuple[list[dict], list[dict], list[dict]]:
    from lucid_core.nav.from_twin import build_nav_graph
    from lucid_core.nav.heightmap import trace_height_map
    from lucid_core.problem import sample_starts_goals
    from lucid_core.radio.bs_layout import bs_layout
    from lucid_core.radio.channel import SionnaChannel
    from lucid_core.scene.mitsuba_export import twin_bbox

    twins = twin_dirs(d)
    if 1.0 not in twins:
        raise SystemExit(f"{d}: no twin_100 (run benchmarks/fidelity.py --out {d} first)")
    ratios = [r for r in sorted(twins) if r < 1.0 and (not args.ratios or r in args.ratios)]
    twins = {r: twins[r] for r in [*ratios, 1.0]}
    bbox = twin_bbox(twins[1.0])
    bs = bs_layout([], bbox, height_m=cfg.radio.bs_height_m, floor_z=0.0)  # as benchmarks/fidelity.py
    maps = radio_maps(d, twins, cfg, bbox, bs)
    graphs = {r: build_nav_graph(trace_height_map(t / "scene.xml", cfg.radio, cfg.nav, bbox=bbox), cfg.nav)
              for r, t in twins.items()}
    if args.noise_floor:
        # the decision-level noise floor: the 100 % twin itself, traced with another ray set, scored
        # against the reference exactly like a decimated twin (what ray noise alone changes)
        maps[RESEED] = reseeded_map(d, twins[1.0], cfg, bbox, bs)
        graphs[RESEED] = graphs[1.0]
        ratios.append(RESEED)
    chans = {r: SionnaChannel(m, floor_db=cfg.radio.gain_floor_db) for r, m in maps.items()}
    g = graphs[1.0]
    pos = np.asarray(g.positions, float)
    d_min = cfg.nav.d_min_m
    G = {r: ch.gains(pos) for r, ch in chans.items()}
    n_over_rho = cfg.rrm.noise_psd / cfg.rrm.rho_max
    sinr = {r: best_server_sinr_db(footprint_gains(ch, pos), n_over_rho) for r, ch in chans.items()}
    inst = {(k, s): sample_starts_goals(g, k, seed=s, d_min_m=d_min) for k in args.robots for s in args.seeds}

    points, rates_rows, summary = [], [], []
    verdicts: dict[float, dict] = {}
    plans: dict[float, dict] = {}
    for r in [1.0, *ratios]:  # the reference first: every decimated twin is scored against it
        verdicts[r], plans[r] = {}, {}
        t0 = time.perf_counter()
        for (k, s), (st, go) in inst.items():
            for R in args.rates:
                ok, paths = verdict(g, chans[r], G[r], st, go, R, cfg, d_min, args.time_limit)
                verdicts[r][(k, s, R)] = ok
                plans[r][(k, s, R)] = paths
        mr = {}
        for (k, s), (st, go) in inst.items():
            grid = {R: verdicts[r][(k, s, R)] for R in args.rates}
            mr[(k, s)] = max_rate(grid, lambda R: verdict(g, chans[r], G[r], st, go, R, cfg, d_min,
                                                          args.time_limit)[0])
        verdicts[r]["max_rate"] = mr
        print(f"  {d.name} {r if r == RESEED else f'{int(r * 100)} %'}: {len(inst) * len(args.rates)} points + max rates in "
              f"{time.perf_counter() - t0:.0f} s", flush=True)
    ref = verdicts[1.0]
    from lucid_core.planning import RrmSlotValidator

    v_ref = RrmSlotValidator(g, chans[1.0], 1.0, cfg.rrm, node_gains=G[1.0])
    for r in ratios:
        agree, transfer, feas = 0, 0, 0
        for (k, s, R), ok in ((key, v) for key, v in verdicts[r].items() if key != "max_rate"):
            same = ok == ref[(k, s, R)]
            agree += same
            tr = None
            if ok:
                feas += 1
                v_ref.rates = np.atleast_1d(np.float64(R * 1e6))
                v_ref.cache.clear()
                v_ref.verdicts.clear()
                tr = v_ref.validate(plans[r][(k, s, R)]) is None
                transfer += tr
            points.append({"scene": d.name, "ratio": r, "robots": k, "seed": s, "rate_mbps": R, "feasible": ok,
                           "feasible_100": ref[(k, s, R)], "agree": same, "plan_valid_on_100": tr})
        diffs = {}
        for (k, s), m in verdicts[r]["max_rate"].items():
            m0 = ref["max_rate"][(k, s)]
            diffs.setdefault(k, []).append(m - m0)
            rates_rows.append({"scene": d.name, "ratio": r, "robots": k, "seed": s, "max_rate_mbps": m,
                               "max_rate_100_mbps": m0, "diff_mbps": m - m0})
        e = sinr[r] - sinr[1.0]
        gi = graphs[r]
        keep = _share_kept(pos, np.asarray(gi.positions, float))
        n_pts = len(inst) * len(args.rates)
        summary.append({
            "scene": d.name, "ratio": r, "points": n_pts, "verdict_agree_pct": round(100 * agree / n_pts, 1),
            "feasible_pct": round(100 * feas / n_pts, 1),
            "feasible_100_pct": round(100 * sum(v for key, v in ref.items() if key != "max_rate") / n_pts, 1),
            "plans_valid_on_100_pct": round(100 * transfer / feas, 1) if feas else float("nan"),
            "max_rate_within_step_pct": round(100 * np.mean([abs(x) <= RATE_STEP + 1e-9 for v in diffs.values()
                                                             for x in v]), 1),
            "max_rate_all_counts_within_step": all(abs(statistics.median(v)) <= RATE_STEP + 1e-9
                                                   for v in diffs.values()),
            "max_rate_diff_median_by_count": ";".join(f"{k}:{statistics.median(v):+g}" for k, v in sorted(diffs.items())),
            "max_rate_abs_diff_max": max(abs(x) for v in diffs.values() for x in v),
            "sinr_err_mean_db": round(float(e.mean()), 3), "sinr_err_rmse_db": round(float(np.sqrt(np.mean(e ** 2))), 3),
            "sinr_err_p95_abs_db": round(float(np.percentile(np.abs(e), 95)), 3),
            "nav_nodes": int(len(gi.positions)), "nav_nodes_100": int(len(pos)), "nav_nodes_kept_pct": round(100 * keep, 1),
        })
    return points, rates_rows, summary


def _share_kept(ref_pos: np.ndarray, pos: np.ndarray) -> float:
    """Share of the reference nodes that are also nodes of the other graph (same lattice)."""
    a = {tuple(np.round(p[:2], 3)) for p in ref_pos}
    b = {tuple(np.round(p[:2], 3)) for p in pos}
    return len(a & b) / max(len(a), 1)


def _write(path: Path, rows: list[dict]) -> None:
    if not rows:
        return
    with open(path, "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--dirs", required=True, help="comma-separated fidelity.py --out folders")
    ap.add_argument("--ratios", type=lambda t: [float(x) for x in t.split(",") if x], default=None,
                    help="decimated ratios to score (default: every twin_<ratio> below 100 %%)")
    ap.add_argument("--robots", type=_ints, default=[4, 8, 12, 16, 20])
    ap.add_argument("--rates", type=lambda t: [float(x) for x in t.split(",") if x], default=[3, 6, 9, 12, 15])
    ap.add_argument("--seeds", type=_ints, default=[1, 2])
    ap.add_argument("--time-limit", type=float, default=5.0, help="planner time limit per plan (s)")
    ap.add_argument("--out-csv", default=None, help="folder for decision_*.csv (default: the first --dirs)")
    ap.add_argument("--noise-floor", action="store_true",
                    help="also score the 100 %% twin traced with an independent ray set (ratio '100_reseed'): the ray-noise floor")
    args = ap.parse_args()
    for k, v in {"DO_NOT_TRACK": "true", "HF_HUB_OFFLINE": "1", "TRANSFORMERS_OFFLINE": "1"}.items():
        os.environ.setdefault(k, v)
    from lucid_core.config import load_config

    dirs = [Path(x) for x in args.dirs.split(",") if x]
    cfg = load_config(None, [f"radio.drjit_cache_dir={dirs[0] / 'drjit_cache'}"])
    out = Path(args.out_csv) if args.out_csv else dirs[0]
    P, M, S = [], [], []
    for d in dirs:
        print(f"== {d}: planner {cfg.planner.method}/{cfg.planner.branching}, robots {args.robots}, rates "
              f"{args.rates} Mbit/s, seeds {args.seeds}, time limit {args.time_limit:g} s", flush=True)
        p, m, s = study(d, cfg, args)
        P += p
        M += m
        S += s
        _write(out / "decision_points.csv", P)
        _write(out / "decision_max_rate.csv", M)
        _write(out / "decision_summary.csv", S)
    print("\n| scene | ratio | verdicts agree | feasible (100 %) | plans valid on 100 % | max rate within 0.5 "
          "(all k, seeds) | median max-rate diff by robot count (Mbit/s) | SINR err mean / RMSE / p95 dB | "
          "nav nodes (kept of 100 %) |")
    print("|---|---|---|---|---|---|---|---|---|")
    for s in S:
        print(f"| {s['scene']} | {s['ratio'] if s['ratio'] == RESEED else format(s['ratio'], '.1f')} | {s['verdict_agree_pct']:.1f} % of {s['points']} | "
              f"{s['feasible_pct']:.0f} % ({s['feasible_100_pct']:.0f} %) | {s['plans_valid_on_100_pct']:.1f} % | "
              f"{s['max_rate_within_step_pct']:.0f} % (every k: {'yes' if s['max_rate_all_counts_within_step'] else 'no'}) | "
              f"{s['max_rate_diff_median_by_count']} | {s['sinr_err_mean_db']:+.2f} / {s['sinr_err_rmse_db']:.2f} / "
              f"{s['sinr_err_p95_abs_db']:.2f} | {s['nav_nodes']} ({s['nav_nodes_kept_pct']:.0f} %) |")
    print(f"CSV: {out / 'decision_summary.csv'}, decision_points.csv, decision_max_rate.csv")


if __name__ == "__main__":
    main()
