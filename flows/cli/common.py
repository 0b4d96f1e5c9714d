"""Options and error handling every ``lucid`` command shares.

Every command takes ``--config PATH`` and ``--set section.key=value`` (repeatable). Bad input
(``LucidInputError``, and Typer/click usage errors through ``OneLineGroup``) is printed as one line
``error: FIELD: reason`` on stderr and exits with code 2, never a traceback. "One line" holds
whatever the terminal width: the stderr console never wraps (``soft_wrap``), and ``print_error``
folds newlines and escapes control characters of the message.
"""

from __future__ import annotations

import functools
import json
import os
import sys
import unicodedata
from pathlib import Path
from typing import Annotated, Any, Callable, Optional, TypeVar

import typer
import typer.core
from rich.console import Console

from lucid_core.errors import LucidInputError

# soft_wrap: rich would otherwise wrap at 80 columns when stderr is not a terminal, breaking the
# one-line error promise (and every grep of the log)
console = Console(stderr=True, soft_wrap=True)
out = Console(soft_wrap=True)  # a piped stdout must not wrap ids and paths at 80 columns

#: an error line is cut here (a pasted megabyte must not come back as one)
MAX_ERROR_CHARS = 2000


def one_line(text: str, limit: int = MAX_ERROR_CHARS) -> str:
    """``text`` as one printable line: newlines and tabs become spaces, other control characters
    are escaped (no terminal escape sequences from user data), cut to ``limit`` characters."""
    parts = []
    for ch in str(text):
        if ch in "\r\n\t\v\f":
            parts.append(" ")
        elif unicodedata.category(ch) in ("Cc", "Cs") or ch in "\u2028\u2029\x85":
            parts.append(ch.encode("unicode_escape", "backslashreplace").decode("ascii"))
        else:
            parts.append(ch)
    line = "".join(parts).strip()
    return line if len(line) <= limit else line[: limit - 3] + "..."


def print_error(message: str) -> None:
    """Write ``error: <message>`` as exactly one line on stderr (plain text: no rich markup is
    parsed from user data, so a message holding ``[/]`` cannot crash the printer)."""
    stream = sys.stderr
    head = "error:"
    try:
        if stream.isatty() and "NO_COLOR" not in os.environ:
            head = "\x1b[1;31merror:\x1b[0m"  # the red of the old rich output, on terminals only
    except (AttributeError, ValueError):
        pass
    line = head + " " + one_line(message)
    try:
        stream.write(line + "\n")
        stream.flush()
    except (OSError, ValueError):  # stderr closed: nothing more we can say
        pass


def quote_request(text: str, limit: int = 200) -> str:
    """The first ``limit`` characters of a user's request, quoted for an error line."""
    t = one_line(text, limit=10 * limit)
    return repr(t[:limit] + ("..." if len(t) > limit or len(str(text)) > limit else ""))

ConfigOpt = Annotated[
    Optional[Path], typer.Option("--config", "-c", help="TOML config (default conf/lucid.toml)")
]
SetOpt = Annotated[
    Optional[list[str]],
    typer.Option("--set", "-s", help="override a config value: section.key=value (repeatable)"),
]
JsonOpt = Annotated[bool, typer.Option("--json", help="print machine-readable JSON on stdout")]
ForceOpt = Annotated[bool, typer.Option("--force", help="replace an existing non-empty output folder as a whole")]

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
            print_error(str(e))
            raise typer.Exit(2) from None
        except FileNotFoundError as e:
            print_error(f"file not found: {e.filename or e}")
            raise typer.Exit(2) from None
        except (IsADirectoryError, NotADirectoryError, PermissionError) as e:  # a bad path given as input
            print_error(f"cannot use {e.filename or ''}: {e.strerror or e}")
            raise typer.Exit(2) from None
        except UnicodeDecodeError as e:  # a binary file given where text is expected (readers that
            # know the path raise LucidInputError naming it; this is the last resort)
            print_error(f"input is not UTF-8 text ({e.reason} at byte {e.start})")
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


def _usage_error_types() -> tuple[type, ...]:
    """click's UsageError and the one of the click copy Typer vendors (they are distinct classes)."""
    import click

    types: list[type] = [click.UsageError]
    try:
        from typer._click import exceptions as vendored

        types.append(vendored.UsageError)
    except ImportError:  # a Typer that uses click itself
        pass
    return tuple(types)


def _is(e: Exception, name: str) -> bool:
    return any(c.__name__ == name for c in type(e).__mro__)


def usage_error_line(e: Exception) -> str:
    """``FIELD: reason`` for a click/Typer usage error (bad option value, missing or unknown option)."""
    hint = ""
    ctx = getattr(e, "ctx", None)
    if ctx is not None and getattr(ctx, "command_path", None):
        hint = f" (see `{ctx.command_path} --help`)"
    if _is(e, "NoSuchOption"):
        poss = list(getattr(e, "possibilities", None) or [])
        more = f"; did you mean {', '.join(poss)}?" if poss else ""
        return f"{e.option_name}: no such option{more}{hint}"
    param = getattr(e, "param", None)
    if param is not None:
        opts = list(getattr(param, "opts", None) or [])
        if getattr(param, "param_type_name", "") == "option" and opts:
            name = max(opts, key=len)
        else:
            name = (getattr(param, "human_readable_name", None) or param.name or "argument").upper()
        if _is(e, "MissingParameter"):
            return f"{name}: is required{hint}"
        return f"{name}: {e.message}{hint}"
    if _is(e, "MissingParameter"):
        return f"{getattr(e, 'param_hint', None) or 'argument'}: is required{hint}"
    msg = e.format_message()
    field = "COMMAND" if msg.startswith("No such command") else "usage"
    return f"{field}: {msg}{hint}"


class OneLineGroup(typer.core.TyperGroup):
    """The root command group: click usage errors (of the root or any subcommand) become
    ``error: FIELD: reason`` and exit 2; Typer's default is a multi-line rich box. ``--help``
    and a bare group still show the help."""

    @staticmethod
    def _one_line(e: Exception):
        if _is(e, "NoArgsIsHelpError"):
            return e
        print_error(usage_error_line(e))
        return typer.Exit(2)

    def make_context(self, *args, **kwargs):
        try:
            return super().make_context(*args, **kwargs)
        except _usage_error_types() as e:
            raise self._one_line(e) from None

    def invoke(self, ctx):
        try:
            return super().invoke(ctx)
        except _usage_error_types() as e:
            raise self._one_line(e) from None


def exec_server(cmd: list[str], env: Optional[dict[str, str]] = None) -> None:
    """Replace this process by the long-running server ``cmd`` (never returns).

    Exec, not a child process: a SIGTERM to the ``lucid`` command (a service manager, a test) then
    reaches the server itself; a child would be orphaned and keep its port. Output is flushed first
    so nothing printed before the exec is lost."""
    env = dict(os.environ if env is None else env)
    sys.stdout.flush()
    sys.stderr.flush()
    if Path(cmd[0]).is_absolute():
        os.execve(cmd[0], cmd, env)
    os.execvpe(cmd[0], cmd, env)
