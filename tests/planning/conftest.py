"""Fixtures of the planning tests (helpers live in plan_check.py)."""

from pathlib import Path

import pytest

ASSETS = Path(__file__).parent / "assets"


@pytest.fixture(scope="session")
def assets() -> Path:
    return ASSETS
