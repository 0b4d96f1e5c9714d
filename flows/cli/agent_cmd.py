"""Top-level ``lucid intent`` and ``lucid agent`` commands (intent agent, paper Sec. II / VI).

``lucid intent "REQUEST"`` parses, guards, searches and prints the chosen operating point;
``--parse-only --json`` prints the ``ParsedIntent`` alone (``--batch FILE.jsonl`` for many);
``lucid agent`` reads requests one per line and carries the operating state between them.

Where the search evaluates points (``--scene NAME=SPEC``, repeatable; the first is the start):
  SPEC = a radio-map id of a built twin (``lucid twin build``), evaluated by
         ``lucid_core.problem.evaluate`` with wireless CBS + the RRM validator;
  SPEC = ``grid:PATH.map`` a MovingAI map with the analytic channel (``lucid_core.channel``);
  SPEC = ``synthetic:CAPACITY_MBPS`` a stand-in: feasible iff robots * rate <= capacity
         (for trying the agent without a twin; printed as synthetic).
"""

from __future__ import annotations

import json
import os
import sys
from pathlib import Path
from typing import Annotated, Any, Callable, Optional

import typer
from rich.markup import escape

from flows.cli.common import (
    ConfigOpt,
    JsonOpt,
    SetOpt,
    console,
    handle_errors,
    load_cli_config,
    one_line,
    out,
    print_json,
    quote_request,
)
from lucid_core.agent.backends import BACKENDS
from lucid_core.io_text import read_user_text

BackendOpt = Annotated[Optional[str], typer.Option("--backend", "-b", help=" | ".join(BACKENDS) + " (default agent.backend)")]
StateOpt = Annotated[Optional[Path], typer.Option("--state", help="STATE.json: robots, rate_mbps, scene")]
SceneOpt = Annotated[Optional[list[str]], typer.Option(
    "--scene", help="NAME=SPEC, SPEC = radio-map id | grid:PATH.map | synthetic:CAPACITY_MBPS (repeatable)")]
NodesOpt = Annotated[Optional[int], typer.Option("--nodes", help="nav-graph node count for the guards "
                                                 "(default: from the scenes, else unknown)")]


def register(root: typer.Typer) -> None:
    """Add ``intent`` and ``agent`` to the root app."""
    root.command("intent")(intent_cmd)
    root.command("agent")(agent_cmd)


# ---------------------------------------------------------------------------------------------
# shared set-up


def _config(config: Optional[Path], sets: Optional[list[str]], backend: Optional[str]):
    from lucid_core.agent.backends import get_backend

    s = list(sets or [])
    if backend:
        get_backend(backend, "--backend")
        s.append(f"agent.backend={backend}")
    cfg = load_cli_config(config, s)
    env_var = get_backend(cfg.agent.backend).api_key_env
    if not cfg.agent.api_key and env_var:
        # the app shell, not lucid_core, reads the environment
        key = os.environ.get(env_var, "")
        if key:
            cfg.agent.api_key = key
    return cfg


def _load_state(path: Optional[Path], cfg: Any, default_scene: str):
    from flows.cli.common import read_json_file
    from lucid_core.agent import OperatingState

    if path is None:
        return OperatingState(robots=cfg.problem.robots, rate_mbps=cfg.problem.rate_mbps, scene=default_scene)
    return OperatingState.from_data(read_json_file(path, "--state"), "--state")


class _Scenes:
    """Scene name -> point evaluator, built lazily (twins and maps load on first use)."""

    def __init__(self, cfg: Any, specs: list[str]):
        from lucid_core.errors import LucidInputError

        self.cfg = cfg
        self.specs: dict[str, str] = {}
        for i, s in enumerate(specs):
            if "=" not in s:
                raise LucidInputError("--scene", f"expected NAME=SPEC, got {s!r}", i)
            name, spec = s.split("=", 1)
            if not name.strip() or not spec.strip():
                raise LucidInputError("--scene", f"empty name or spec in {s!r}", i)
            self.specs[name.strip()] = spec.strip()
        self._env: dict[str, Any] = {}
        self._sg: dict[tuple[str, int], Any] = {}

    @property
    def names(self) -> list[str]:
        return list(self.specs)

    def node_count(self) -> Optional[int]:
        counts = [self._load(n)[1] for n in self.specs if not self.specs[n].startswith("synthetic:")]
        return min(counts) if counts else None

    def _load(self, name: str) -> tuple[Any, Optional[int]]:
        from lucid_core.errors import LucidInputError

        if name in self._env:
            return self._env[name]
        if name not in self.specs:
            raise LucidInputError("scene", f"unknown scene {name!r}; known: {self.names}")
        spec = self.specs[name]
        if spec.startswith("synthetic:"):
            try:
                cap = float(spec.split(":", 1)[1])
            except ValueError:
                raise LucidInputError("--scene", f"{name}: synthetic capacity must be a number, got {spec!r}") from None
            env = ("synthetic", cap)
            nodes = None
        elif spec.startswith("grid:"):
            env = ("env", _grid_environment(self.cfg, spec[5:]))
            nodes = int(len(env[1].graph.positions))
        else:
            try:
                from tasks.twin import load_environment
            except ImportError:
                raise LucidInputError("--scene", f"{name}: twins are not available in this checkout "
                                      "(tasks.twin missing); use grid: or synthetic:") from None
            env = ("env", load_environment(self.cfg, spec))
            nodes = int(len(env[1].graph.positions))
        self._env[name] = (env, nodes)
        return self._env[name]

    def evaluator(self) -> Callable[[str, int, float, bool], Any]:
        def evaluate_point(scene: str, n: int, r: float, reroute: bool) -> Any:
            (kind, env), _ = self._load(scene)
            if kind == "synthetic":
                return _Synthetic(n, r, env)
            from lucid_core.problem import OperatingPoint, evaluate, sample_starts_goals

            # starts/goals sampled once for the largest count and shared by prefix, so a
            # smaller fleet is a subset of a larger one (feasibility stays monotone in the count)
            key = (scene, 0)
            if key not in self._sg or len(self._sg[key][0]) < n:
                self._sg[key] = sample_starts_goals(env.graph, n, seed=self.cfg.problem.seed,
                                                    d_min_m=self.cfg.nav.d_min_m)
            starts, goals = self._sg[key]
            op = OperatingPoint.from_config(self.cfg, starts[:n], goals[:n], rate_mbps=r)
            planner = self.cfg.planner.method if reroute else "cbs"
            return evaluate(env, op, planner=planner, planner_cfg=self.cfg.planner, rrm_cfg=self.cfg.rrm)

        return evaluate_point

    def prime(self, n_max: int) -> None:
        """Sample starts/goals for the largest count up front (prefix-shared afterwards)."""
        from lucid_core.problem import sample_starts_goals

        for name in self.specs:
            (kind, env), nodes = self._load(name)
            if kind == "env":
                m = min(n_max, (nodes or 2) // 2)
                self._sg[(name, 0)] = sample_starts_goals(env.graph, m, seed=self.cfg.problem.seed,
                                                          d_min_m=self.cfg.nav.d_min_m)


class _Synthetic:
    """Stand-in evaluation: feasible iff robots * rate <= capacity (Mbit/s)."""

    def __init__(self, n: int, r: float, cap: float):
        self.feasible = n * r <= cap + 1e-9
        self.failure_mode = None if self.feasible else "capacity"
        self.culprit = None if self.feasible else n - 1
        self.slot = None if self.feasible else 0
        self.outcome = "verified" if self.feasible else "synthetic_infeasible"


def _grid_environment(cfg: Any, spec: str):
    """MovingAI map (optionally cropped: ``PATH@r0:r1,c0:c1``) + the analytic channel with four
    ceiling APs at the quarter points; obstacles of the map are the walls."""
    import numpy as np

    from lucid_core.channel import AnalyticChannel
    from lucid_core.errors import LucidInputError
    from lucid_core.nav import NavGraph, load_movingai_map
    from lucid_core.problem import Environment

    path, _, crop = spec.partition("@")
    if not Path(path).is_file():
        raise LucidInputError("--scene", f"grid map not found: {path}")
    free = load_movingai_map(path).free
    if crop:
        try:
            rr, cc = crop.split(",")
            r0, r1 = (int(x) for x in rr.split(":"))
            c0, c1 = (int(x) for x in cc.split(":"))
        except ValueError:
            raise LucidInputError("--scene", f"crop must be r0:r1,c0:c1, got {crop!r}") from None
        free = free[r0:r1, c0:c1]
    if free.size == 0 or not free.any():
        raise LucidInputError("--scene", f"{spec}: no free cells")
    cell = cfg.nav.cell_size_m
    g = NavGraph.from_grid(free, cell)
    h, w = free.shape
    bs = np.array([[w * fx * cell, h * fy * cell] for fy in (0.25, 0.75) for fx in (0.25, 0.75)])
    ch = AnalyticChannel(bs, frequency_hz=cfg.radio.frequency_hz, blocked=~free, cell_size=cell,
                         dz_m=cfg.radio.bs_height_m - cfg.radio.robot_antenna_height_m)
    return Environment(graph=g, channel=ch, env_id=f"grid:{Path(path).name}@{crop}")


def _setup(config, sets, backend, state_path, scenes, nodes):
    from lucid_core.agent import limits_from_config, make_parser

    cfg = _config(config, sets, backend)
    sc = _Scenes(cfg, scenes or [])
    st = _load_state(state_path, cfg, sc.names[0] if sc.names else "default")
    node_count = nodes if nodes is not None else sc.node_count()
    known = sc.names if sc.names else None
    if known is not None and st.scene not in known:
        known = [*known, st.scene]
    lim = limits_from_config(cfg, node_count, known)
    return cfg, sc, st, lim, make_parser(cfg.agent)


# ---------------------------------------------------------------------------------------------
# printing


def _refuse(reason: str, request: Any, json_answer: Optional[dict]) -> None:
    """A refused request: the verdict as JSON on stdout when asked for, then one line
    ``error: REQUEST: <reason> (request: '<at most 200 characters>')`` on stderr, exit 2."""
    from flows.cli.common import print_error

    if json_answer is not None:
        print_json(json_answer)
    print_error(f"REQUEST: refused: {reason} (request: {quote_request(request if isinstance(request, str) else repr(request))})")
    raise typer.Exit(2)


def _short_turn(turn: Any) -> dict:
    """``turn.to_dict()`` with the echoed request cut to 200 characters (a 100 KB paste is not
    echoed back whole)."""
    d = turn.to_dict()
    r = d.get("request")
    if isinstance(r, str) and len(r) > 200:
        d["request"] = r[:200] + "..."
        d["request_chars"] = len(r)
    return d


def _print_turn(turn: Any, synthetic: bool) -> None:
    from rich.table import Table

    v = turn.verdict
    st = turn.state_before
    out.print(f"[bold]> {escape(one_line(turn.request, 200))}[/]", highlight=False)
    out.print(f"  state: {st.robots} robots, {st.rate_mbps:g} Mbps, scene {st.scene}", highlight=False)
    if v.intent is not None:
        it = v.intent
        out.print(f"  schema: [cyan]{it.schema_}[/]  robots={it.robots}  rate_mbps={it.rate_mbps}  "
                  f"searched={it.searched}  relax={' > '.join(it.relaxation_priority) or '-'}"
                  + (f"  scene={it.scene or '(changed)'}" if it.scene_changed else ""), highlight=False)
    out.print(f"  guards: [{'green' if v.status == 'accepted' else 'yellow'}]{v.status}[/] ({v.reason})"
              + (" [repaired]" if v.repaired else ""), highlight=False)
    res = turn.result
    if res is None:
        return
    tag = " (synthetic evaluator)" if synthetic else ""
    tb = Table(title=f"evaluations{tag}", show_lines=False, pad_edge=False)
    for c in ("#", "robots", "Mbps", "stage", "feasible", "failure", "culprit", "slot"):
        tb.add_column(c)
    for i, e in enumerate(res.evaluations):
        tb.add_row(str(i + 1), str(e.robots), f"{e.rate_mbps:g}", e.stage, "yes" if e.feasible else "no",
                   str(e.failure_mode or ""), "" if e.culprit is None else str(e.culprit),
                   "" if e.slot is None else str(e.slot))
    out.print(tb)
    if res.feasible:
        out.print(f"  [green]chosen: {res.robots} robots at {res.rate_mbps:g} Mbps[/] after {res.n_evaluations} "
                  f"evaluation(s); {res.reason}", highlight=False)
    else:
        out.print(f"  [red]no feasible point[/] after {res.n_evaluations} evaluation(s): {res.reason}", highlight=False)


# ---------------------------------------------------------------------------------------------
# commands


@handle_errors
def intent_cmd(
    request: Annotated[Optional[str], typer.Argument(help="the operator's request (omit with --batch)")] = None,
    backend: BackendOpt = None,
    state: StateOpt = None,
    scene: SceneOpt = None,
    nodes: NodesOpt = None,
    parse_only: Annotated[bool, typer.Option("--parse-only", help="print the ParsedIntent, do not search")] = False,
    batch: Annotated[Optional[Path], typer.Option("--batch", help="JSONL: {\"text\":..., \"state\":{...}} a line")] = None,
    json_out: JsonOpt = False,
    config: ConfigOpt = None,
    set_: SetOpt = None,
) -> None:
    """Parse an operator request under the guards and search the operating point it asks for."""
    from lucid_core.agent import OperatingState, interpret
    from lucid_core.errors import LucidInputError

    if (request is None) == (batch is None):
        raise LucidInputError("REQUEST", "give either a request or --batch FILE.jsonl")
    if batch is not None and not parse_only:
        raise LucidInputError("--batch", "--batch needs --parse-only")
    cfg, sc, st, lim, parser = _setup(config, set_, backend, state, scene, nodes)

    if parse_only:
        items: list[tuple[str, Any]] = []
        if batch is not None:
            if not batch.is_file():
                raise LucidInputError("--batch", f"no such file: {batch}")
            for i, line in enumerate(read_user_text(batch, "--batch", "JSONL").splitlines()):
                if not line.strip():
                    continue
                try:
                    rec = json.loads(line)
                except json.JSONDecodeError as e:
                    raise LucidInputError("--batch", f"line {i + 1}: invalid JSON: {e.msg}", i) from None
                if not isinstance(rec, dict) or "text" not in rec:
                    raise LucidInputError("--batch", f"line {i + 1}: need an object with 'text'", i)
                s_i = OperatingState.from_data(rec["state"], "state", i) if rec.get("state") is not None else st
                items.append((rec["text"], s_i))
        else:
            items.append((request, st))
        for text, s_i in items:
            v = interpret(text, s_i, parser, lim, max_chars=cfg.agent.max_request_chars, repair=cfg.agent.repair)
            if batch is None and v.status == "refused":
                # one request refused as bad input: exit 2 like every other bad input; a batch
                # keeps going (each JSONL answer carries its own verdict)
                _refuse(v.reason, text, v.to_json_dict() if json_out else None)
            if json_out:
                print_json(v.to_json_dict())
            else:
                d = v.to_json_dict()
                out.print(f"[bold]{d['verdict']}[/] schema={d['schema']} robots={d['robots']} rate_mbps="
                          f"{d['rate_mbps']} relax={d['relaxation_priority']} flags="
                          f"{[k for k in ('ambiguous', 'conflicting', 'injection_suspected') if d[k]]} :: {d['reason']}",
                          highlight=False)
        return

    from lucid_core.agent.guards import check_request_text

    reason = check_request_text(request, cfg.agent.max_request_chars)
    if reason is not None:  # bad request text is refused before the scenes are even looked at
        _refuse(reason, request, None)
    if not sc.names:
        raise LucidInputError("--scene", "the search needs at least one --scene NAME=SPEC (or use --parse-only)")
    from lucid_core.agent.session import AgentSession

    session = AgentSession(parser, lim, st, max_chars=cfg.agent.max_request_chars, repair=cfg.agent.repair)
    sc.prime(lim.max_robots)
    turn = session.handle(request, sc.evaluator())
    if turn.verdict.status == "refused":
        _refuse(turn.verdict.reason, request, _short_turn(turn) if json_out else None)
    if json_out:
        print_json(_short_turn(turn))
    else:
        _print_turn(turn, any(s.startswith("synthetic:") for s in sc.specs.values()))
    if turn.verdict.status != "accepted":
        raise typer.Exit(1)


@handle_errors
def agent_cmd(
    backend: BackendOpt = None,
    state: StateOpt = None,
    scene: SceneOpt = None,
    nodes: NodesOpt = None,
    input_: Annotated[Optional[Path], typer.Option("--input", "-i", help="requests, one a line (default stdin)")] = None,
    parse_only: Annotated[bool, typer.Option("--parse-only", help="guard and print intents; no search")] = False,
    json_out: JsonOpt = False,
    save_state: Annotated[Optional[Path], typer.Option("--save-state", help="write the final STATE.json")] = None,
    config: ConfigOpt = None,
    set_: SetOpt = None,
) -> None:
    """Multi-turn session: one request a line; the operating state carries from turn to turn."""
    from lucid_core.agent.session import AgentSession
    from lucid_core.errors import LucidInputError

    cfg, sc, st, lim, parser = _setup(config, set_, backend, state, scene, nodes)
    if not parse_only and not sc.names:
        raise LucidInputError("--scene", "the search needs at least one --scene NAME=SPEC (or use --parse-only)")
    session = AgentSession(parser, lim, st, max_chars=cfg.agent.max_request_chars, repair=cfg.agent.repair)
    if not parse_only:
        sc.prime(lim.max_robots)
    evaluator = None if parse_only else sc.evaluator()
    synthetic = any(s.startswith("synthetic:") for s in sc.specs.values())
    src = read_user_text(input_, "--input").splitlines() if input_ is not None else sys.stdin
    for line in src:
        text = line.rstrip("\n")
        if not text.strip() or text.lstrip().startswith("#"):
            continue
        turn = session.handle(text, evaluator)
        if json_out:
            print_json(_short_turn(turn))
        else:
            _print_turn(turn, synthetic)
            out.print("")
    if save_state is not None:
        from lucid_core.io_atomic import atomic_write_text

        atomic_write_text(save_state, json.dumps(session.state.model_dump()) + "\n")
        console.print(f"state saved to {save_state}")
