"""FastConfigNet benchmark: metrics table, inference time, screening table, few-shot table + figure.

    .venv/bin/python benchmarks/surrogate.py [--per-twin 750] [--searches 40] [--fewshot-test 400] [--workers 2]

Data: eight analytic warehouse twins (``lucid_core.surrogate.synthetic``: rack grids of several
sizes, 2-4 BSs, log-distance + rack-loss channels rendered to radio maps), candidate points drawn as
``generate_samples`` draws them (4-20 robots, 3-15 Mbit/s), each labelled by the real solver
(wireless ECBS + the per-slot RRM validator, ``lucid_core.problem.evaluate``) with a short planner
time limit; a planner time-out is recorded as ``"timeout"`` and is no training label (it says
nothing about the radio verdict). Labelling runs in ``--workers`` spawned processes (deltalake /
torch state must not be forked). Labelled data are cached under ``--cache`` so a rerun only
retrains. Prints medians / ratios from one run; writes ``benchmarks/out/surrogate_fewshot.png``.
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

TWINS = {  # env_id: grid_twin kwargs (several twins: sizes, BS counts, rack spacing, channels)
    "A": dict(shape=(18, 26), n_bs=2, rack_every=5, loss_db=4.0, exponent=2.8),
    "B": dict(shape=(20, 30), n_bs=4, rack_every=5, loss_db=5.0, exponent=3.0),
    "C": dict(shape=(16, 32), n_bs=3, rack_every=4, loss_db=5.0, exponent=2.9),
    "D": dict(shape=(22, 22), n_bs=4, rack_every=5, loss_db=6.0, exponent=3.0),
    "E": dict(shape=(16, 20), n_bs=2, rack_every=4, loss_db=5.0, exponent=3.0),
    "F": dict(shape=(18, 24), n_bs=3, rack_every=6, loss_db=6.0, exponent=3.1),
    "G": dict(shape=(14, 28), n_bs=4, rack_every=4, loss_db=4.0, exponent=3.2),
    "H": dict(shape=(20, 20), n_bs=2, rack_every=5, loss_db=7.0, exponent=2.7),
}
EDITS = {  # scene edits on twin B: (row0, col0, rows, cols) of a blocked rectangle, small -> large
    "I": (6, 10, 3, 4),
    "II": (4, 8, 8, 10),
    "III": (4, 4, 10, 14),
}
PLANNER = "wecbs"  # labelling planner: wireless ECBS (w = planner.w); see _cfg
TIME_LIMIT_S = 0.3


def _cfg(extra=()):
    from lucid_core.config import load_config

    # Wireless ECBS (bounded-suboptimal wireless CBS, same per-slot RRM validator) labels the
    # points: the label is "does a collision-free plan exist whose every slot the RRM serves",
    # which does not depend on the plan's cost optimality; ECBS answers it ~10x faster than CBS
    # and times out on 5% instead of 45% of the 4-20 robot points at 0.3 s.
    return load_config(None, [
        "surrogate.gen_robots_min=4", "surrogate.gen_robots_max=20", "surrogate.gen_rate_min_mbps=3.0",
        "surrogate.gen_rate_max_mbps=15.0", f"surrogate.gen_time_limit_s={TIME_LIMIT_S}",
        f'surrogate.gen_planner="{PLANNER}"', "surrogate.max_epochs=80",
        "surrogate.batch_size=64", "surrogate.learning_rate=3e-3",
        "surrogate.patience=8", "surrogate.torch_threads=2", *extra])


def _label_chunk(args):
    """Worker (spawned process): label one chunk of points on the twin ``(env_id, kwargs, edit)``."""
    env_id, kw, edit, pts, seed, offset = args
    import torch

    torch.set_num_threads(1)
    from lucid_core.surrogate.samples import candidate_from_evaluation, label_points
    from lucid_core.surrogate.synthetic import grid_twin

    env, _ = grid_twin(env_id, edit=edit, **kw)
    cfg = _cfg()
    t0 = time.process_time()
    out = []
    for k, (p, (op, ev)) in enumerate(zip(pts, label_points(env, pts, cfg))):
        c = candidate_from_evaluation(env_id, op, ev, sample_id=f"{env_id}:{seed}:{offset + k}")
        out.append((c, ev.runtime_s))
    return out, time.process_time() - t0


def label(env_id, kw, cfg, n, seed, *, edit=None, workers=2, chunk=25):
    """Draw ``n`` points on the twin and label them in ``workers`` spawned processes.

    Returns (candidates, per-sample solver seconds [n], CPU seconds in total)."""
    import multiprocessing as mp

    from lucid_core.surrogate.samples import draw_points
    from lucid_core.surrogate.synthetic import grid_twin

    env, _ = grid_twin(env_id, edit=edit, **kw)
    pts = draw_points(env.graph, cfg.surrogate, n, seed=seed, d_min_m=cfg.nav.d_min_m)
    jobs = [(env_id, kw, edit, pts[k : k + chunk], seed, k) for k in range(0, n, chunk)]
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
    with open(path, "wb") as f:
        pickle.dump(v, f)
    return v


def table(title, header, rows):
    print(f"\n{title}")
    w = [max(len(str(h)), *(len(str(r[i])) for r in rows)) for i, h in enumerate(header)]
    print("| " + " | ".join(str(h).ljust(w[i]) for i, h in enumerate(header)) + " |")
    print("|" + "|".join("-" * (x + 2) for x in w) + "|")
    for r in rows:
        print("| " + " | ".join(str(c).ljust(w[i]) for i, c in enumerate(r)) + " |")


def label_stats(cands):
    c = collections.Counter("timeout" if x.label is None else ("failure" if x.label > 0.5 else "feasible") for x in cands)
    return c


def load_data(args, cfg, twins_kw):
    """Cached labelled candidates of every twin, with a labelling-cost table."""
    cache = Path(args.cache)
    cands, rows = [], []
    for k, kw in twins_kw.items():
        path = cache / f"twin_{k}_{args.per_twin}_{PLANNER}_{TIME_LIMIT_S}.pkl"
        c, secs, cpu = cached(path, lambda k=k, kw=kw: label(k, kw, cfg, args.per_twin, seed=11, workers=args.workers))
        st = label_stats(c)
        rows.append([k, "x".join(map(str, kw["shape"])), kw["n_bs"], len(c), st["feasible"], st["failure"],
                     st["timeout"], f"{np.median(secs) * 1e3:.0f}", f"{cpu / 60:.1f}"])
        cands += c
    return cands, rows


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--per-twin", type=int, default=750)
    ap.add_argument("--test-frac", type=float, default=0.4)
    ap.add_argument("--searches", type=int, default=40)
    ap.add_argument("--fewshot-test", type=int, default=400)
    ap.add_argument("--fewshot-sizes", default="0,50,200,500")
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--label-only", action="store_true", help="label (and cache) every data set, then stop")
    ap.add_argument("--cache", default=str(ROOT / "data" / "bench_surrogate"))
    args = ap.parse_args()

    import torch

    from lucid_core.surrogate.features import featurize_many
    from lucid_core.surrogate.synthetic import grid_twin
    from lucid_core.surrogate.train import train_surrogate

    torch.set_num_threads(2)
    cfg = _cfg([f"surrogate.test_frac={args.test_frac}", "surrogate.val_frac=0.1"])
    t0 = time.perf_counter()
    cands, cost_rows = load_data(args, cfg, TWINS)
    if args.label_only:
        for name, rect in EDITS.items():
            fewshot_data(args, cfg, name, rect)
        print(f"labelled in {time.perf_counter() - t0:.0f} s wall")
        return
    table(f"Labelling ({PLANNER}, planner limit {TIME_LIMIT_S} s; time-outs excluded from training)",
          ["twin", "grid", "BSs", "points", "feasible", "failure", "timeout", "solver ms median", "CPU min"],
          cost_rows)

    # ---------------------------------------------------------------- metrics table
    twins = {k: grid_twin(k, **kw) for k, kw in TWINS.items()}
    envs = {k: s for k, (_, s) in twins.items()}
    labelled = [c for c in cands if c.label is not None]
    samples = featurize_many(envs, labelled)
    t0 = time.perf_counter()
    res = train_surrogate(samples, cfg.surrogate)
    train_s = time.perf_counter() - t0
    m = res.metrics
    modes = collections.Counter(c.failure_mode for c in labelled if c.label > 0.5)
    table(
        f"FastConfigNet on {len(TWINS)} analytic twins ({len(samples)} solver-labelled samples, "
        f"training {train_s:.0f} s, {res.epochs + 1} epochs)",
        ["split", "n", "failure share", "accuracy", "F1 (failure)", "AUROC", "loss"],
        [[s, int(m[f"{s}_n"]), f"{m[f'{s}_pos_frac']:.3f}", f"{m[f'{s}_accuracy']:.4f}", f"{m[f'{s}_f1']:.4f}",
          f"{m[f'{s}_auroc']:.4f}", f"{m[f'{s}_loss']:.4f}"] for s in ("train", "val", "test")]
        + [["paper (orig. scene)", "-", "-", "0.9905", "0.9822", "-", "0.0415"]],
    )
    print("failure modes of the failure class:", dict(modes))
    print(f"decision threshold on P(fail), chosen on the val split and stored in the model: "
          f"{m['decision_threshold']:.3f}")
    model = res.model

    # ---------------------------------------------------------------- inference time
    inference_table(model, envs, [c for c in labelled if c.sample_id in set(res.split_ids["test"])])

    # ---------------------------------------------------------------- screening table
    screening(cfg, twins, model, args.searches)

    # ---------------------------------------------------------------- few-shot table + figure
    fewshot(cfg, model, args)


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
    pc = cfg.planner.model_copy(update={"time_limit_s": cfg.surrogate.gen_time_limit_s})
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


def fewshot_data(args, cfg, name, rect):
    """Labelled candidates of edited twin B-<name> (time-outs dropped): test first, then the pool."""
    sizes = [int(x) for x in args.fewshot_sizes.split(",")]
    n = args.fewshot_test + max(sizes) + 60  # + slack for the ~5% time-outs
    rect_s = "-".join(map(str, rect))
    path = Path(args.cache) / f"edit_{name}_{rect_s}_{n}_{PLANNER}_{TIME_LIMIT_S}.pkl"
    cands, _, _ = cached(path, lambda: label(f"B-{name}", TWINS["B"], cfg, n, seed=23, edit=rect, workers=args.workers))
    return [c for c in cands if c.label is not None]


def fewshot(cfg, model, args):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from lucid_core.surrogate.features import featurize_many
    from lucid_core.surrogate.synthetic import grid_twin
    from lucid_core.surrogate.train import evaluate_model, fit

    sizes = [int(x) for x in args.fewshot_sizes.split(",")]
    results: dict[str, dict[int, dict]] = {}
    for name, rect in EDITS.items():
        env, senv = grid_twin(f"B-{name}", edit=rect, **TWINS["B"])
        cands = fewshot_data(args, cfg, name, rect)
        ss = featurize_many({senv.env_id: senv}, cands)
        test, pool = ss[: args.fewshot_test], ss[args.fewshot_test :]
        results[name] = {}
        for k in sizes:
            if k == 0:
                net = model
            else:
                part = pool[:k]
                n_val = max(10, k // 5)
                net, _, _ = fit(copy.deepcopy(model), part[n_val:], part[:n_val], cfg.surrogate, max_epochs=20,
                                learning_rate=cfg.surrogate.learning_rate * 0.3)
            results[name][k] = evaluate_model(net, test, cfg.surrogate.threshold)
    rows = []
    for name, r in results.items():
        fail = r[0]["pos_frac"]
        for k in sizes:
            rows.append([f"Radio map {name} {EDITS[name][2]}x{EDITS[name][3]} cells", f"{fail:.2f}", k,
                         f"{r[k]['accuracy']:.4f}", f"{r[k]['f1']:.4f}", f"{r[k]['loss']:.4f}"])
    table(f"Few-shot adaptation after scene edits of twin B (test {args.fewshot_test} samples per edited twin)",
          ["edited scene", "failure share", "fine-tune samples", "accuracy", "F1", "test loss"], rows)
    fig, axs = plt.subplots(1, 3, figsize=(12, 3.4))
    w = 0.27
    for ax, key, lab in zip(axs, ("accuracy", "f1", "loss"), ("Accuracy", "F1 score", "Test loss")):
        for j, (name, r) in enumerate(results.items()):
            ax.bar(np.arange(len(sizes)) + (j - 1) * w, [r[k][key] for k in sizes], w, label=f"Radio map {name}")
        ax.set_xticks(range(len(sizes)), [str(k) for k in sizes])
        ax.set_xlabel("Number of training samples")
        ax.set_ylabel(lab)
        if key != "loss":
            ax.set_ylim(0.5, 1.0)
    axs[0].legend(fontsize=8)
    fig.suptitle("FastConfigNet few-shot adaptation to edited scenes")
    fig.tight_layout()
    out = ROOT / "benchmarks" / "out"
    out.mkdir(parents=True, exist_ok=True)
    fig.savefig(out / "surrogate_fewshot.png", dpi=120)
    print(f"figure: {out / 'surrogate_fewshot.png'}")


if __name__ == "__main__":
    os.environ.setdefault("MLFLOW_DISABLE_TELEMETRY", "true")
    main()
