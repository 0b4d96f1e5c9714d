"""FastConfigNet benchmark: metrics table, inference time, screening table, few-shot table + figure.

    .venv/bin/python benchmarks/surrogate.py [--twins sionna|analytic] [--per-twin N] [--searches 40]
                                             [--fewshot-test 400] [--workers 2] [--label-only]
    .venv/bin/python benchmarks/surrogate.py --loto [--loto-jobs 3] [--max-epochs N] [--no-fewshot]

``--loto``: leave-one-twin-out (train on 7 twins, test on the 8th, for each twin) beside the random
split on the same samples, then the few-shot figure with the zero-shot bar of a layout never seen
(``--loto-unseen``, default A); writes ``docs/results/surrogate_loto.*`` and
``surrogate_fewshot.{csv,meta.json,png}`` (``lucid_core.eval.results.write_result``) instead of the
screening and inference tables. Trained models are cached under ``--cache`` like the labels.

Data (``--twins sionna``, the default): eight generated warehouses (``generate_warehouse``, 'small'
size, several seeds and layout overrides), each converted by the real SimBridge path
(``convert_stage``: tags, decimation, Mitsuba XML + PLY; what ``lucid scene convert`` does) and
twin-built (height map, nav graph from the twin, Sionna RT radio maps per BS; what ``lucid twin
build`` does) with 2-4 BSs at twin-specific positions (``lucid_core.surrogate.sionna_twins``). The
few-shot scenes are three ``lucid scene edit`` edits (``remove_boxes``, ``move_rack_row``) of twin
A, each re-converted and re-traced. ``--twins analytic``: the eight analytic grid twins of
``lucid_core.surrogate.synthetic`` (log-distance + rack-loss channels) and rectangle edits of B.

Candidate points are drawn as ``generate_samples`` draws them (4-20 robots, 3-15 Mbit/s), each
labelled by the real solver (wireless ECBS + the per-slot RRM validator,
``lucid_core.problem.evaluate``) with a short planner time limit; a planner time-out is recorded
as ``"timeout"`` and is no training label (it says nothing about the radio verdict). Labelling runs
in ``--workers`` spawned processes (deltalake / torch / Dr.Jit state must not be forked). Twins
(scene folders, converted twins, height maps, radio maps) and labelled data are cached under
``--cache`` so a rerun neither re-traces nor re-labels. Prints medians / ratios from one run;
writes ``benchmarks/out/surrogate_fewshot.png``.
"""

from __future__ import annotations

import argparse
import collections
import copy
import os
import pickle
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

TWINS = {  # analytic source: env_id -> grid_twin kwargs (sizes, BS counts, rack spacing, channels)
    "A": dict(shape=(18, 26), n_bs=2, rack_every=5, loss_db=4.0, exponent=2.8),
    "B": dict(shape=(20, 30), n_bs=4, rack_every=5, loss_db=5.0, exponent=3.0),
    "C": dict(shape=(16, 32), n_bs=3, rack_every=4, loss_db=5.0, exponent=2.9),
    "D": dict(shape=(22, 22), n_bs=4, rack_every=5, loss_db=6.0, exponent=3.0),
    "E": dict(shape=(16, 20), n_bs=2, rack_every=4, loss_db=5.0, exponent=3.0),
    "F": dict(shape=(18, 24), n_bs=3, rack_every=6, loss_db=6.0, exponent=3.1),
    "G": dict(shape=(14, 28), n_bs=4, rack_every=4, loss_db=4.0, exponent=3.2),
    "H": dict(shape=(20, 20), n_bs=2, rack_every=5, loss_db=7.0, exponent=2.7),
}
EDITS = {  # analytic scene edits on twin B: (row0, col0, rows, cols) of a blocked rectangle, small -> large
    "I": (6, 10, 3, 4),
    "II": (4, 8, 8, 10),
    "III": (4, 4, 10, 14),
}


def _sionna_specs():
    """Sionna source: eight generated 'small' warehouses (40 x 25 m unless overridden) with 2-4 BSs,
    and three edits of A (small -> large). BS (x, y) are fractions of the footprint."""
    from lucid_core.surrogate.sionna_twins import TwinSpec as T

    q4 = ((0.25, 0.25), (0.75, 0.25), (0.25, 0.75), (0.75, 0.75))
    base = {
        "A": T("A", seed=0, bs_frac=((0.3, 0.3), (0.7, 0.7), (0.5, 0.15))),
        "B": T("B", seed=1, layout={"rows": 2, "aisle": 4.0, "bays": 8}, bs_frac=((0.25, 0.5), (0.75, 0.5))),
        "C": T("C", seed=2, layout={"rows": 4}, bs_frac=q4),
        "D": T("D", seed=3, layout={"width": 34.0, "depth": 22.0, "bays": 6}, bs_frac=((0.2, 0.2), (0.5, 0.8), (0.8, 0.2))),
        "E": T("E", seed=4, layout={"fill": 0.7}, bs_frac=((0.2, 0.5), (0.4, 0.5), (0.6, 0.5), (0.8, 0.5))),
        "F": T("F", seed=5, layout={"aisle": 3.5, "bays": 8}, bs_frac=((0.2, 0.8), (0.8, 0.2))),
        "G": T("G", seed=6, layout={"rows": 4, "fill": 0.1}, bs_frac=((0.15, 0.5), (0.6, 0.25), (0.6, 0.75))),
        "H": T("H", seed=7, layout={"width": 46.0, "bays": 11}, bs_frac=((0.15, 0.3), (0.4, 0.7), (0.65, 0.3), (0.9, 0.7))),
    }
    a = base["A"]
    edits = {  # `lucid scene edit` on A; the region / rows in metres of A's layout (racks x 12.7-37.2 m)
        "I": ("remove boxes x 12.7-25 m of rack row 1", (("remove_boxes", (12.7, 2.9, 25.0, 5.5)),)),
        "II": ("move rack row 2 5 m west", (("move_rack", 2, -5.0, 0.0),)),
        "III": ("move rows 2 (-5 m x) and 3 (+3 m y), remove every box",
                (("move_rack", 2, -5.0, 0.0), ("move_rack", 3, 0.0, 3.0), ("remove_boxes", (0.0, 0.0, 40.0, 25.0)))),
    }
    edited = {k: (what, T(f"A-{k}", a.size, a.seed, a.layout, a.bs_frac, ops)) for k, (what, ops) in edits.items()}
    return base, edited


# Sionna-twin settings. retain 0.3 (voxel ~0.45 m, every material group): chosen when the default
# 0.1 still collapsed the small warehouse to its racks; since scene.max_voxel_m (0.5 m) 0.1 stops
# at ratio ~0.23 there, close to this. Kept at 0.3 so the cached twins and labels stay valid.
# 1e6 rays per BS (~6 s a twin on CPU).
# A 7.5 MHz uplink slice per AP (what `lucid demo` uses): at 20 MHz a small warehouse with 2-4
# ceiling APs serves almost every 4-20 robot / 3-15 Mbit/s point (1 failure in 60 drawn on twin A),
# which leaves nothing to learn; at 7.5 MHz 30-45% of the points fail on the radio.
SIONNA_SETS = ["scene.retain=0.3", "radio.samples_per_tx=1000000", "rrm.bandwidth_hz=7.5e6"]
PLANNER = "wecbs"  # labelling planner: wireless ECBS (w = planner.w); see _cfg
TIME_LIMIT_S = 0.3


def _cfg(source="sionna", extra=()):
    from lucid_core.config import load_config

    # Wireless ECBS (bounded-suboptimal wireless CBS, same per-slot RRM validator) labels the
    # points: the label is "does a collision-free plan exist whose every slot the RRM serves",
    # which does not depend on the plan's cost optimality; ECBS answers it ~10x faster than CBS
    # and times out on 5% instead of 45% of the 4-20 robot points at 0.3 s.
    return load_config(None, [
        "surrogate.samples.robots_min=4", "surrogate.samples.robots_max=20", "surrogate.samples.rate_min_mbps=3.0",
        "surrogate.samples.rate_max_mbps=15.0", f"surrogate.samples.time_limit_s={TIME_LIMIT_S}",
        f'surrogate.samples.planner="{PLANNER}"', "surrogate.train.max_epochs=80",
        "surrogate.train.batch_size=64", "surrogate.train.learning_rate=3e-3",
        "surrogate.train.patience=8", "surrogate.train.torch_threads=2",
        *(SIONNA_SETS if source == "sionna" else []), *extra])


def make_env(recipe, cfg):
    """(Environment, SurrogateEnv) of a recipe: ("analytic", env_id, grid_twin kwargs, edit rect)
    or ("sionna", env_id, twin folder, radio-map file) (files only: no Sionna import)."""
    if recipe[0] == "analytic":
        from lucid_core.surrogate.synthetic import grid_twin

        _, env_id, kw, edit = recipe
        return grid_twin(env_id, edit=edit, **kw)
    from lucid_core.surrogate.sionna_twins import load_env

    _, env_id, twin_dir, rm_file = recipe
    return load_env(env_id, twin_dir, rm_file, cfg)


def _label_chunk(args):
    """Worker (spawned process): label one chunk of points on the twin of ``recipe``."""
    source, recipe, pts, seed, offset = args
    import torch

    torch.set_num_threads(1)
    from lucid_core.surrogate.samples import candidate_from_evaluation, label_points

    cfg = _cfg(source)
    env, _ = make_env(recipe, cfg)
    env_id = recipe[1]
    t0 = time.process_time()
    out = []
    for k, (p, (op, ev)) in enumerate(zip(pts, label_points(env, pts, cfg))):
        c = candidate_from_evaluation(env_id, op, ev, sample_id=f"{env_id}:{seed}:{offset + k}")
        out.append((c, ev.runtime_s))
    return out, time.process_time() - t0


def label(source, recipe, cfg, n, seed, *, workers=2, chunk=25):
    """Draw ``n`` points on the twin and label them in ``workers`` spawned processes.

    Returns (candidates, per-sample solver seconds [n], CPU seconds in total)."""
    import multiprocessing as mp

    from lucid_core.surrogate.samples import draw_points

    env, _ = make_env(recipe, cfg)
    pts = draw_points(env.graph, cfg.surrogate.samples, n, seed=seed, d_min_m=cfg.nav.d_min_m)
    jobs = [(source, recipe, pts[k : k + chunk], seed, k) for k in range(0, n, chunk)]
    if workers <= 1:
        res = [_label_chunk(j) for j in jobs]
    else:
        with mp.get_context("spawn").Pool(workers) as pool:
            res = pool.map(_label_chunk, jobs)
    cands = [c for r, _ in res for c, _ in r]
    secs = np.array([s for r, _ in res for _, s in r])
    return cands, secs, float(sum(cpu for _, cpu in res))


def cached(path: Path, fn):
    if path.exists():
        with open(path, "rb") as f:
            return pickle.load(f)
    v = fn()
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(path.name + ".tmp")
    with open(tmp, "wb") as f:  # then rename: a killed run never leaves a truncated cache file
        pickle.dump(v, f)
    os.replace(tmp, path)
    return v


def table(title, header, rows):
    print(f"\n{title}")
    w = [max(len(str(h)), *(len(str(r[i])) for r in rows)) for i, h in enumerate(header)]
    print("| " + " | ".join(str(h).ljust(w[i]) for i, h in enumerate(header)) + " |")
    print("|" + "|".join("-" * (x + 2) for x in w) + "|")
    for r in rows:
        print("| " + " | ".join(str(c).ljust(w[i]) for i, c in enumerate(r)) + " |")
    sys.stdout.flush()


def label_stats(cands):
    c = collections.Counter("timeout" if x.label is None else ("failure" if x.label > 0.5 else "feasible") for x in cands)
    return c


class Source:
    """The benchmark's twins: base recipes (training / test / screening) and edit recipes
    (few-shot), with a cache tag per recipe (file names of the labelled data)."""

    def __init__(self, name: str, cfg, cache: Path):
        self.name, self.cfg, self.cache = name, cfg, cache
        self.base: dict[str, tuple] = {}
        self.tags: dict[str, str] = {}
        self.grid: dict[str, str] = {}
        self.edits: dict[str, tuple[str, tuple]] = {}  # name -> (description, recipe)
        self.build_rows: list[list] = []
        if name == "analytic":
            for k, kw in TWINS.items():
                self.base[k] = ("analytic", k, kw, None)
                self.tags[k] = f"twin_{k}"
                self.grid[k] = "x".join(map(str, kw["shape"]))
            for e, rect in EDITS.items():
                self.edits[e] = (f"{rect[2]}x{rect[3]} cells blocked", ("analytic", f"B-{e}", TWINS["B"], rect))
                self.tags[f"B-{e}"] = f"edit_{e}_{'-'.join(map(str, rect))}"
        elif name == "sionna":
            self._build_sionna()
        else:
            raise SystemExit(f"--twins must be sionna or analytic, got {name!r}")

    def _build_sionna(self):
        from lucid_core.surrogate.sionna_twins import build_twin

        base, edited = _sionna_specs()
        root = self.cache / "sionna"
        specs = [(k, sp, None) for k, sp in base.items()] + [(sp.name, sp, what) for _, (what, sp) in edited.items()]
        for k, sp, what in specs:
            t0 = time.perf_counter()
            bt = build_twin(sp, self.cfg, scenes_root=root / "scenes", twins_root=root / "twins",
                            cache_dir=root / "radio_maps")
            wall = time.perf_counter() - t0
            first = bt.timings_first
            rec = ("sionna", k, str(bt.twin_dir), str(bt.radio_map_file))
            self.tags[k] = f"sionna_{k}_{bt.info['radio_map_key'][:12]}_bw{self.cfg.rrm.bandwidth_hz / 1e6:g}"
            ny, nx = bt.info["map_shape"][1:]
            self.grid[k] = f"{ny}x{nx}"
            if what is None:
                self.base[k] = rec
            else:
                self.edits[k.split("-", 1)[1]] = (what, rec)
            self.build_rows.append([
                k, sp.seed, json_short(sp.layout) if what is None else f"A + {what}", sp.n_bs, f"{ny}x{nx}",
                bt.info["nav_nodes"], f"{first.get('convert_s', 0):.1f}", f"{first.get('height_map_s', 0):.1f}",
                f"{bt.info['trace_s']:.1f}", f"{wall:.1f}"])

    def cands(self, key, n, seed, workers, suffix=""):
        rec = self.base.get(key) or next(r for _, r in self.edits.values() if r[1] == key)
        path = self.cache / f"{self.tags[key]}{suffix}_{n}_{PLANNER}_{TIME_LIMIT_S}.pkl"
        return cached(path, lambda: label(self.name, rec, self.cfg, n, seed=seed, workers=workers))


def json_short(d):
    return ", ".join(f"{k}={v}" for k, v in (d or {}).items()) or "default"


def load_data(args, src: Source):
    """Cached labelled candidates of every base twin, with a labelling-cost table."""
    cands, rows = [], []
    for k, rec in src.base.items():
        c, secs, cpu = src.cands(k, args.per_twin, 11, args.workers)
        st = label_stats(c)
        env, senv = make_env(rec, src.cfg)
        rows.append([k, src.grid[k], senv.n_bs, senv.n_nodes, len(c), st["feasible"], st["failure"],
                     st["timeout"], f"{np.median(secs) * 1e3:.0f}", f"{cpu / 60:.1f}"])
        cands += c
    return cands, rows


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--twins", choices=("sionna", "analytic"), default="sionna",
                    help="sionna: generated warehouses through convert + Sionna RT; analytic: grid twins")
    ap.add_argument("--per-twin", type=int, default=None, help="points per base twin (sionna 1000, analytic 750)")
    ap.add_argument("--test-frac", type=float, default=0.4)
    ap.add_argument("--searches", type=int, default=40)
    ap.add_argument("--fewshot-test", type=int, default=400)
    ap.add_argument("--fewshot-sizes", default="0,50,200,500")
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--label-only", action="store_true", help="build twins, label (and cache) every data set, then stop")
    ap.add_argument("--loto", action="store_true",
                    help="leave-one-twin-out table + random split on the same data + few-shot figure with a held-out "
                         "layout; writes docs/results/surrogate_loto.* and surrogate_fewshot.* (no screening table)")
    ap.add_argument("--loto-unseen", default="A",
                    help="--loto: the held-out twin whose fold model gives the few-shot figure's unseen-layout bars")
    ap.add_argument("--max-epochs", type=int, default=None,
                    help="training epochs cap (default: the recipe's surrogate.train.max_epochs = 80)")
    ap.add_argument("--loto-jobs", type=int, default=1,
                    help="--loto: train the random split and the folds in this many spawned processes (1 torch "
                         "thread each; 1 = in this process, torch threads 2)")
    ap.add_argument("--no-fewshot", action="store_true", help="--loto: stop after the leave-one-twin-out table")
    ap.add_argument("--results-dir", default=None, help="--loto: where write_result puts its files (default docs/results)")
    ap.add_argument("--cache", default=str(ROOT / "data" / "bench_surrogate"))
    args = ap.parse_args()
    if args.per_twin is None:
        args.per_twin = 1000 if args.twins == "sionna" else 750

    import torch

    from lucid_core.surrogate.features import featurize_many
    from lucid_core.surrogate.train import train_surrogate

    torch.set_num_threads(2)
    cfg = _cfg(args.twins, _extra_sets(args))
    t0 = time.perf_counter()
    src = Source(args.twins, cfg, Path(args.cache))
    if src.build_rows:
        table(f"Sionna twin builds ({cfg.radio.samples_per_tx:,} rays per BS, max depth {cfg.radio.max_depth}, "
              f"retain {cfg.scene.retain}; first-build seconds, 'this run' = wall now incl. cache hits)",
              ["twin", "seed", "layout / edit", "BSs", "radio map", "nav nodes", "convert s", "height map s",
               "Sionna trace s", "this run s"], src.build_rows)
    cands, cost_rows = load_data(args, src)
    if args.label_only:
        for name in src.edits:
            fewshot_data(args, src, name)
        if args.loto:
            unseen_data(args, src)
        print(f"built + labelled in {time.perf_counter() - t0:.0f} s wall")
        return
    table(f"Labelling ({PLANNER}, planner limit {TIME_LIMIT_S} s, B = {cfg.rrm.bandwidth_hz / 1e6:g} MHz per BS; "
          "time-outs excluded from training)",
          ["twin", "radio map", "BSs", "nav nodes", "points", "feasible", "failure", "timeout", "solver ms median",
           "CPU min"], cost_rows)

    if args.loto:
        loto_main(args, src, cands)
        return

    # ---------------------------------------------------------------- metrics table
    twins = {k: make_env(rec, cfg) for k, rec in src.base.items()}
    envs = {k: s for k, (_, s) in twins.items()}
    labelled = [c for c in cands if c.label is not None]
    samples = featurize_many(envs, labelled)
    t0 = time.perf_counter()
    res = train_surrogate(samples, cfg.surrogate)
    train_s = time.perf_counter() - t0
    m = res.metrics
    modes = collections.Counter(c.failure_mode for c in labelled if c.label > 0.5)
    table(
        f"FastConfigNet on {len(src.base)} {args.twins} twins ({len(samples)} solver-labelled samples, "
        f"training {train_s:.0f} s, {res.epochs + 1} epochs)",
        ["split", "n", "failure share", "accuracy", "F1 (failure)", "AUROC", "loss"],
        [[s, int(m[f"{s}_n"]), f"{m[f'{s}_pos_frac']:.3f}", f"{m[f'{s}_accuracy']:.4f}", f"{m[f'{s}_f1']:.4f}",
          f"{m[f'{s}_auroc']:.4f}", f"{m[f'{s}_loss']:.4f}"] for s in ("train", "val", "test")]
        + [["paper (orig. scene)", "-", "-", "0.9905", "0.9822", "-", "0.0415"]],
    )
    test_ids = set(res.split_ids["test"])
    per_twin = collections.Counter(c.env_id for c in labelled if c.sample_id in test_ids)
    print("test samples per twin:", dict(per_twin))
    print("failure modes of the failure class:", dict(modes))
    print(f"decision threshold on P(fail), chosen on the val split and stored in the model: "
          f"{m['decision_threshold']:.3f}")
    model = res.model

    # ---------------------------------------------------------------- inference time
    inference_table(model, envs, [c for c in labelled if c.sample_id in test_ids])

    # ---------------------------------------------------------------- screening table
    screening(cfg, twins, model, args.searches)

    # ---------------------------------------------------------------- few-shot table + figure
    fewshot(src, model, args)


def inference_table(model, envs, test_cands, batch=64, reps=7):
    """Features + network per candidate, batched as the search's screen asks (one twin per batch)."""
    import torch

    from lucid_core.surrogate.features import featurize

    torch.set_num_threads(1)
    by_env = collections.defaultdict(list)
    for c in test_cands:
        by_env[c.env_id].append(c)
    ft, nt = [], []
    for _ in range(reps):
        for e, cs in by_env.items():
            cs = cs[:batch]
            t = time.perf_counter()
            ss = [featurize(envs[e], c) for c in cs]
            ft.append((time.perf_counter() - t) / len(cs))
            t = time.perf_counter()
            model.predict_failure(ss)
            nt.append((time.perf_counter() - t) / len(cs))
    f, n = np.median(ft) * 1e3, np.median(nt) * 1e3
    table(f"Inference per candidate (batches of {batch} on one twin, torch threads=1, median of {len(ft)})",
          ["stage", "ms / candidate"],
          [["features", f"{f:.2f}"], ["network", f"{n:.2f}"], ["total", f"{f + n:.2f}"], ["target", "<= 5"]])
    torch.set_num_threads(2)


def screening(cfg, twins, model, n_searches):
    from lucid_core.problem import OperatingPoint, evaluate, sample_starts_goals
    from lucid_core.problem.search import SearchState, search
    from lucid_core.surrogate.screening import candidate_factory, make_screen

    rows, agg = [], {"plain": 0, "screened": 0, "same": 0, "n": 0}
    pc = cfg.planner.model_copy(update={"time_limit_s": cfg.surrogate.samples.time_limit_s})
    keys = list(twins)
    for k in range(n_searches):
        tid = keys[k % len(keys)]
        env, senv = twins[tid]
        robots = int(4 + (k * 5) % 17)
        sg: dict = {}

        def starts_goals(n, env=env, sg=sg, k=k):
            if n not in sg:
                sg[n] = sample_starts_goals(env.graph, n, seed=500 + k, d_min_m=cfg.nav.d_min_m)
            return sg[n]

        memo: dict = {}

        def ev_point(n, r, env=env, memo=memo, starts_goals=starts_goals):
            if (n, r) not in memo:  # the solver is deterministic: both searches see the same verdicts
                s, g = starts_goals(n)
                memo[(n, r)] = evaluate(env, OperatingPoint.from_config(cfg, s, g, rate_mbps=r), PLANNER,
                                        planner_cfg=pc, rrm_cfg=cfg.rrm)
            return memo[(n, r)]

        st = SearchState("max_rate_fixed_count", robots=robots, rate_min_mbps=3.0, rate_max_mbps=15.0,
                         rate_grid_mbps=0.5)
        plain = search(st, ev_point)
        make = candidate_factory(tid, starts_goals, bandwidth_hz=cfg.rrm.bandwidth_hz, rho_max=cfg.rrm.rho_max,
                                 noise_psd=cfg.rrm.noise_psd)
        screen, _ = make_screen(cfg, senv, make, model=model)
        scr = search(st, ev_point, screen, screen_threshold=cfg.surrogate.threshold)
        same = (plain.feasible, plain.rate_mbps) == (scr.feasible, scr.rate_mbps)
        agg["plain"] += plain.n_evaluations
        agg["screened"] += scr.n_evaluations
        agg["same"] += int(same)
        agg["n"] += 1
        rows.append([tid, robots, plain.rate_mbps, scr.rate_mbps, plain.n_evaluations, scr.n_evaluations, "yes" if same else "NO"])
    table("Screening in the max-rate search (fixed count; rates 3-15 Mbps on a 0.5 Mbps grid)",
          ["twin", "robots", "rate (plain)", "rate (screened)", "solver calls plain", "solver calls screened", "same point"], rows)
    cut = 1 - agg["screened"] / max(agg["plain"], 1)
    print(f"total solver calls: plain {agg['plain']}, screened {agg['screened']} -> cut {cut:.1%} "
          f"(target >= 50%); same final point in {agg['same']}/{agg['n']} searches ({agg['same'] / agg['n']:.0%}, target >= 95%)")


def fewshot_data(args, src: Source, name):
    """Labelled candidates of edited twin <name> (time-outs dropped): test first, then the pool."""
    sizes = [int(x) for x in args.fewshot_sizes.split(",")]
    n = args.fewshot_test + max(sizes) + 60  # + slack for the ~5% time-outs
    key = src.edits[name][1][1]
    cands, _, _ = src.cands(key, n, 23, args.workers)
    return [c for c in cands if c.label is not None]


def changed_cells(src: Source, base_rec, rec, base_senv, senv, threshold_db=3.0):
    """(best-server, any-BS) fraction of radio-map cells whose path gain moved by > threshold_db dB."""
    if src.name == "sionna":
        from lucid_core.surrogate.sionna_twins import changed_cell_fraction

        f = changed_cell_fraction(base_rec[3], rec[3], floor_db=src.cfg.radio.gain_floor_db, threshold_db=threshold_db)
        return f["best_server"], f["any_bs"]
    a, b = base_senv.gain_db, senv.gain_db
    if a.shape != b.shape:
        return float("nan"), float("nan")
    return float((np.abs(a.max(0) - b.max(0)) > threshold_db).mean()), float((np.abs(a - b) > threshold_db).any(0).mean())


def adapt_curve(model, test, pool, sizes, cfg):
    """Test metrics of ``model`` at each fine-tuning size: 0 = the model as it is (zero-shot), k > 0 =
    fine-tuned on the first k samples of ``pool`` (a fifth, at least 10, as val; 20 epochs, LR x 0.3;
    the starting weights stay an early-stopping candidate). {size: evaluate_model metrics}."""
    from lucid_core.surrogate.train import evaluate_model, fit

    out = {}
    for k in sizes:
        if k == 0:
            net = model
        else:
            part = pool[:k]
            n_val = min(max(10, k // 5), len(part) // 2)  # the cap only matters below 20 samples
            net, _, _ = fit(copy.deepcopy(model), part[n_val:], part[:n_val], cfg.surrogate.train, max_epochs=20,
                            learning_rate=cfg.surrogate.train.learning_rate * 0.3)
        out[k] = evaluate_model(net, test, cfg.surrogate.threshold)
    return out


def fewshot_results(src: Source, model, args):
    """Few-shot curves of ``model`` (trained on the base twins) on each edited twin: (results
    {edit name: {size: metrics}}, info {edit name: (description, changed cells, nav nodes)},
    featurized (test, pool) per edit)."""
    from lucid_core.surrogate.features import featurize_many

    cfg = src.cfg
    sizes = [int(x) for x in args.fewshot_sizes.split(",")]
    base_key = "A" if src.name == "sionna" else "B"
    _, base_senv = make_env(src.base[base_key], cfg)
    results, info, data = {}, {}, {}
    for name, (what, rec) in src.edits.items():
        env, senv = make_env(rec, cfg)
        info[name] = (what, changed_cells(src, src.base[base_key], rec, base_senv, senv), senv.n_nodes)
        ss = featurize_many({senv.env_id: senv}, fewshot_data(args, src, name))
        data[name] = (ss[: args.fewshot_test], ss[args.fewshot_test :])
        results[name] = adapt_curve(model, *data[name], sizes, cfg)
    return results, info, data


def fewshot_rows(results, info, sizes):
    rows = []
    for name, r in results.items():
        what, frac, nodes = info[name]
        for k in sizes:
            rows.append([f"Radio map {name}: {what}", f"{frac[0]:.3f} / {frac[1]:.3f}", nodes, f"{r[0]['pos_frac']:.2f}", k,
                         f"{r[k]['accuracy']:.4f}", f"{r[k]['f1']:.4f}", f"{r[k]['loss']:.4f}"])
    return rows


FEWSHOT_HEADER = ["edited scene", "cells > 3 dB: best BS / any BS", "nav nodes", "failure share", "fine-tune samples",
                  "accuracy", "F1", "test loss"]


def fewshot(src: Source, model, args):
    from lucid_core.eval.figures import plot_fewshot

    sizes = [int(x) for x in args.fewshot_sizes.split(",")]
    base_key = "A" if src.name == "sionna" else "B"
    results, info, _ = fewshot_results(src, model, args)
    table(f"Few-shot adaptation after scene edits of twin {base_key} (test {args.fewshot_test} samples per edited twin)",
          FEWSHOT_HEADER, fewshot_rows(results, info, sizes))
    out = ROOT / "benchmarks" / "out" / "surrogate_fewshot.png"
    plot_fewshot(out, {f"Radio map {k}": r for k, r in results.items()}, reference={"paper, original model": PAPER},
                 title=f"FastConfigNet few-shot adaptation to edited scenes ({src.name} twins)")
    print(f"figure: {out}")


PAPER = {"accuracy": 0.9905, "f1": 0.9822, "loss": 0.0415}  # paper Sec. V, FastConfigNet on its original scene


def unseen_data(args, src: Source):
    """Extra labelled points (seed 23, time-outs dropped) of the ``--loto-unseen`` twin for its
    few-shot curve: never in any training set of that twin's fold (its base points use seed 11)."""
    sizes = [int(x) for x in args.fewshot_sizes.split(",")]
    n = args.fewshot_test + max(sizes) + 60
    cands, _, _ = src.cands(args.loto_unseen, n, 23, args.workers, suffix="_fewshot")
    return [c for c in cands if c.label is not None]


def _mrow(name, m, **extra):
    return {"split": name, **extra, "n": int(m["n"]), "failure_share": round(m["pos_frac"], 4),
            "accuracy": round(m["accuracy"], 4), "f1": round(m["f1"], 4), "auroc": round(m["auroc"], 4),
            "loss": round(m["loss"], 4)}


def _split_cfg(cfg, n_twins, vf):
    """The random split sized like a fold: test 1/n_twins of the samples, val ``vf`` of the rest, so
    both rows train on about as many samples and differ in where the test rows come from."""
    tr = cfg.surrogate.train.model_copy(update={"test_frac": 1.0 / n_twins, "val_frac": vf * (1 - 1.0 / n_twins)})
    return cfg.surrogate.model_copy(update={"train": tr})


def _train_job(job, samples, src_cfg, vf, twins):
    """Train the random split (job "random") or the fold holding out twin ``job``: a dict with the
    model's state_dict, test metrics, sizes, epochs, wall seconds, test P(fail) and labels."""
    from lucid_core.surrogate.loto import run_loto
    from lucid_core.surrogate.train import train_surrogate

    if job == "random":
        t0 = time.perf_counter()
        r = train_surrogate(samples, _split_cfg(src_cfg, len(twins), vf))
        secs = time.perf_counter() - t0
        test = {k[5:]: v for k, v in r.metrics.items() if k.startswith("test_")}
        return {"job": job, "state": r.model.state_dict(), "test": test, "n_train": int(r.metrics["train_n"]),
                "n_val": int(r.metrics["val_n"]), "epochs": r.epochs, "train_s": secs}
    by_twin = {k: [s for s in samples if s.env_id == k] for k in twins}
    f = run_loto(by_twin, src_cfg.surrogate, val_frac=vf, only=[job])[0]
    return {"job": job, "state": f.model.state_dict(), "test": f.metrics, "n_train": f.n_train, "n_val": f.n_val,
            "epochs": f.epochs, "train_s": f.train_s, "p_fail": f.p_fail, "labels": f.labels}


def _loto_worker(a):
    """Spawned process: featurize the labelled candidates on the twins' files, train one job."""
    source, extra, recipes, labelled, job, vf, threads = a
    import torch

    torch.set_num_threads(threads)
    from lucid_core.surrogate.features import featurize_many

    cfg = _cfg(source, [*extra, f"surrogate.train.torch_threads={threads}"])
    if "samples" not in _WORKER_FEATURES:  # a pool worker runs several jobs on the same samples
        envs = {k: make_env(rec, cfg)[1] for k, rec in recipes.items()}
        _WORKER_FEATURES["samples"] = featurize_many(envs, labelled)
    return _train_job(job, _WORKER_FEATURES["samples"], cfg, vf, list(recipes))


_WORKER_FEATURES: dict = {}


def _loto_models(args, src: Source, labelled, samples, vf):
    """(random-split result, [FoldResult] in twin order): in this process or ``--loto-jobs`` spawned ones."""
    from lucid_core.surrogate.loto import FoldResult
    from lucid_core.surrogate.model import FastConfigNet
    from lucid_core.surrogate.train import hparams_from_config

    import hashlib

    jobs = ["random", *src.base]
    # Trained models are cached like the labels: same samples, recipe and split -> same file.
    key = hashlib.sha256(repr((sorted((c.sample_id, c.label) for c in labelled), vf,
                               src.cfg.surrogate.model_dump(mode="json"))).encode()).hexdigest()[:12]

    def train_all():
        if args.loto_jobs <= 1:
            return [_train_job(j, samples, src.cfg, vf, list(src.base)) for j in jobs]
        import multiprocessing as mp

        work = [(src.name, _extra_sets(args), src.base, labelled, j, vf, 1) for j in jobs]
        with mp.get_context("spawn").Pool(args.loto_jobs) as pool:
            return list(pool.imap_unordered(_loto_worker, work))

    res = cached(src.cache / f"loto_models_{src.name}_{args.per_twin}_{key}.pkl", train_all)
    res.sort(key=lambda r: jobs.index(r["job"]))
    out = {}
    for r in res:
        net = FastConfigNet(hparams_from_config(src.cfg.surrogate.model))
        net.load_state_dict(r["state"])
        net.eval()
        r["model"] = net
        out[r["job"]] = r
        if r["job"] != "random":
            m = r["test"]
            print(f"  held out {r['job']}: acc {m['accuracy']:.4f} F1 {m['f1']:.4f} AUROC {m['auroc']:.4f} "
                  f"n {int(m['n'])} ({r['n_train']} train, {r['epochs'] + 1} epochs, {r['train_s']:.0f} s)", flush=True)
    rs = out.pop("random")
    print(f"  random split: acc {rs['test']['accuracy']:.4f} F1 {rs['test']['f1']:.4f} ({rs['n_train']} train, "
          f"{rs['epochs'] + 1} epochs, {rs['train_s']:.0f} s)", flush=True)
    folds = [FoldResult(k, r["test"], r["model"], r["n_train"], r["n_val"], r["epochs"], r["train_s"], r["p_fail"],
                        r["labels"]) for k, r in out.items()]
    return rs, folds


def _extra_sets(args):
    return [f"surrogate.train.test_frac={args.test_frac}", "surrogate.train.val_frac=0.1",
            f"pipeline.data_dir={Path(args.cache) / 'pipeline'}",
            *([f"surrogate.train.max_epochs={args.max_epochs}"] if args.max_epochs else [])]


def loto_main(args, src: Source, cands):
    """Random split and leave-one-twin-out on the same labelled samples; the few-shot figure with
    a held-out layout; both written with ``write_result`` (docs/results/ by default)."""
    import statistics

    from lucid_core.eval.figures import plot_fewshot
    from lucid_core.eval.results import DEFAULT_DIR, write_result
    from lucid_core.surrogate.features import featurize_many
    from lucid_core.surrogate.loto import pooled_metrics

    cfg = src.cfg
    out_dir = Path(args.results_dir) if args.results_dir else DEFAULT_DIR
    command = ("python benchmarks/surrogate.py --loto " + " ".join(a for a in sys.argv[1:] if a not in ("--loto", "--no-fewshot"))).strip()
    envs = {k: make_env(rec, cfg)[1] for k, rec in src.base.items()}
    labelled = [c for c in cands if c.label is not None]
    # Featurized here only when training here; spawned workers featurize their own copy.
    samples = featurize_many(envs, labelled) if args.loto_jobs <= 1 else None
    n_tw = len(src.base)
    n_samples = len(labelled)
    vf = 0.1
    t0 = time.perf_counter()
    rs, folds = _loto_models(args, src, labelled, samples, vf)
    rs_s = rs["train_s"]
    rm = rs["test"]
    print(f"trained the random split and {len(folds)} folds in {time.perf_counter() - t0:.0f} s wall "
          f"({args.loto_jobs} process(es))", flush=True)
    pooled = pooled_metrics(folds, cfg.surrogate.threshold)
    mean = {k: statistics.fmean(f.metrics[k] for f in folds) for k in ("accuracy", "f1", "auroc", "loss")}
    worst = min(folds, key=lambda f: f.metrics["accuracy"])
    rows = [_mrow("leave-one-twin-out", f.metrics, held_out=f.held_out, grid=src.grid[f.held_out],
                  bs=envs[f.held_out].n_bs, nav_nodes=envs[f.held_out].n_nodes, n_train=f.n_train, n_val=f.n_val,
                  epochs=f.epochs + 1, train_s=round(f.train_s, 1), threshold=round(float(f.model.decision_threshold), 3))
            for f in folds]
    rows.append(_mrow("leave-one-twin-out, pooled", pooled, held_out="all (micro)"))
    rows.append({"split": "leave-one-twin-out, mean of twins", "held_out": "all (macro)", "n": int(pooled["n"]),
                 **{k: round(v, 4) for k, v in mean.items()}})
    rows.append(_mrow("random split", rm, held_out="none (test rows from all twins)", n_train=rs["n_train"],
                      n_val=rs["n_val"], epochs=rs["epochs"] + 1, train_s=round(rs_s, 1),
                      threshold=round(float(rs["model"].decision_threshold), 3)))
    rows.append({"split": "paper (original scene, random split)", "held_out": "-", **PAPER})
    hdr = ["split", "held-out twin", "n test", "failure share", "accuracy", "F1 (failure)", "AUROC", "loss", "n train",
           "epochs", "train s"]
    table(f"FastConfigNet leave-one-twin-out on {n_tw} {src.name} twins ({n_samples} solver-labelled samples, "
          f"{args.per_twin} points per twin drawn)", hdr,
          [[r["split"], r.get("held_out", ""), r.get("n", "-"), r.get("failure_share", "-"), r["accuracy"], r["f1"],
            r.get("auroc", "-"), r["loss"], r.get("n_train", "-"), r.get("epochs", "-"), r.get("train_s", "-")]
           for r in rows])
    notes = (f"{args.per_twin} points drawn per twin ({n_samples} labelled after dropping planner time-outs); "
             "each fold trains a fresh model on the other twins (val 10 % of them picks the epoch and the threshold) "
             "and tests on every sample of the held-out twin. The random split trains on about as many samples "
             f"(test 1/{n_tw}, val 10 % of the rest) with test rows from every twin. Worst fold: "
             f"{worst.held_out} ({worst.metrics['accuracy']:.4f}). The paper reports a random split on its one scene.")
    write_result("surrogate_loto", rows, title="FastConfigNet on layouts it never saw: leave-one-twin-out vs random split",
                 command=command, out_dir=out_dir, twin_ids=[f"{k}:{src.tags[k]}" for k in src.base],
                 paper=PAPER, notes=notes, extra={"per_twin": args.per_twin, "n_samples": n_samples})

    if args.no_fewshot:
        return

    # ---------------------------------------------------------------- few-shot with a held-out layout
    sizes = [int(x) for x in args.fewshot_sizes.split(",")]
    results, info, data = fewshot_results(src, rs["model"], args)
    u = args.loto_unseen
    fold_u = next(f for f in folds if f.held_out == u)
    us = featurize_many({u: envs[u]}, unseen_data(args, src))
    u_curve = adapt_curve(fold_u.model, us[: args.fewshot_test], us[args.fewshot_test :], sizes, cfg)
    # The fold model of u has seen neither u nor its edits: its zero-shot on the edited scenes.
    u_on_edits = {name: adapt_curve(fold_u.model, test, pool, [0], cfg)[0] for name, (test, pool) in data.items()}
    trows = fewshot_rows(results, info, sizes)
    trows += [[f"unseen layout: twin {u} (fold model, never saw {u})", "-", envs[u].n_nodes,
               f"{u_curve[0]['pos_frac']:.2f}", k, f"{u_curve[k]['accuracy']:.4f}", f"{u_curve[k]['f1']:.4f}",
               f"{u_curve[k]['loss']:.4f}"] for k in sizes]
    trows += [[f"Radio map {n}, fold model that never saw {u}", "-", info[n][2], f"{m['pos_frac']:.2f}", 0,
               f"{m['accuracy']:.4f}", f"{m['f1']:.4f}", f"{m['loss']:.4f}"] for n, m in u_on_edits.items()]
    table(f"Few-shot adaptation (test {args.fewshot_test} samples per scene; 0 = zero-shot)", FEWSHOT_HEADER, trows)
    base_key = "A" if src.name == "sionna" else "B"
    groups = {f"Radio map {k} (edit of {base_key}; model saw {base_key})": r for k, r in results.items()}
    groups[f"Unseen layout {u} (model never saw it)"] = u_curve
    fig = out_dir / "surrogate_fewshot.png"
    plot_fewshot(fig, groups, reference={"paper, original model": PAPER, "random split, seen layouts": rm},
                 title=f"FastConfigNet few-shot adaptation ({src.name} twins): edited scenes and a layout never seen")
    print(f"figure: {fig} ({fig.stat().st_size / 1e3:.0f} kB)")
    frows = []
    for name, r in results.items():
        what, frac, nodes = info[name]
        for k in sizes:
            frows.append({"scene": f"Radio map {name}", "what": what, "model": f"random split (saw {base_key})",
                          "cells_changed_best_bs": round(frac[0], 4), "cells_changed_any_bs": round(frac[1], 4),
                          "fine_tune_samples": k, **_mrow("test", r[k])})
    for k in sizes:
        frows.append({"scene": f"twin {u}", "what": "unseen layout (leave-one-twin-out)",
                      "model": f"fold without {u}", "fine_tune_samples": k, **_mrow("test", u_curve[k])})
    for name, m in u_on_edits.items():
        frows.append({"scene": f"Radio map {name}", "what": info[name][0], "model": f"fold without {u}",
                      "cells_changed_best_bs": round(info[name][1][0], 4), "cells_changed_any_bs": round(info[name][1][1], 4),
                      "fine_tune_samples": 0, **_mrow("test", m)})
    for r in frows:
        r.pop("split")
    write_result("surrogate_fewshot", frows,
                 title="FastConfigNet few-shot adaptation: edited scenes of A and an unseen layout (0 = zero-shot)",
                 command=command, out_dir=out_dir, figures=[fig.name],
                 twin_ids=[f"{k}:{src.tags[k]}" for k in [*src.base, *(r[1] for _, r in src.edits.values())]],
                 paper={**PAPER, "note": "original model on the original scene; the paper shows the edited scenes' "
                        "curves as a figure without numbers (a drop at 0 samples, recovery by 200-500)"},
                 notes=(f"test {args.fewshot_test} samples per scene; fine-tune 20 epochs, LR x 0.3, a fifth of the "
                        f"samples (>= 10) as val; the unseen-layout curve starts from the fold model that never saw "
                        f"twin {u}, fine-tuned on extra points of {u}."),
                 extra={"per_twin": args.per_twin, "fewshot_test": args.fewshot_test})


if __name__ == "__main__":
    os.environ.setdefault("MLFLOW_DISABLE_TELEMETRY", "true")
    main()
