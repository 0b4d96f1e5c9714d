"""``lucid rrm check`` / ``lucid rrm oracle``: the per-slot RRM validator on JSON instances.

INSTANCE.json holds one instance or a list of them (one process for thousands of slots); the
answer is one JSON object or a list in the same order. Bad input exits with code 2.
"""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Optional

import typer

from flows.cli.common import ConfigOpt, JsonOpt, SetOpt, handle_errors, load_cli_config

app = typer.Typer(help="Per-slot RRM validator (paper Alg. 1) and its exhaustive oracle.",
                  no_args_is_help=True)

InstanceArg = Annotated[Path, typer.Argument(help="instance JSON (object or list; - = stdin)")]
MethodOpt = Annotated[
    Optional[str], typer.Option("--method", help="alternating | paper (default: rrm.method)")
]


def _run(path: Path, config, sets, as_json: bool, use_oracle: bool, method: str | None) -> None:
    from flows.cli.common import print_json, read_json_file
    from lucid_core.rrm import oracle, parse_instances, solve_slot
    from lucid_core.rrm.instance import check_method

    cfg = load_cli_config(config, sets)
    if method is not None:
        check_method(method, "--method")
    instances, was_list = parse_instances(read_json_file(path), defaults=cfg.rrm)
    solve = oracle if use_oracle else solve_slot
    answers = []
    progress = _progress(len(instances))
    with progress:
        task = progress.add_task("slots", total=len(instances))
        for k, inst in enumerate(instances):
            kw = inst.solver_kwargs()
            if method is not None:
                kw["method"] = method
            try:
                answers.append(solve(inst.gains, inst.rates_bps, validate=False, **kw).to_dict())
            except Exception as e:  # name the instance that failed
                from lucid_core.errors import LucidInputError

                if isinstance(e, LucidInputError) and was_list:
                    raise LucidInputError(f"instances[{k}].{e.field}", str(e)) from None
                raise
            progress.advance(task)
    if as_json:
        print_json(answers if was_list else answers[0])
    else:
        _print_table(answers)


def _progress(n: int):
    from contextlib import nullcontext

    from rich.progress import Progress

    from flows.cli.common import console

    if n < 200:
        class _Quiet(nullcontext):
            def add_task(self, *a, **k):
                return 0

            def advance(self, *a, **k):
                pass

        return _Quiet()
    return Progress(console=console, transient=True)


def _print_table(answers: list[dict]) -> None:
    from rich.table import Table

    from flows.cli.common import out

    for k, ans in enumerate(answers):
        d = ans["diagnosis"]
        head = "feasible" if ans["feasible"] else f"infeasible: {d['mode']} (robot {d['culprit']})"
        obj = "" if ans["objective"] is None else f", sum PSD {ans['objective']:.4g} W/Hz"
        sr = "" if ans["spectral_radius"] is None else f", rho(TS) {ans['spectral_radius']:.4g}"
        t = Table(title=f"slot {k}: {head}{obj}{sr}")
        for col in ("robot", "BS", "bandwidth (MHz)", "PSD (W/Hz)"):
            t.add_column(col, justify="right")
        for i, (b, bw, p) in enumerate(
            zip(ans["association"], ans["bandwidth_hz"], ans["power_psd"])
        ):
            t.add_row(str(i), str(b), f"{bw / 1e6:.3f}", "inf" if p is None else f"{p:.4g}")
        out.print(t)


@app.command("check")
@handle_errors
def check(instance: InstanceArg, json_out: JsonOpt = False, method: MethodOpt = None,
          config: ConfigOpt = None, set_: SetOpt = None) -> None:
    """Validate slot(s) with Alg. 1: feasible allocation or (mode, culprit) diagnosis."""
    _run(instance, config, set_, json_out, False, method)


@app.command("oracle")
@handle_errors
def oracle_cmd(instance: InstanceArg, json_out: JsonOpt = False, config: ConfigOpt = None,
               set_: SetOpt = None) -> None:
    """Exhaustive search over all associations (small slots: I <= 8, B <= 4)."""
    _run(instance, config, set_, json_out, True, None)
