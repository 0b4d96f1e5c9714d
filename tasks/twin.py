"""Digital-twin tasks: radio maps (Sionna RT), nav graph and figures of a twin
(``lucid_core.stages.build_twin``), and the loader of a ``radio_maps`` row's ``Environment``.

Cache key of the build: the twin id (a content hash of its XML/PLY bytes), its folder and bounding
box, the BS layout (config, else the scene's own APs) and every ``radio`` and ``nav`` parameter.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any, Optional

from tasks._common import lake_of, lucid_task


def _twin_key(p: dict) -> Any:
    from lucid_core.radio.bs_layout import twin_access_points
    from lucid_core.scene.mitsuba_export import twin_bbox

    cfg = p["cfg"]
    # the scene's own APs (report.json) are used when radio.bs_positions is empty
    return [p["twin_id"], p["twin_uri"], twin_bbox(p["twin_uri"]).tolist(), cfg.radio, cfg.nav,
            twin_access_points(p["twin_uri"]), str(Path(cfg.pipeline.data_dir).resolve())]


@lucid_task(name="build-radio-maps-nav", key=_twin_key, retries=1, retry_delay_s=1.0)
def build_radio_maps(cfg: Any, twin_id: str, twin_uri: str, scene_id: Optional[str] = None) -> dict:
    """``lucid_core.stages.build_twin`` on the twin folder ``twin_uri``; returns the ``radio_maps``
    row (not yet committed).

    Retried once: Dr.Jit's first JIT compile can fail transiently when another process is writing
    the same kernel cache.
    """
    from lucid_core.stages.twin import build_twin

    return build_twin(cfg, lake_of(cfg), twin_uri, twin_id=twin_id, scene_id=scene_id).row


def radio_files_exist(row: dict) -> bool:
    """A cached build is valid only if its array files are still there."""
    return Path(row["tensor_uri"]).is_file() and Path(row["nav_graph_uri"]).is_file() \
        if "://" not in row["tensor_uri"] else True


def load_environment(cfg: Any, radio_map_id: str):
    """The ``Environment`` (NavGraph + SionnaChannel) of a radio map (a twin name, an id or a
    unique id prefix); cached per process (``lucid_core.eval.environment.cached_environment``).

    Raises ``LucidInputError`` for an unknown reference or files that do not match their hashes.
    """
    from lucid_core.eval.environment import cached_environment

    return cached_environment(cfg, lake_of(cfg), radio_map_id, field="radio_map_id")
