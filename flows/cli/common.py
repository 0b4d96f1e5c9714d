"""Options and error handling every ``lucid`` command shares.

Every command takes ``--config PATH`` and ``--set section.key=value`` (repeatable). Bad input
(``LucidInputError``) is printed in one line and exits with code 2, never a traceback.
"""

from __future__ import annotations

import functools
import json
import os
import sys
from pathlib import Path
from typing import Annotated, Any, Callable, Optional, TypeVar

import typer
from rich.console import Console

from lucid_core.errors import LucidInputError

console = Console(stderr=True)
out = Console()

ConfigOpt = Annotated[
    Optional[Path], typer.Option("--config", "-c", help="TOML config (default conf/lucid.toml)")
]
SetOpt = Annotated[
    Optional[list[str]],
    typer.Option("--set", "-s", help="override a config value: section.key=value (repeatable)"),
]
JsonOpt = Annotated[bool, typer.Option("--json", help="print machine-readable JSON on stdout")]

F = TypeVar("F", bound=Callable[..., Any])

# Runtime defaults of the app shell (lucid_core never reads the environment itself).
RUNTIME_ENV = {
    "DO_NOT_TRACK": "true",
    "PREFECT_SERVER_ANALYTICS_ENABLED": "false",
    "MLFLOW_DISABLE_TELEMETRY": "true",
    "HF_HUB_OFFLINE": "1",
    "TRANSFORMERS_OFFLINE": "1",
    "TOKENIZERS_PARALLELISM": "false",
    "PREFECT_SERVER_EPHEMERAL_STARTUP_TIMEOUT_SECONDS": "60",
}


def set_runtime_env() -> None:
    """Telemetry off and offline model loading, unless the user set these already."""
    for k, v in RUNTIME_ENV.items():
        os.environ.setdefault(k, v)


def load_cli_config(config: Optional[Path], sets: Optional[list[str]]):
    """Load the effective ``LucidConfig`` for a command."""
    from lucid_core.config import load_config

    return load_config(config, sets or [])


def handle_errors(fn: F) -> F:
    """Turn ``LucidInputError`` (and missing files) into a one-line message and exit code 2."""

    @functools.wraps(fn)
    def wrapper(*args: Any, **kwargs: Any) -> Any:
        try:
            return fn(*args, **kwargs)
        except LucidInputError as e:
            console.print(f"[bold red]error:[/] {e}", highlight=False)
            raise typer.Exit(2) from None
        except FileNotFoundError as e:
            console.print(f"[bold red]error:[/] file not found: {e.filename or e}", highlight=False)
            raise typer.Exit(2) from None
        except (IsADirectoryError, NotADirectoryError, PermissionError) as e:  # a bad path given as input
            console.print(f"[bold red]error:[/] cannot read {e.filename or ''}: {e.strerror or e}", highlight=False)
            raise typer.Exit(2) from None
        except UnicodeDecodeError as e:  # a binary file given where text (JSON, .map, TOML) is expected
            console.print(f"[bold red]error:[/] input is not UTF-8 text ({e.reason} at byte {e.start})",
                          highlight=False)
            raise typer.Exit(2) from None

    return wrapper  # type: ignore[return-value]


def read_json_file(path: Path, field: str = "INPUT") -> Any:
    """Read JSON from ``path`` (``-`` = stdin); malformed JSON is a ``LucidInputError``."""
    try:
        text = sys.stdin.read() if str(path) == "-" else Path(path).read_text()
    except FileNotFoundError:
        raise LucidInputError(field, f"no such file: {path}") from None
    except (IsADirectoryError, PermissionError) as e:
        raise LucidInputError(field, f"cannot read {path}: {e.strerror}") from None
    except UnicodeDecodeError:
        raise LucidInputError(field, f"{path}: not UTF-8 text (expected JSON)") from None
    try:
        return json.loads(text)
    except json.JSONDecodeError as e:
        raise LucidInputError(field, f"{path}: invalid JSON at line {e.lineno}: {e.msg}") from None


def print_json(obj: Any) -> None:
    """Print ``obj`` as JSON on stdout (no rich markup, so it stays parseable)."""
    from lucid_core.lake import json_default

    sys.stdout.write(json.dumps(obj, indent=None, default=json_default) + "\n")
    sys.stdout.flush()
