"""Options that every command reading a USD stage shares (``scene info|tag|convert``): payloads,
missing references, and the warning lines a command prints when it goes on without a file."""

from __future__ import annotations

import json
import sys
from pathlib import Path
from typing import Annotated, Optional

import typer

NoPayloadsOpt = Annotated[bool, typer.Option("--no-payloads", help="do not load payloads (InitialLoadSet.LoadNone; "
                                             "scene.load_payloads=false)")]
AllowMissingOpt = Annotated[bool, typer.Option("--allow-missing", help="a referenced file that is missing warns and "
                                               "is recorded instead of failing (scene.allow_missing=true)")]


def ingest_sets(sets: Optional[list[str]], no_payloads: bool, allow_missing: bool,
                overrides: Optional[Path] = None) -> list[str]:
    """``--set`` overrides equivalent to the shared flags (the flags win, being later)."""
    out = list(sets or [])
    if no_payloads:
        out.append("scene.load_payloads=false")
    if allow_missing:
        out.append("scene.allow_missing=true")
    if overrides is not None:
        out.append(f"scene.tag_overrides={json.dumps(str(overrides))}")
    return out


def warn_missing(scene) -> None:
    """One ``warning:`` line on stderr per referenced file the stage could not open."""
    for m in getattr(scene, "missing", []):
        print(f"warning: SRC: {m['prim']}: referenced file not found: {m['path']}; "
              f"going on without it ({m['arc']} recorded as missing)", file=sys.stderr)
