"""``lucid config show``: print the effective configuration."""

from __future__ import annotations

import typer
from rich.markup import escape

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
        _print_table(section, values)


def _print_table(name: str, values: dict) -> None:
    """One ``[name]`` table: its keys first, then its sub-tables (``[surrogate.train]``), as in TOML."""
    out.print(f"[bold cyan]{escape(f'[{name}]')}[/]")  # escaped: rich would take [name] for markup
    for k, v in values.items():
        if not isinstance(v, dict) or name == "pipeline":  # lake_storage_options is a value, not a table
            out.print(f"  {k} = {v!r}", highlight=False)
    for k, v in values.items():
        if isinstance(v, dict) and name != "pipeline":
            _print_table(f"{name}.{k}", v)
