"""Stage 1: the procedural warehouse (``lucid scene generate``, the ``generate_scene`` flow)."""

from __future__ import annotations

from pathlib import Path
from typing import Any, Callable, Optional


def generate_scene(cfg: Any, out_dir: Path | str, *, size: Optional[str] = None, seed: Optional[int] = None,
                   profile: Optional[str] = None, layout: Any = None, detail: Any = None,
                   progress: Optional[Callable[[int, int], None]] = None, force: bool = False) -> dict:
    """Write ``out_dir/warehouse.usda``, its asset library and ``ground_truth.json``.

    Every argument left None comes from ``cfg.scene`` (profile, size, seed, layout, detail:
    ``"base"`` or ``"render"``, or a base level of detail 0-2; ``lucid_core.scene.generator.detail``). Returns the ground truth plus ``stage`` (the stage path),
    ``profile``, ``size`` and ``seed``. Raises ``LucidInputError`` for an unknown profile or a size
    the profile does not have (field ``--profile`` / ``--size`` when given, else the config key).
    """
    from lucid_core.errors import LucidInputError
    from lucid_core.scene.generator import STAGE_NAME, generate_warehouse, get_profile

    prof = get_profile(profile if profile is not None else cfg.scene.profile,
                       field="--profile" if profile is not None else "scene.profile")
    size = size or cfg.scene.size
    if size not in prof.sizes:
        raise LucidInputError("--size", f"profile {prof.name!r} has sizes {', '.join(prof.sizes)}, got {size!r}")
    seed = cfg.scene.seed if seed is None else int(seed)
    from lucid_core.scene.generator.detail import parse_detail

    parse_detail(detail if detail is not None else cfg.scene.detail,
                 field="--detail" if detail is not None else "scene.detail")
    detail = cfg.scene.detail if detail is None else detail
    gt = generate_warehouse(Path(out_dir), size=size, seed=seed,
                            layout=layout if layout is not None else cfg.scene.layout, progress=progress,
                            detail=detail, profile=prof.name, force=force)
    return {**gt, "stage": str(Path(out_dir) / STAGE_NAME), "profile": prof.name, "size": size, "seed": seed}
