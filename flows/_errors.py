"""How a flow run fails on bad input: the one-line reason once at ERROR, the traceback at DEBUG.

Prefect's engine logs an exception raised by a flow body as "Encountered exception during
execution" with the full traceback at ERROR (twice in the UI for a subflow). A ``LucidInputError``
is the operator's mistake, not a bug: ``fails_cleanly`` catches it inside the run, logs
``FIELD: reason`` at ERROR and the traceback at DEBUG, and returns a ``Failed`` state carrying
the same message and the exception. Calling the flow still raises the ``LucidInputError``
(Prefect raises a failed state's exception), so ``lucid run`` prints ``error: FIELD: reason`` and
exits 2, and tests can ``pytest.raises`` it. Any other exception is a bug and keeps its traceback.
"""

from __future__ import annotations

import functools
from typing import Any, Callable, TypeVar

F = TypeVar("F", bound=Callable[..., Any])


def fails_cleanly(fn: F) -> F:
    """Wrap a flow body (below ``@flow``); signature and docstring stay the flow's."""

    @functools.wraps(fn)
    def wrapper(*args: Any, **kwargs: Any) -> Any:
        from lucid_core.errors import LucidInputError

        try:
            return fn(*args, **kwargs)
        except LucidInputError as e:
            from prefect import get_run_logger
            from prefect.states import Failed

            log = get_run_logger()
            log.error("%s", e)
            log.debug("traceback of the input error above", exc_info=True)
            return Failed(message=str(e), data=e)

    return wrapper  # type: ignore[return-value]
