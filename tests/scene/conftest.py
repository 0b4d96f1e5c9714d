"""Shared fixtures of the scene tests: one small generated warehouse per session."""

from __future__ import annotations

from pathlib import Path

import pytest


@pytest.fixture(scope="session")
def small_scene(session_tmp) -> Path:
    from lucid_core.scene.generator import generate_warehouse

    out = Path(session_tmp) / "scene_small_seed0"
    if not (out / "warehouse.usda").exists():
        generate_warehouse(out, size="small", seed=0)
    return out


@pytest.fixture(scope="session")
def small_ingested(small_scene):
    from lucid_core.scene.usd_io import ingest_stage

    return ingest_stage(small_scene / "warehouse.usda")
