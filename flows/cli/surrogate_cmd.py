"""``lucid surrogate train|evaluate|predict`` and ``lucid mlflow`` (FastConfigNet issue)."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Optional

import typer

from flows.cli.common import ConfigOpt, JsonOpt, SetOpt, console, exec_server, handle_errors, load_cli_config, print_json, read_json_file

app = typer.Typer(help="FastConfigNet surrogate: train from the lake, evaluate, predict.", no_args_is_help=True)


def _metrics_table(title: str, rows: dict[str, dict]) -> None:
    from rich.table import Table

    t = Table(title=title)
    t.add_column("split")
    for c in ("n", "pos_frac", "accuracy", "f1", "auroc", "loss"):
        t.add_column(c, justify="right")
    for name, m in rows.items():
        t.add_row(name, *(f"{m.get(c, float('nan')):.4f}" if c != "n" else str(int(m.get("n", 0)))
                          for c in ("n", "pos_frac", "accuracy", "f1", "auroc", "loss")))
    console.print(t)


def _split_metrics(metrics: dict) -> dict[str, dict]:
    out: dict[str, dict] = {}
    for k, v in metrics.items():
        split, _, m = k.partition("_")
        out.setdefault(split, {})[m] = v
    return out


@app.command("train")
@handle_errors
def train_cmd(config: ConfigOpt = None, set_: SetOpt = None, json_out: JsonOpt = False) -> None:
    """Train on the lake's evaluations, log an MLflow run, promote it to @champion if better."""
    from lucid_core.lake import Lake
    from lucid_core.surrogate.retrain import retrain

    cfg = load_cli_config(config, set_)
    with console.status("training FastConfigNet on the lake ..."):
        out = retrain(cfg, Lake.from_config(cfg), progress=False)
    if json_out:
        print_json(out)
        return
    console.print(f"[bold]{out['decision']}[/]: {out['reason']}")
    if out.get("metrics"):
        _metrics_table(f"run {out.get('run_id', '')[:12]} (lake v{out.get('lake_version')})", _split_metrics(out["metrics"]))


@app.command("evaluate")
@handle_errors
def evaluate_cmd(config: ConfigOpt = None, set_: SetOpt = None, json_out: JsonOpt = False) -> None:
    """Score the @champion on the lake's current (stable) train/val/test split."""
    from lucid_core.errors import LucidInputError
    from lucid_core.lake import Lake
    from lucid_core.surrogate.dataset import load_lake_samples
    from lucid_core.surrogate.registry import load_registered
    from lucid_core.surrogate.train import evaluate_model, split_of

    cfg = load_cli_config(config, set_)
    champ = load_registered(cfg.mlflow)
    if champ is None:
        raise LucidInputError("mlflow.alias", f"no {cfg.mlflow.alias!r} model {cfg.mlflow.model_name!r} registered yet (run `lucid surrogate train`)")
    samples, info = load_lake_samples(Lake.from_config(cfg))
    if not samples:
        raise LucidInputError("evaluations", "the lake has no usable evaluations")
    sp = split_of(samples, cfg.surrogate.train)
    res = {k: evaluate_model(champ.net, [samples[i] for i in getattr(sp, k)], cfg.surrogate.threshold)
           for k in ("train", "val", "test")}
    out = {"version": champ.version, "lake_version": info["lake_version"], "metrics": res}
    if json_out:
        print_json(out)
    else:
        _metrics_table(f"{champ.name} v{champ.version} on lake v{info['lake_version']}", {k: v for k, v in res.items() if v})


@app.command("predict")
@handle_errors
def predict_cmd(
    cfg_json: Annotated[Path, typer.Argument(metavar="CFG.json", help="cfg(u) JSON with radio_map_id (or a list of them)")],
    config: ConfigOpt = None, set_: SetOpt = None, json_out: JsonOpt = False,
) -> None:
    """Predicted feasibility of cfg(u) point(s) on a twin from the lake, by the @champion.

    CFG.json: ``{"radio_map_id": ..., "starts": [...], "goals": [...], "rates_bps": ... | "rate_mbps": ...}``
    (limits default to ``[rrm]``), or a list of such objects.
    """
    from lucid_core.errors import LucidInputError
    from lucid_core.lake import Lake
    from lucid_core.surrogate.features import Candidate, featurize
    from lucid_core.surrogate.registry import load_registered
    from lucid_core.surrogate.samples import env_from_lake

    cfg = load_cli_config(config, set_)
    data = read_json_file(cfg_json, "CFG.json")
    items = data if isinstance(data, list) else [data]
    champ = load_registered(cfg.mlflow)
    if champ is None:
        raise LucidInputError("mlflow.alias", f"no {cfg.mlflow.alias!r} model registered yet (run `lucid surrogate train`)")
    lake = Lake.from_config(cfg)
    envs: dict = {}
    feats = []
    for k, d in enumerate(items):
        if not isinstance(d, dict):
            raise LucidInputError("CFG.json", "expected an object", index=k)
        rid = d.get("radio_map_id") or d.get("env_id")
        if not rid:
            raise LucidInputError("CFG.json.radio_map_id", "missing", index=k)
        if rid not in envs:
            envs[rid] = env_from_lake(lake, rid)
        for req in ("starts", "goals"):
            if req not in d:
                raise LucidInputError(f"CFG.json.{req}", "missing", index=k)
        rates = d.get("rates_bps", float(d.get("rate_mbps", cfg.problem.rate_mbps)) * 1e6)
        feats.append(featurize(envs[rid], Candidate(
            rid, d["starts"], d["goals"], rates, float(d.get("bandwidth_hz", cfg.rrm.bandwidth_hz)),
            float(d.get("rho_max", cfg.rrm.rho_max)), float(d.get("noise_psd", cfg.rrm.noise_psd)))))
    p_fail = champ.net.predict_failure(feats)
    out = [{"radio_map_id": it.get("radio_map_id") or it.get("env_id"), "robots": len(it["starts"]),
            "p_feasible": float(1 - p), "screen_pass": bool(1 - p >= cfg.surrogate.threshold)}
           for it, p in zip(items, p_fail)]
    print_json({"model": f"{champ.name}@{cfg.mlflow.alias}", "version": champ.version, "predictions": out})


def register(root: typer.Typer) -> None:
    """Top-level commands of this module (``lucid mlflow``)."""

    @root.command("mlflow")
    @handle_errors
    def mlflow_cmd(
        config: ConfigOpt = None, set_: SetOpt = None,
        port: Annotated[Optional[int], typer.Option(help="port (default mlflow.port)")] = None,
        server: Annotated[bool, typer.Option("--server", help="a tracking server: SQL store mlflow.backend_store_uri, "
                                             "artifacts proxied to mlflow.artifact_root (may be s3://)")] = False,
    ) -> None:
        """Start the MLflow UI on 127.0.0.1 over ``mlflow.tracking_uri``, or with ``--server`` a
        tracking server clients reach at ``mlflow.tracking_uri = "http://127.0.0.1:<port>"`` (Ctrl-C stops it)."""
        import os
        import subprocess
        import sys

        cfg = load_cli_config(config, set_)
        if server:
            from lucid_core.surrogate.mlflow_server import server_command

            argv, env = server_command(cfg, port)
            p = cfg.mlflow.port if port is None else port
            console.print(f"MLflow tracking server on http://127.0.0.1:{p} (store {cfg.mlflow.backend_store_uri}, "
                          f"artifacts {cfg.mlflow.artifact_root})")
            exec_server(argv, env)  # as `lucid server`: a SIGTERM stops the tracking server, not only us
        uri = cfg.mlflow.tracking_uri
        if uri.startswith("sqlite:///"):
            os.makedirs(os.path.dirname(os.path.abspath(uri.removeprefix("sqlite:///"))), exist_ok=True)
        p = cfg.mlflow.port if port is None else port
        cmd = [sys.executable, "-m", "mlflow", "ui", "--backend-store-uri", uri, "--host", "127.0.0.1", "--port", str(p)]
        console.print(f"MLflow UI on http://127.0.0.1:{p} (store {uri})")
        raise typer.Exit(subprocess.call(cmd))
