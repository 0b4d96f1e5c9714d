"""``lucid config show``: print the effective configuration."""

from __future__ import annotations

import typer

from flows.cli.common import ConfigOpt, JsonOpt, SetOpt, handle_errors, load_cli_config, out, print_json

app = typer.Typer(help="Inspect the effective configuration.", no_args_is_help=True)


@app.command("show")
@handle_errors
def show(config: ConfigOpt = None, set_: SetOpt = None, as_json: JsonOpt = False) -> None:
    """Print the effective config (file + --set overrides), validated."""
    cfg = load_cli_config(config, set_)
    data = cfg.model_dump(mode="json")
    if as_json:
        print_json(data)
        return
    for section, values in data.items():
        out.print(f"[bold cyan][{section}][/]")
        for k, v in values.items():
            out.print(f"  {k} = {v!r}", highlight=False)
