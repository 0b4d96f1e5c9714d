"""How a flow run fails on bad input: the one-line reason once at ERROR, the traceback at DEBUG.

Prefect's engine logs an exception raised by a flow body as "Encountered exception during
execution" with the full traceback at ERROR (twice in the UI for a subflow). A ``LucidInputError``
is the operator's mistake, not a bug: ``fails_cleanly`` catches it inside the run, logs
``FIELD: reason`` at ERROR and the traceback at DEBUG, and returns a ``Failed`` state carrying
the same message and the exception. Calling the flow still raises the ``LucidInputError``
(Prefect raises a failed state's exception), so ``lucid run`` prints ``error: FIELD: reason`` and
exits 2, and tests can ``pytest.raises`` it. Any other exception is a bug and keeps its traceback.

A task that raises ``LucidInputError`` (e.g. an unknown radio map met inside ``evaluate-point``)
makes Prefect's task engine log "Task run failed with exception" with the traceback, and the
task's failed final state, at ERROR; the flow body then receives the same exception and reports
it once. ``InputErrorsToDebug``, a filter on Prefect's run loggers, moves those two engine records
to DEBUG and INFO. A logging filter is the supported hook here: Prefect has no setting for the
level of these records, and the filter only touches records of a ``LucidInputError``.
"""

from __future__ import annotations

import functools
import logging
from typing import Any, Callable, TypeVar

F = TypeVar("F", bound=Callable[..., Any])


class InputErrorsToDebug(logging.Filter):
    """Demote Prefect engine records of a ``LucidInputError``: traceback to DEBUG, state to INFO."""

    def filter(self, record: logging.LogRecord) -> bool:
        from lucid_core.errors import LucidInputError

        if record.levelno < logging.ERROR:
            return True
        exc = record.exc_info[1] if record.exc_info else None
        if isinstance(exc, LucidInputError):
            record.levelno, record.levelname = logging.DEBUG, "DEBUG"
        elif record.getMessage().startswith("Finished in state") and "LucidInputError" in record.getMessage():
            record.levelno, record.levelname = logging.INFO, "INFO"
        return True


def install_log_filter() -> None:
    """Add ``InputErrorsToDebug`` to Prefect's flow- and task-run loggers (once per process)."""
    for name in ("prefect.task_runs", "prefect.flow_runs"):
        lg = logging.getLogger(name)
        if not any(isinstance(f, InputErrorsToDebug) for f in lg.filters):
            lg.addFilter(InputErrorsToDebug())


def fails_cleanly(fn: F) -> F:
    """Wrap a flow body (below ``@flow``); signature and docstring stay the flow's."""

    install_log_filter()

    @functools.wraps(fn)
    def wrapper(*args: Any, **kwargs: Any) -> Any:
        from lucid_core.errors import LucidInputError

        install_log_filter()  # idempotent; also covers loggers Prefect set up after this module was imported
        try:
            return fn(*args, **kwargs)
        except LucidInputError as e:
            from prefect import get_run_logger
            from prefect.states import Failed

            log = get_run_logger()
            log.error("%s", e)
            log.debug("traceback of the input error above", exc_info=True)
            return Failed(message=str(e), data=e)

    # Prefect builds the run form's model from the wrapper's annotations; under ``from __future__
    # import annotations`` they are strings, which pydantic would resolve in *this* module's
    # globals (no ``Annotated``, no ``Field``). Resolve them where the flow was written.
    import inspect
    import typing

    wrapper.__annotations__ = typing.get_type_hints(fn, include_extras=True)
    wrapper.__signature__ = inspect.signature(fn, eval_str=True)  # type: ignore[attr-defined]
    return wrapper  # type: ignore[return-value]
