"""FastConfigNet benchmark: metrics table, inference time, screening table, few-shot table + figure.

    .venv/bin/python benchmarks/surrogate.py [--per-twin 600] [--searches 20] [--fewshot-test 300]

Data: several analytic warehouse twins (``lucid_core.surrogate.synthetic``: rack grids, 2-4 BSs,
log-distance + rack-loss channel rendered to radio maps), candidate points drawn as
``generate_samples`` draws them, each labelled by the real solver (wireless CBS + per-slot RRM
validator, ``lucid_core.problem.evaluate``). Labelled data are cached under ``--cache`` so a rerun
only retrains. Prints medians / ratios from one run; writes ``benchmarks/out/surrogate_fewshot.png``.
"""

from __future__ import annotations

import argparse
import copy
import os
import pickle
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

TWINS = {  # env_id: grid_twin kwargs (several twins: sizes, BS counts, rack spacing)
    "A": dict(shape=(18, 26), n_bs=2, rack_every=5, loss_db=4.0, exponent=2.8),
    "B": dict(shape=(20, 30), n_bs=4, rack_every=5, loss_db=5.0, exponent=3.0),
    "C": dict(shape=(16, 32), n_bs=3, rack_every=4, loss_db=5.0, exponent=2.9),
    "D": dict(shape=(22, 22), n_bs=4, rack_every=5, loss_db=6.0, exponent=3.0),
}
EDITS = {  # scene edits on twin B: (row0, col0, rows, cols) of a blocked rectangle, small -> large
    "I": (6, 10, 3, 4),
    "II": (4, 8, 8, 10),
    "III": (2, 4, 14, 20),
}


def _cfg(extra=()):
    from lucid_core.config import load_config

    return load_config(None, [
        "surrogate.gen_robots_min=4", "surrogate.gen_robots_max=20", "surrogate.gen_rate_min_mbps=3.0",
        "surrogate.gen_rate_max_mbps=15.0", "surrogate.gen_time_limit_s=1.0", "surrogate.max_epochs=25",
        "surrogate.batch_size=16", "surrogate.learning_rate=3e-3",
        "surrogate.patience=4", "surrogate.torch_threads=2", *extra])


def label(env, cfg, n, seed):
    from lucid_core.surrogate.samples import candidate_from_evaluation, draw_points, label_points

    pts = draw_points(env.graph, cfg.surrogate, n, seed=seed, d_min_m=cfg.nav.d_min_m)
    t0 = time.perf_counter()
    out = []
    for p, (op, ev) in zip(pts, label_points(env, pts, cfg)):
        out.append(candidate_from_evaluation(env.env_id, op, ev, sample_id=f"{env.env_id}:{seed}:{len(out)}"))
    return out, (time.perf_counter() - t0) / max(n, 1)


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


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--per-twin", type=int, default=600)
    ap.add_argument("--test-frac", type=float, default=0.4)
    ap.add_argument("--searches", type=int, default=16)
    ap.add_argument("--fewshot-test", type=int, default=300)
    ap.add_argument("--fewshot-sizes", default="0,50,200,500")
    ap.add_argument("--cache", default=str(ROOT / "data" / "bench_surrogate"))
    args = ap.parse_args()

    import torch

    from lucid_core.surrogate.features import featurize, featurize_many
    from lucid_core.surrogate.synthetic import grid_twin
    from lucid_core.surrogate.train import evaluate_model, fit, train_surrogate

    torch.set_num_threads(2)
    cache = Path(args.cache)
    cfg = _cfg([f"surrogate.test_frac={args.test_frac}", "surrogate.val_frac=0.15"])
    twins = {k: grid_twin(k, **kw) for k, kw in TWINS.items()}

    # ---------------------------------------------------------------- data + metrics table
    cands, sec = [], []
    for k, (env, _) in twins.items():
        c, s = cached(cache / f"twin_{k}_{args.per_twin}.pkl", lambda env=env: label(env, cfg, args.per_twin, seed=11))
        cands += c
        sec.append(s)
    envs = {k: s for k, (_, s) in twins.items()}
    samples = featurize_many(envs, cands)
    t0 = time.perf_counter()
    res = train_surrogate(samples, cfg.surrogate)
    train_s = time.perf_counter() - t0
    m = res.metrics
    table(
        f"FastConfigNet on {len(TWINS)} analytic twins ({len(samples)} solver-labelled samples, "
        f"solver {np.median(sec) * 1e3:.0f} ms/sample median, training {train_s:.0f} s, {res.epochs + 1} epochs)",
        ["split", "n", "failure share", "accuracy", "F1 (failure)", "AUROC", "loss"],
        [[s, int(m[f"{s}_n"]), f"{m[f'{s}_pos_frac']:.3f}", f"{m[f'{s}_accuracy']:.4f}", f"{m[f'{s}_f1']:.4f}",
          f"{m[f'{s}_auroc']:.4f}", f"{m[f'{s}_loss']:.4f}"] for s in ("train", "val", "test")]
        + [["paper (orig. scene)", "-", "-", "0.9905", "0.9822", "-", "0.0415"]],
    )
    model = res.model

    # ---------------------------------------------------------------- inference time
    test_s = [s for s in samples if s.sample_id in set(res.split_ids["test"])][:256]
    raw = [c for c in cands][:256]
    times, ftimes = [], []
    for _ in range(5):
        t = time.perf_counter()
        model.predict_failure(test_s[:64])
        times.append((time.perf_counter() - t) / 64)
        t = time.perf_counter()
        for c in raw[:64]:
            featurize(envs[c.env_id], c)
        ftimes.append((time.perf_counter() - t) / 64)
    table("Inference per candidate (batch of 64, median of 5)", ["stage", "ms / candidate"],
          [["features", f"{np.median(ftimes) * 1e3:.2f}"], ["network", f"{np.median(times) * 1e3:.2f}"],
           ["total", f"{(np.median(ftimes) + np.median(times)) * 1e3:.2f}"], ["target", "<= 5"]])

    # ---------------------------------------------------------------- screening table
    screening(cfg, twins, model, args.searches)

    # ---------------------------------------------------------------- few-shot table + figure
    fewshot(cfg, model, args, cache)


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
                memo[(n, r)] = evaluate(env, OperatingPoint.from_config(cfg, s, g, rate_mbps=r), "wcbs",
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


def fewshot(cfg, model, args, cache):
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
        n = args.fewshot_test + max(sizes)
        cands, _ = cached(cache / f"edit_{name}_{n}.pkl", lambda env=env, n=n: label(env, cfg, n, seed=23))
        ss = featurize_many({senv.env_id: senv}, cands)
        test, pool = ss[: args.fewshot_test], ss[args.fewshot_test :]
        results[name] = {}
        for k in sizes:
            if k == 0:
                net = model
            else:
                part = pool[:k]
                n_val = max(5, k // 5)
                net, _, _ = fit(copy.deepcopy(model), part[n_val:], part[:n_val], cfg.surrogate, max_epochs=15,
                                learning_rate=cfg.surrogate.learning_rate * 0.5)
            results[name][k] = evaluate_model(net, test, cfg.surrogate.threshold)
    rows = []
    for name, r in results.items():
        fail = r[0]["pos_frac"]
        for k in sizes:
            rows.append([f"Radio map {name} {EDITS[name][2]}x{EDITS[name][3]} cells", f"{fail:.2f}", k,
                         f"{r[k]['accuracy']:.4f}", f"{r[k]['f1']:.4f}", f"{r[k]['loss']:.4f}"])
    table(f"Few-shot adaptation after scene edits (test {args.fewshot_test} samples per edited twin)",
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
