"""The operating state a request is read against: robot count, rate, scene.

"5 more robots" means state.robots + 5. After a search the state moves to the chosen point;
a scene change moves it to the new scene. STATE.json on the CLI holds these three keys.
"""

from __future__ import annotations

import math
from typing import Any

from pydantic import BaseModel, ConfigDict, Field, ValidationError

from lucid_core.errors import LucidInputError


class OperatingState(BaseModel):
    """Current operating point: ``robots`` active, ``rate_mbps`` per robot (Mbit/s), ``scene`` id."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    robots: int = Field(8, ge=0)
    rate_mbps: float = Field(6.0, ge=0)
    scene: str = Field("default", min_length=1, max_length=128)

    @classmethod
    def from_data(cls, data: Any, field: str = "state", index: int | None = None) -> "OperatingState":
        """Validate a STATE.json object; a bad one is a ``LucidInputError`` naming the key."""
        if not isinstance(data, dict):
            raise LucidInputError(field, f"expected an object with robots, rate_mbps, scene; got {type(data).__name__}", index)
        try:
            st = cls.model_validate(data)
        except ValidationError as e:
            first = e.errors()[0]
            loc = ".".join(str(x) for x in first["loc"])
            raise LucidInputError(f"{field}.{loc}" if loc else field, first["msg"], index) from None
        if not math.isfinite(st.rate_mbps):
            raise LucidInputError(f"{field}.rate_mbps", "must be finite", index)
        return st

    def moved(self, *, robots: int | None = None, rate_mbps: float | None = None,
              scene: str | None = None) -> "OperatingState":
        """A copy with the given fields replaced."""
        upd: dict[str, Any] = {}
        if robots is not None:
            upd["robots"] = int(robots)
        if rate_mbps is not None:
            upd["rate_mbps"] = float(rate_mbps)
        if scene is not None:
            upd["scene"] = scene
        return self.model_copy(update=upd)
