"""Top-level ``lucid intent`` and ``lucid agent`` commands (intent agent, paper Sec. II / VI).

``lucid intent "REQUEST"`` parses, guards, searches and prints the chosen operating point;
``--parse-only --json`` prints the ``ParsedIntent`` alone (``--batch FILE.jsonl`` for many);
``lucid agent`` reads requests one per line and carries the operating state between them.

Where the search evaluates points (``--scene NAME=SPEC``, repeatable; the first is the start):
``lucid_core.agent.scenes.SceneSet`` (SPEC = a built twin's radio map, ``grid:PATH.map[@r0:r1,c0:c1]``
or ``synthetic:CAPACITY_MBPS``). This module only reads the options and prints.
"""

from __future__ import annotations

import json
import os
import sys
from pathlib import Path
from typing import Annotated, Any, Optional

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

BackendOpt = Annotated[Optional[str], typer.Option(
    "--backend", "-b", help=" | ".join(BACKENDS) + " (default agent.backend)")]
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
    if cfg.agent.api_key is None and env_var:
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


def _setup(config, sets, backend, state_path, scenes, nodes):
    from lucid_core.agent import limits_from_config, make_parser
    from lucid_core.agent.scenes import SceneSet

    cfg = _config(config, sets, backend)
    sc = SceneSet.from_args(cfg, scenes or [], "--scene")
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


def _print_injection(v: Any) -> None:
    """The injection flag and every ignored span, one line each."""
    it = v.intent
    if it is None or not it.injection_suspected:
        return
    out.print("  [red]injection_suspected[/]: ignored span(s):", highlight=False)
    for sp in it.ignored_spans:
        out.print(f"    - {escape(one_line(sp, 200))!r}", highlight=False)


def _ask_confirmation(v: Any, answers: Any) -> bool:
    """Ask the operator whether to run the legitimate part of an injection-flagged request.
    ``answers`` yields the operator's lines; only y / yes runs it (EOF is no)."""
    it = v.intent
    console.print(f"run the legitimate part ({it.schema_}, robots={it.robots}, rate_mbps={it.rate_mbps})? [y/N]",
                  highlight=False)
    try:
        ans = next(answers)
    except StopIteration:
        return False
    return ans.strip().lower() in ("y", "yes")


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
    out.print(f"  guards: [{'green' if v.status == 'accepted' else 'yellow'}]{v.status}[/] ({escape(v.reason)})"
              + (" [repaired]" if v.repaired else ""), highlight=False)
    _print_injection(v)
    if v.status == "confirm":
        out.print("  [green]confirmed by the operator[/]" if turn.confirmed else
                  "  [yellow]not run: needs the operator's confirmation[/]", highlight=False)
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
    yes: Annotated[bool, typer.Option("--yes", help="run the legitimate part of a request flagged as a suspected "
                                      "injection (the flag and the ignored spans are shown)")] = False,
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
                          f"{[k for k in ('ambiguous', 'conflicting', 'injection_suspected') if d[k]]} :: "
                          f"{escape(d['reason'])}", highlight=False)
                _print_injection(v)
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
    turn = session.handle(request, sc.evaluator(), confirm=(lambda v: True) if yes else None)
    if turn.verdict.status == "refused":
        _refuse(turn.verdict.reason, request, _short_turn(turn) if json_out else None)
    if json_out:
        print_json(_short_turn(turn))
    else:
        _print_turn(turn, sc.any_synthetic)
    if turn.verdict.status == "confirm" and not turn.confirmed:
        console.print("suspected injection ignored; not run. Check the ignored spans and run again with --yes "
                      "to search the legitimate part.", highlight=False)
    if turn.verdict.status != "accepted" and not turn.confirmed:
        raise typer.Exit(1)


@handle_errors
def agent_cmd(
    backend: BackendOpt = None,
    state: StateOpt = None,
    scene: SceneOpt = None,
    nodes: NodesOpt = None,
    input_: Annotated[Optional[Path], typer.Option("--input", "-i", help="requests, one a line (default stdin)")] = None,
    parse_only: Annotated[bool, typer.Option("--parse-only", help="guard and print intents; no search")] = False,
    yes: Annotated[bool, typer.Option("--yes", help="run the legitimate part of injection-flagged requests "
                                      "without asking")] = False,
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
    synthetic = sc.any_synthetic
    src = iter(read_user_text(input_, "--input").splitlines()) if input_ is not None else iter(sys.stdin)
    # the operator's answer to a confirmation comes from stdin: the next line of the requests when
    # they come from stdin, else a line typed there (no answer, EOF, is no)
    answers = src if input_ is None else iter(sys.stdin)

    def confirm(v: Any) -> bool:
        if yes:
            return True
        if parse_only:
            return False
        _print_injection(v)
        return _ask_confirmation(v, answers)

    for line in src:
        text = line.rstrip("\n")
        if not text.strip() or text.lstrip().startswith("#"):
            continue
        turn = session.handle(text, evaluator, confirm=confirm)
        if json_out:
            print_json(_short_turn(turn))
        else:
            _print_turn(turn, synthetic)
            out.print("")
    if save_state is not None:
        from lucid_core.io_atomic import atomic_write_text

        atomic_write_text(save_state, json.dumps(session.state.model_dump()) + "\n")
        console.print(f"state saved to {save_state}")
