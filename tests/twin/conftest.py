"""A small converted twin (synthetic warehouse, decimated to 30%, exported) shared by the twin tests."""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).parent))

from twin_meshgen import warehouse_chunks  # noqa: E402


@pytest.fixture(scope="session")
def twin_cfg(session_tmp):
    from lucid_core.config import load_config

    return load_config(None, [
        "radio.samples_per_tx=30000", "radio.max_depth=2", f"radio.drjit_cache_dir={session_tmp / 'drjit_cache'}",
        f"pipeline.data_dir={session_tmp / 'twin_data'}", "nav.heightmap_cell_m=0.2",
    ])


@pytest.fixture(scope="session")
def small_twin(session_tmp):
    """(twin folder, DecimationResult) of a 20 m x 12 m warehouse: concrete floor, metal racks, wood pallets."""
    from lucid_core.scene.decimate import decimate
    from lucid_core.scene.mitsuba_export import export_scene, write_report

    ch = warehouse_chunks(n_x=4, n_y=3, n=8)
    res = decimate(lambda: ch, retain=0.3)
    out = session_tmp / "small_twin"
    ex = export_scene(res.meshes, out)
    write_report(out, {"decimation": res.summary(), "export": ex.to_dict()})
    return out, res
