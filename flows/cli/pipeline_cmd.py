"""Top-level ``lucid`` commands of the pipeline group: ``server``, ``serve``, ``deploy``, ``worker``, ``run``.

* ``lucid server``: the Prefect API server and UI on ``pipeline.server_host:server_port``.
* ``lucid serve``: register the deployments (batch conversion on a cron, every flow runnable
  from the UI) with that server and run them as they are triggered, in this one process.
* ``lucid deploy``: register the same deployments to the process work pool ``pipeline.work_pool``;
  ``lucid worker`` (one per machine, any number) polls that pool and runs them.
* ``lucid run FLOW --param k=v``: run one flow now, in this process.
"""

from __future__ import annotations

import os
import sys
from pathlib import Path
from typing import Annotated, Optional

import typer

from flows.cli.common import ConfigOpt, JsonOpt, SetOpt, console, exec_server, handle_errors, load_cli_config, print_json


def set_pipeline_env(cfg, own_home: bool = True) -> None:
    """Prefect settings of the app shell (each only where the user has not set it): results under
    the data folder, quick startup, INFO logs to the API but only warnings on the console.

    ``own_home``: without ``PREFECT_API_URL`` (``lucid run``, ``lucid demo``), Prefect starts a
    temporary server on the database under ``PREFECT_HOME``; by default that is
    ``~/.prefect/prefect.db``, the one a long-running ``prefect server`` / ``lucid server`` shows,
    which would mix these short runs into the operator's history. They get their own home,
    ``<pipeline.data_dir>/.prefect/home``. ``lucid server`` passes ``own_home=False``: its history
    is the operator's. Must run before Prefect is imported (it reads its settings at import).
    """
    if own_home and not os.environ.get("PREFECT_API_URL") and not os.environ.get("PREFECT_HOME"):
        home = prefect_home(cfg)
        home.mkdir(parents=True, exist_ok=True)  # Prefect creates only the last folder itself
        os.environ["PREFECT_HOME"] = str(home)
    os.environ.setdefault("PREFECT_LOCAL_STORAGE_PATH", str(Path(cfg.pipeline.data_dir, ".prefect", "results").resolve()))
    os.environ.setdefault("PREFECT_SERVER_EPHEMERAL_STARTUP_TIMEOUT_SECONDS", "60")
    os.environ.setdefault("PREFECT_SERVER_ANALYTICS_ENABLED", "false")
    # The flows' INFO stage logs reach the API (the UI's Logs tab) only if the "prefect" logger
    # lets INFO through; the console handler keeps the terminal of `lucid run`/`demo` quiet.
    os.environ.setdefault("PREFECT_LOGGING_LEVEL", "INFO")
    os.environ.setdefault("PREFECT_LOGGING_HANDLERS_CONSOLE_LEVEL", "WARNING")


def prefect_home(cfg) -> Path:
    """The ``PREFECT_HOME`` of runs without a server: ``<pipeline.data_dir>/.prefect/home``."""
    return Path(cfg.pipeline.data_dir, ".prefect", "home").resolve()


def api_url(cfg) -> str:
    return f"http://{cfg.pipeline.server_host}:{cfg.pipeline.server_port}/api"


def require_server(cfg) -> str:
    """``PREFECT_API_URL`` (default: the configured server), after the pipeline env is set; raises
    ``LucidInputError`` naming the URL when no Prefect server answers there within 5 s."""
    import httpx

    from lucid_core.errors import LucidInputError

    url = os.environ.setdefault("PREFECT_API_URL", api_url(cfg))
    set_pipeline_env(cfg)
    try:
        httpx.get(f"{url}/health", timeout=5.0).raise_for_status()
    except httpx.HTTPError:
        raise LucidInputError("PREFECT_API_URL", f"no Prefect server at {url}; start one with `lucid server`") from None
    return url


def _parse_params(items: Optional[list[str]]) -> dict:
    from lucid_core.config.loader import _parse_value
    from lucid_core.errors import LucidInputError

    out: dict = {}
    for i, item in enumerate(items or []):
        if "=" not in item:
            raise LucidInputError("--param", f"expected key=value, got {item!r}", index=i)
        k, v = item.split("=", 1)
        out[k.strip()] = _parse_value(v.strip())
    return out


def register(root: typer.Typer) -> None:
    """Add this module's commands to the root app."""

    @root.command("server")
    @handle_errors
    def server(config: ConfigOpt = None, sets: SetOpt = None) -> None:
        """Start the Prefect server and UI on 127.0.0.1 (pipeline.server_host/server_port)."""
        cfg = load_cli_config(config, sets)
        set_pipeline_env(cfg, own_home=False)
        exe = Path(sys.executable).with_name("prefect")
        cmd = [str(exe) if exe.exists() else "prefect", "server", "start",
               "--host", cfg.pipeline.server_host, "--port", str(cfg.pipeline.server_port)]
        # the UI asks its API at PREFECT_UI_API_URL, which defaults to port 4200 whatever --port says:
        # on another port the UI page loads but cannot reach its API
        os.environ.setdefault("PREFECT_UI_API_URL", api_url(cfg))
        console.print(f"Prefect UI and API on http://{cfg.pipeline.server_host}:{cfg.pipeline.server_port}")
        exec_server(cmd)  # a SIGTERM to `lucid server` reaches the Prefect server itself

    @root.command("serve")
    @handle_errors
    def serve(
        config: ConfigOpt = None,
        sets: SetOpt = None,
        only: Annotated[Optional[list[str]], typer.Option("--only", help="serve only these flows/deployments")] = None,
    ) -> None:
        """Register LUCID's deployments (with schedules) and serve them until interrupted."""
        cfg = load_cli_config(config, sets)
        require_server(cfg)
        from flows.deployments import serve as serve_deployments

        serve_deployments(cfg, str(config) if config else None, sets, only)

    @root.command("deploy")
    @handle_errors
    def deploy(
        config: ConfigOpt = None,
        sets: SetOpt = None,
        pool: Annotated[Optional[str], typer.Option("--pool", help="work pool (default pipeline.work_pool); "
                                                    "created as type process if missing")] = None,
        only: Annotated[Optional[list[str]], typer.Option("--only", help="deploy only these flows/deployments")] = None,
        workdir: Annotated[Optional[Path], typer.Option("--workdir", help="folder the workers run flows in, on the "
                                                        "worker machines (default: each worker's current folder; "
                                                        "relative config paths resolve there)")] = None,
        json_out: JsonOpt = False,
    ) -> None:
        """Register LUCID's deployments (with schedules) to a process work pool; `lucid worker` runs them."""
        from flows.deployments import deploy_to_pool

        cfg = load_cli_config(config, sets)
        url = require_server(cfg)
        pool = pool or cfg.pipeline.work_pool
        names = deploy_to_pool(cfg, pool, str(config) if config else None, sets, only,
                               str(workdir) if workdir else None)
        if json_out:
            print_json({"api": url, "pool": pool, "deployments": names})
        else:
            console.print(f"{len(names)} deployment(s) on work pool {pool!r} at {url}; start workers with "
                          f"`lucid worker --pool {pool}`")
            for n in names:
                console.print(f"  {n}")

    @root.command("worker")
    @handle_errors
    def worker(
        config: ConfigOpt = None,
        sets: SetOpt = None,
        pool: Annotated[Optional[str], typer.Option("--pool", help="work pool to poll (default pipeline.work_pool)")] = None,
        limit: Annotated[Optional[int], typer.Option("--limit", min=1, help="flow runs at once on this worker")] = None,
        name: Annotated[Optional[str], typer.Option("--name", help="worker name (default: Prefect's)")] = None,
    ) -> None:
        """Start a Prefect process worker on a work pool: it runs the flow runs of `lucid deploy`'s deployments."""
        from flows.deployments import REPO_ROOT, ensure_work_pool

        cfg = load_cli_config(config, sets)
        require_server(cfg)
        pool = pool or cfg.pipeline.work_pool
        ensure_work_pool(pool)
        exe = Path(sys.executable).with_name("prefect")
        cmd = [str(exe) if exe.exists() else "prefect", "worker", "start", "--pool", pool, "--type", "process"]
        if limit:
            cmd += ["--limit", str(limit)]
        if name:
            cmd += ["--name", name]
        # the flow runs import flows/, tasks/ and lucid_core/ by module path (deploy_to_pool)
        os.environ["PYTHONPATH"] = os.pathsep.join(p for p in (str(REPO_ROOT), os.environ.get("PYTHONPATH")) if p)
        console.print(f"worker on pool {pool!r} at {os.environ['PREFECT_API_URL']}")
        exec_server(cmd)  # as `lucid server`: a SIGTERM reaches the worker itself

    @root.command("run")
    @handle_errors
    def run(
        flow_name: Annotated[str, typer.Argument(metavar="FLOW", help="convert_scene, build_twin, evaluate_config, scenario, ...")],
        params: Annotated[Optional[list[str]], typer.Option("--param", "-p", help="flow parameter key=value (TOML value)")] = None,
        config: ConfigOpt = None,
        sets: SetOpt = None,
        json_out: JsonOpt = False,
    ) -> None:
        """Run one flow now (against PREFECT_API_URL if set, else a temporary local server whose
        history is kept under <pipeline.data_dir>/.prefect/home)."""
        from flows.registry import load_flow

        cfg = load_cli_config(config, sets)
        set_pipeline_env(cfg)
        fl = load_flow(flow_name)
        kwargs = _parse_params(params)
        import inspect

        from lucid_core.errors import LucidInputError

        known = inspect.signature(fl.fn).parameters
        for k in kwargs:
            if k not in known:
                raise LucidInputError("--param", f"flow {flow_name} has no parameter {k!r}; it takes "
                                      f"{', '.join(p for p in known if p not in ('config', 'sets'))}")
        kwargs.setdefault("config", str(config) if config else None)
        kwargs.setdefault("sets", list(sets or []))
        result = fl(**kwargs)
        if json_out:
            print_json(result)
        else:
            console.print(result)
