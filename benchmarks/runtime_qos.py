"""Runtime to decide a plan's feasibility and maximum achievable uplink rate per robot, per method
(the paper's Figs. "Mean compute runtime to determine the feasibility of TP" and "Maximum
achievable uplink QoS", Sec. VI).

    .venv/bin/python benchmarks/runtime_qos.py [--env highbay|movingai|both] [--robots 4,8,12,16,20]
        [--seeds 1-5] [--methods cbs,ecbs,wcbs,wecbs,default,fcn] [--time-limit 2]
        [--twin data/hb_twin] [--train-points 150] [--out docs/results] [--no-write] [--set k=v]

Methods: ``cbs`` / ``ecbs`` plan the routes radio-blind and then run the RRM validator on the plan
(the decision includes that check); ``wcbs`` / ``wecbs`` are the paper's wireless CBS / ECBS
(``branching = "paper"``); ``default`` is the configured planner (``planner.method`` +
``planner.branching``); ``fcn`` is FastConfigNet screening in front of ``default``: the model
scores the instance (featurize + one forward pass); below ``surrogate.threshold`` the instance is
declared infeasible without any solver or validator call, otherwise ``default`` plans it and the
deterministic validator decides. Every decision is capped at ``--time-limit`` seconds of planning;
a capped decision counts as infeasible, with its measured time, and is reported as the
``timeout_share`` column, never dropped.

For each instance (robot count x seed) and method, the maximum rate on a 0.5 Mbit/s grid in
[0.5, 30] with a verified plan, by bisection (as ``benchmarks/max_rate.py``); every bisection probe
is one timed feasibility decision. Per (method, robots): the mean over seeds of the per-seed mean
decision time with its 95 % t-interval over seeds, the median over all decisions, the time-out
share, and the max rate's mean / CI95 / median over seeds. The probes of two methods differ where
their verdicts differ (a method that says "infeasible" early probes lower rates).

Environments: ``highbay`` = the routes-matter twin of ``lucid demo`` (``scene.profile = highbay``,
``radio.max_depth = 8``, 7.5 MHz per AP; build it with the commands in docs/twin_highbay.md, the
default ``--twin`` is the folder ``data/hb_twin``), random distinct start/goal nodes per seed;
``movingai`` = warehouse-10-20-10-2-1 with the analytic channel ([planner] analytic_*), the
benchmark's scenario files (seeds 1-5 are ``-random-<seed>.scen``).

FastConfigNet: trained here on ``--train-points`` points drawn on the same environment at random
(``surrogate.samples.draw_points``, seed 10_000 + env: other start/goal sets than the timed
instances, checked), labelled by ``default`` with ``surrogate.samples.time_limit_s``; cached under
``data/runtime_qos/``. Writes ``docs/results/runtime_qos_<env>.csv`` (+ meta, two PNGs).
"""

from __future__ import annotations

import argparse
import io
import json
import shlex
import statistics
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))

import numpy as np  # noqa: E402

from lucid_core.config import load_config  # noqa: E402
from lucid_core.eval.compare import mean_ci95  # noqa: E402
from lucid_core.io_atomic import atomic_write_bytes, atomic_write_text  # noqa: E402
from lucid_core.lake import content_hash  # noqa: E402
from lucid_core.planning import RrmSlotValidator, plan  # noqa: E402
from lucid_core.planning.conflicts import ConflictModel, pad_paths  # noqa: E402

MOVINGAI = REPO.parent / "shared/benchmarks/movingai"
MAP = "warehouse-10-20-10-2-1"
GEOMETRIC = ("cbs", "ecbs")
ALL_METHODS = ("cbs", "ecbs", "wcbs", "wecbs", "default", "fcn")
TIMEOUTS = ("time_limit", "node_limit")
HIGHBAY_SETS = {"rrm.bandwidth_hz": "7.5e6", "scene.profile": '"highbay"', "radio.max_depth": "8"}  # = lucid demo

# The paper's values, read off the figure descriptions (Sec. VI, "Performance of FastConfigNet").
PAPER = {
    "source": "paper Sec. VI, Figs. 03_runtime_sec_mean_bar and 03_success_rate_mbps_mean_bar (descriptions)",
    "runtime_ms": {
        "4": {"all methods": "< 20"},
        "8": {"wecbs": "> 1000", "wcbs": "> 800", "cbs, ecbs, NN": "< 100"},
        "12-20": {"wecbs": "900-1000", "wcbs": "60-120", "cbs, ecbs, NN": "< 100, slowly rising"},
    },
    "max_rate": {
        "text": "4 robots: all methods near the maximum target rate; falls with the robot count for all; "
                "wireless CBS/ECBS and FastConfigNet above CBS/ECBS at every count",
        "figure_description_as_given": "y read as 'ms' in the description (an apparent copy of the runtime caption): "
                                       "~30 at 4 robots for all; at 16-20 robots NN, wecbs, ecbs 3-6, cbs and wcbs ~0",
    },
    "nn": "the paper's NN bar = FastConfigNet screening before deterministic RRM validation",
}


def log(msg: str) -> None:
    print(msg, file=sys.stderr, flush=True)


@dataclass
class Bench:
    """One environment with everything a decision needs (built once, outside any timing)."""

    name: str
    label: str
    cfg: object
    env: object  # lucid_core.problem.Environment
    senv: object  # SurrogateEnv (for the screen)
    G: np.ndarray
    cm: ConflictModel
    instances: object  # (k, seeds) -> [(seed, (starts, goals))]
    twin_ids: list = field(default_factory=list)
    screen_net: object = None
    fcn_meta: dict = field(default_factory=dict)


def seeds_of(spec: str) -> list[int]:
    if "-" in spec:
        lo, hi = spec.split("-")
        return list(range(int(lo), int(hi) + 1))
    return [int(x) for x in spec.split(",")]


def highbay_bench(sets: list[str], twin: str) -> Bench:
    from lucid_core.eval.environment import environment_from_lake
    from lucid_core.lake import Lake
    from lucid_core.problem import sample_starts_goals
    from lucid_core.surrogate.samples import env_from_lake

    given = {s.split("=", 1)[0].strip() for s in sets}
    cfg = load_config(None, sets + [f"{k}={v}" for k, v in HIGHBAY_SETS.items() if k not in given])
    env = environment_from_lake(cfg, twin)
    senv = env_from_lake(Lake.from_config(cfg), env.radio_map_id)
    d = cfg.nav.d_min_m

    def instances(k, seeds):
        return [(sc, sample_starts_goals(env.graph, k, seed=sc, d_min_m=d)) for sc in seeds]

    g = env.graph
    return Bench("highbay", f"high-bay twin {env.radio_map_id[:12]} ({cfg.rrm.bandwidth_hz / 1e6:g} MHz per AP)", cfg,
                 env, senv, env.channel.gains(g.positions), ConflictModel(g.positions, g.nodes_within(d) if d else None, d),
                 instances, twin_ids=[env.twin_id, env.radio_map_id])


def movingai_bench(sets: list[str]) -> Bench:
    from lucid_core.eval.environment import grid_environment
    from lucid_core.nav import load_movingai_map, load_movingai_scen, scenario_nodes
    from lucid_core.surrogate.features import SurrogateEnv
    from lucid_core.surrogate.synthetic import render_gain_db

    cfg = load_config(None, sets)
    path = MOVINGAI / f"{MAP}.map"
    env = grid_environment(cfg, path)
    g, cs, d = env.graph, cfg.nav.cell_size_m, cfg.nav.d_min_m
    free = load_movingai_map(path).free
    senv = SurrogateEnv(env.env_id, render_gain_db(env.channel, free.shape, cs), (0.0, 0.0), cs,
                        g.positions, g.indptr, g.indices, g.lengths)

    def instances(k, seeds):
        return [(sc, scenario_nodes(g, load_movingai_scen(MOVINGAI / f"{MAP}-random-{sc}.scen", k))) for sc in seeds]

    return Bench("movingai", f"MovingAI {MAP}, analytic channel ({cfg.rrm.bandwidth_hz / 1e6:g} MHz per BS)", cfg, env,
                 senv, env.channel.gains(g.positions), ConflictModel(g.positions, g.nodes_within(d) if d else None, d),
                 instances, twin_ids=[env.env_id])


# --------------------------------------------------------------------------- FastConfigNet
def train_screen(b: Bench, n_points: int, timed: set, cache_dir: Path) -> None:
    """Train (or load from ``cache_dir``) a FastConfigNet on points drawn on ``b``'s environment."""
    import torch

    from lucid_core.surrogate.features import featurize_many
    from lucid_core.surrogate.model import FastConfigNet
    from lucid_core.surrogate.samples import candidate_from_evaluation, draw_points, label_points
    from lucid_core.surrogate.train import hparams_from_config, train_surrogate

    cfg = b.cfg
    seed = 10_000 + (0 if b.name == "highbay" else 1)
    scfg = cfg.surrogate.samples.model_copy(update={"robots_min": 4, "robots_max": 20, "rate_min_mbps": 0.5,
                                                    "rate_max_mbps": 30.0})
    # every input of the labels and the model: the radio (bandwidth, power), the nav graph, the
    # planner, the labeller's budget and the architecture; a changed --set trains a new model
    key = f"{b.name}_" + content_hash(b.twin_ids, cfg.rrm, cfg.nav, cfg.planner, cfg.surrogate.model,
                                      cfg.surrogate.train, scfg, n_points, seed, length=20)
    pt, meta_p = cache_dir / f"fcn_{key}.pt", cache_dir / f"fcn_{key}.json"
    t0 = time.perf_counter()
    pts = draw_points(b.env.graph, scfg, n_points, seed=seed, d_min_m=cfg.nav.d_min_m)
    overlap = sum((p.starts, p.goals) in timed for p in pts)  # checked for a cached model too
    if overlap:
        raise RuntimeError(f"{overlap} training points equal timed instances")
    net = FastConfigNet(hparams_from_config(cfg.surrogate.model))
    if pt.is_file() and meta_p.is_file():
        net.load_state_dict(torch.load(pt, weights_only=True))
        b.screen_net, b.fcn_meta = net.eval(), json.loads(meta_p.read_text())
        log(f"[{b.name}] FastConfigNet loaded from {pt}")
        return
    log(f"[{b.name}] labelling {n_points} training points with {cfg.planner.method}/{cfg.planner.branching} "
        f"({cfg.surrogate.samples.time_limit_s:g} s limit) ...")
    lab = label_points(b.env, pts, cfg, planner=cfg.planner.method)
    cands = [candidate_from_evaluation(b.senv.env_id, op, ev, sample_id=f"{b.name}:train:{i}")
             for i, (op, ev) in enumerate(lab)]
    t_label = time.perf_counter() - t0
    usable = [c for c in cands if c.label is not None]
    samples = featurize_many({b.senv.env_id: b.senv}, usable)
    res = train_surrogate(samples, cfg.surrogate)
    meta = {"trained_on": f"{n_points} random points on the same environment (draw_points seed {seed}), "
                          f"not the timed instances", "labels": len(usable),
            "timeouts_excluded": len(cands) - len(usable),
            "failure_share": float(np.mean([c.label for c in usable])) if usable else None,
            "label_s": round(t_label, 1), "train_s": round(time.perf_counter() - t0 - t_label, 1),
            "labeller": f"{cfg.planner.method}/{cfg.planner.branching}, {cfg.surrogate.samples.time_limit_s:g} s",
            **{k: round(float(v), 4) for k, v in res.metrics.items() if k.startswith("test_") or k == "decision_threshold"}}
    cache_dir.mkdir(parents=True, exist_ok=True)
    buf = io.BytesIO()
    torch.save(res.model.state_dict(), buf)
    atomic_write_bytes(pt, buf.getvalue())
    atomic_write_text(meta_p, json.dumps(meta, indent=2))
    b.screen_net, b.fcn_meta = res.model.eval(), meta
    log(f"[{b.name}] FastConfigNet trained: {meta}")


def screen_feasible(b: Bench, starts, goals, rate_mbps: float) -> bool:
    """The screen's verdict: predicted feasibility >= ``surrogate.threshold``."""
    from lucid_core.surrogate.screening import Screener, candidate_factory

    r = b.cfg.rrm
    make = candidate_factory(b.senv.env_id, lambda n: (starts, goals), bandwidth_hz=r.bandwidth_hz,
                             rho_max=r.rho_max, noise_psd=r.noise_psd)
    return Screener(b.screen_net, b.senv, make)([(len(starts), rate_mbps)])[0] >= b.cfg.surrogate.threshold


# --------------------------------------------------------------------------- decisions
@dataclass
class Decision:
    feasible: bool
    seconds: float
    timeout: bool
    screened_out: bool = False


def method_spec(b: Bench, m: str) -> tuple[str, str]:
    if m in ("default", "fcn"):
        return b.cfg.planner.method, b.cfg.planner.branching
    return m, "paper"


def decide(b: Bench, starts, goals, rate_mbps: float, m: str, limit: float) -> Decision:
    """Is (starts, goals) plannable at ``rate_mbps`` for every robot? Timed from the method's
    first step to its verdict; a returned wireless plan is re-checked afterwards (untimed) by an
    independent validator and for Type-I conflicts."""
    g, cfg = b.env.graph, b.cfg
    meth, br = method_spec(b, m)
    v = RrmSlotValidator(g, b.env.channel, rate_mbps * 1e6, cfg.rrm, node_gains=b.G)
    t0 = time.perf_counter()
    if m == "fcn" and not screen_feasible(b, starts, goals, rate_mbps):
        return Decision(False, time.perf_counter() - t0, False, screened_out=True)
    wireless = meth.startswith("w")
    r = plan(g, starts, goals, meth, w=cfg.planner.w, validator=v if wireless else None, d_min_m=cfg.nav.d_min_m,
             time_limit_s=limit, branching=br, wireless_window=cfg.planner.wireless_window)
    ok = r.solved and (wireless or v.validate(r.paths) is None)
    dt = time.perf_counter() - t0
    if ok and wireless:
        P = pad_paths(r.paths)
        check = RrmSlotValidator(g, b.env.channel, rate_mbps * 1e6, cfg.rrm, node_gains=b.G, certificate=False)
        if check.validate(P.tolist()) is not None or b.cm.all_conflicts(P):
            log(f"  !! {m} returned an unverified plan at {rate_mbps} Mbit/s: counted infeasible")
            ok = False
    return Decision(bool(ok), dt, (not r.solved) and r.reason in TIMEOUTS)


def max_rate(b: Bench, starts, goals, m: str, limit: float) -> tuple[float, list[Decision]]:
    """Largest verified rate on the 0.5 Mbit/s grid in [0.5, 30] (0 = none) and every decision made."""
    lo, hi, ds = 0, 60, []
    while lo < hi:
        mid = (lo + hi + 1) // 2
        d = decide(b, starts, goals, 0.5 * mid, m, limit)
        ds.append(d)
        lo, hi = (mid, hi) if d.feasible else (lo, mid - 1)
    return 0.5 * lo, ds


def warm_up(b: Bench, methods: list[str], limit: float) -> None:
    """Compile the numba RRM kernels and touch every code path once, untimed."""
    from lucid_core.rrm import solve_slot

    gg = np.random.default_rng(0).uniform(1e-10, 1e-8, (4, 2))
    for meth in ("alternating", "paper"):
        solve_slot(gg, np.full(4, 1e6), bandwidth_hz=20e6, rho_max=1e-8, noise_psd=2e-20, method=meth)
    from lucid_core.problem import sample_starts_goals

    st, go = sample_starts_goals(b.env.graph, 4, seed=99, d_min_m=b.cfg.nav.d_min_m)
    for m in methods:
        decide(b, st, go, 5.0, m, limit)


def summarize(results: dict, methods: list[str], robots: list[int]) -> list[dict]:
    """One row per (method, robots) from {(m, k): [(seed, max_rate, [Decision])]}."""
    rows = []
    for m in methods:
        for k in robots:
            per = results.get((m, k), [])
            if not per:
                continue
            ds = [d for _, _, dd in per for d in dd]
            rt_mean, rt_ci = mean_ci95([1e3 * statistics.mean(d.seconds for d in dd) for _, _, dd in per])
            rates = [r for _, r, _ in per]
            r_mean, r_ci = mean_ci95(rates)
            rows.append({"method": m, "robots": k, "n_seeds": len(per), "decisions": len(ds),
                         "runtime_mean_ms": round(rt_mean, 3), "runtime_ci95_ms": round(rt_ci, 3),
                         "runtime_median_ms": round(1e3 * statistics.median(d.seconds for d in ds), 3),
                         "timeout_share": round(sum(d.timeout for d in ds) / len(ds), 4),
                         "screened_out_share": round(sum(d.screened_out for d in ds) / len(ds), 4),
                         "rate_mean_mbps": round(r_mean, 3), "rate_ci95_mbps": round(r_ci, 3),
                         "rate_median_mbps": statistics.median(rates),
                         "rates_mbps": " ".join(f"{r:g}" for r in rates)})
    return rows


def print_table(b: Bench, rows: list[dict], limit: float, seeds: list[int]) -> None:
    print(f"\n### Runtime to decide feasibility and max rate per robot on {b.label}; seeds {seeds}, "
          f"time limit {limit:g} s per decision\n")
    print("| method | robots | runtime mean ms | CI95 ms | median ms | decisions | time-outs | screened out "
          "| max rate mean Mbit/s | CI95 | median |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        print(f"| {r['method']} | {r['robots']} | {r['runtime_mean_ms']:.1f} | {r['runtime_ci95_ms']:.1f} | "
              f"{r['runtime_median_ms']:.1f} | {r['decisions']} | {r['timeout_share']:.0%} | "
              f"{r['screened_out_share']:.0%} | {r['rate_mean_mbps']:.2f} | {r['rate_ci95_mbps']:.2f} | "
              f"{r['rate_median_mbps']:g} |", flush=True)


def labels_of(b: Bench) -> dict[str, str]:
    return {"cbs": "CBS", "ecbs": "ECBS", "wcbs": "wireless CBS", "wecbs": "wireless ECBS",
            "default": f"default ({b.cfg.planner.method}, {b.cfg.planner.branching})",
            "fcn": "FastConfigNet screen + default"}


def figures(out: Path, name: str, rows: list[dict], labels: dict, env_label: str, n_seeds: int) -> tuple[Path, Path]:
    """The two PNGs of one result (rows as written or as read back from its CSV)."""
    from lucid_core.eval.figures import plot_method_sweep

    f1 = plot_method_sweep(out / f"{name}_runtime.png", rows, "runtime_mean_ms", ci="runtime_ci95_ms", labels=labels,
                           log_y=True, ylabel="mean runtime per feasibility decision (ms)",
                           title=f"{env_label}: runtime to decide feasibility (95 % CI over {n_seeds} seeds)")
    f2 = plot_method_sweep(out / f"{name}_rate.png", rows, "rate_mean_mbps", ci="rate_ci95_mbps", labels=labels,
                           ylabel="max achievable uplink rate per robot (Mbit/s)",
                           title=f"{env_label}: max verified rate (95 % CI over {n_seeds} seeds)")
    return f1, f2


def replot(out: Path, env: str) -> None:
    """Redraw the figures of a written result from its CSV and meta (no measuring)."""
    from lucid_core.eval.results import read_result

    name = f"runtime_qos_{env}"
    got = read_result(name, out)
    if got is None:
        raise SystemExit(f"no result {name} in {out}")
    rows, meta = got
    labels = json.loads(meta["notes"].rsplit("Methods: ", 1)[1].rstrip(".")) if "Methods: " in meta["notes"] else {}
    env_label = meta["title"].rsplit("per robot, ", 1)[-1]
    for p in figures(out, name, rows, labels, env_label, len(meta.get("seeds", []))):
        log(f"redrew {p}")


def run_env(b: Bench, a, methods: list[str], robots: list[int], seeds: list[int], command: str) -> None:
    from lucid_core.eval.results import write_result

    t_env = time.perf_counter()
    if "fcn" in methods:
        timed = {(tuple(st), tuple(go)) for k in robots for _, (st, go) in b.instances(k, seeds)}
        train_screen(b, a.train_points, timed, REPO / "data" / "runtime_qos")
    import os

    import torch

    # one sample per decision: extra intra-op threads only spin against the other processes of a
    # shared machine (2 threads: ~0.8 s per forward pass under load, 1 thread: ~15-40 ms)
    torch.set_num_threads(1)
    warm_up(b, methods, a.time_limit)
    load0 = os.getloadavg()[0]
    results = {}
    for k in robots:
        for sc, (st, go) in b.instances(k, seeds):
            for m in methods:
                t = time.perf_counter()
                r, ds = max_rate(b, list(st), list(go), m, a.time_limit)
                results.setdefault((m, k), []).append((sc, r, ds))
                log(f"[{b.name}] k={k} seed={sc} {m}: {r:g} Mbit/s, {len(ds)} decisions, "
                    f"{sum(d.timeout for d in ds)} time-outs, {time.perf_counter() - t:.1f} s")
    rows = summarize(results, methods, robots)
    print_table(b, rows, a.time_limit, seeds)
    wall = time.perf_counter() - t_env
    print(f"\n({b.name}: {wall:.0f} s wall including FastConfigNet training/loading)")
    if a.no_write:
        return
    out = Path(a.out)
    name = f"runtime_qos_{b.name}"
    labels = labels_of(b)
    f1, f2 = figures(out, name, rows, labels, b.label, len(seeds))
    notes = (f"Runtime: mean over seeds of the per-seed mean time of the bisection's feasibility decisions, "
             f"time limit {a.time_limit:g} s per decision (a time-out counts as infeasible with its time; see "
             f"timeout_share). Shared 2-core machine: timings are noisy, compare medians and ratios. "
             f"FastConfigNet: {b.fcn_meta.get('trained_on', 'not run')}. Methods: {json.dumps(labels)}.")
    write_result(name, rows, title=f"Runtime to decide feasibility and max uplink rate per robot, {b.label}",
                 command=command, out_dir=out, twin_ids=b.twin_ids, figures=[f1.name, f2.name], paper=PAPER,
                 notes=notes, extra={"time_limit_s": a.time_limit, "seeds": seeds, "robots": robots,
                                     "fastconfignet": b.fcn_meta, "wall_s": round(wall, 1),
                                     "load_avg_1min_start_end": [round(load0, 1), round(os.getloadavg()[0], 1)],
                                     "cpu_count": os.cpu_count(),
                                     "planner_default": {"method": b.cfg.planner.method,
                                                         "branching": b.cfg.planner.branching},
                                     "bandwidth_hz": b.cfg.rrm.bandwidth_hz})
    log(f"wrote {out / name}.csv, {f1}, {f2}")


def without_env(argv: list[str]) -> list[str]:
    """``argv`` without its ``--env X`` / ``--env=X``."""
    out, skip = [], False
    for x in argv:
        if skip:
            skip = False
        elif x == "--env":
            skip = True
        elif not x.startswith("--env="):
            out.append(x)
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--env", choices=["highbay", "movingai", "both"], default="both")
    ap.add_argument("--robots", default="4,8,12,16,20", help="comma-separated robot counts")
    ap.add_argument("--seeds", default="1-5", help="seeds / MovingAI scenario ids, e.g. 1-5 or 1,3 (default 1-5)")
    ap.add_argument("--methods", default=",".join(ALL_METHODS), help=f"comma-separated, of {', '.join(ALL_METHODS)}")
    ap.add_argument("--time-limit", type=float, default=2.0, help="planning seconds per feasibility decision")
    ap.add_argument("--twin", default="data/hb_twin", help="high-bay twin: folder, name or radio-map id in the lake")
    ap.add_argument("--train-points", type=int, default=150, help="FastConfigNet training points per environment")
    ap.add_argument("--out", default=str(REPO / "docs" / "results"), help="folder of the result files")
    ap.add_argument("--no-write", action="store_true", help="print only")
    ap.add_argument("--replot", action="store_true", help="only redraw the figures from the written CSV/meta")
    ap.add_argument("--set", dest="sets", action="append", default=[], help="config override key=value")
    a = ap.parse_args()
    methods = [m.strip() for m in a.methods.split(",") if m.strip()]
    bad = [m for m in methods if m not in ALL_METHODS]
    if bad:
        ap.error(f"unknown methods {bad}; choose from {', '.join(ALL_METHODS)}")
    try:
        robots = [int(x) for x in a.robots.split(",")]
        seeds = seeds_of(a.seeds)
    except ValueError:
        ap.error("--robots and --seeds take integers (e.g. 4,8 and 1-5)")
    if not a.time_limit > 0:
        ap.error("--time-limit must be > 0 s")
    envs = ["highbay", "movingai"] if a.env == "both" else [a.env]
    if "movingai" in envs and max(seeds) > 5:
        ap.error("MovingAI has scenario files 1-5 only")
    if a.replot:
        for e in envs:
            replot(Path(a.out), e)
        return
    for e in envs:
        argv = without_env(sys.argv[1:]) + ["--env", e]  # each result's command refreshes that result alone
        command = "python benchmarks/runtime_qos.py " + " ".join(shlex.quote(x) for x in argv)
        b = highbay_bench(list(a.sets), a.twin) if e == "highbay" else movingai_bench(list(a.sets))
        run_env(b, a, methods, robots, seeds, command)


if __name__ == "__main__":
    main()
