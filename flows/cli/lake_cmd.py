"""``lucid lake count``: row counts and Delta versions of the lake's tables (a read-only probe
for cron jobs and scripts; it reads through ``lucid_core.lake`` like every other reader)."""

from __future__ import annotations

from typing import Annotated, Optional

import typer

from flows.cli.common import ConfigOpt, JsonOpt, SetOpt, handle_errors, load_cli_config, out, print_json

app = typer.Typer(help="the Delta Lake: read-only probes.", no_args_is_help=True)


@app.command("count")
@handle_errors
def count_cmd(
    tables: Annotated[Optional[list[str]], typer.Argument(help="tables (default: all)")] = None,
    config: ConfigOpt = None,
    set_: SetOpt = None,
    json_out: JsonOpt = False,
) -> None:
    """Rows and Delta version of each table (0 rows / no version for a table not written yet)."""
    from lucid_core.lake import TABLES, Lake

    cfg = load_cli_config(config, set_)
    lake = Lake.from_config(cfg)
    names = list(tables or TABLES)
    res = {t: {"rows": lake.count(t), "version": lake.version(t)} for t in names}
    if json_out:
        print_json(res)
        return
    for t, r in res.items():
        out.print(f"{t:<14} {r['rows']:>10,} rows  version {r['version'] if r['version'] is not None else '-'}",
                  highlight=False)
