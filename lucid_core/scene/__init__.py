"""SimBridge: USD warehouse scenes in, radio materials tagged, wireless-ready geometry out.

Import submodules directly for heavy parts (``usd_io`` needs usd-core, ``tagging`` the sentence
embedder); this package's namespace only re-exports the light types.
"""

from lucid_core.scene.types import (
    IngestedScene,
    MaterialTag,
    SceneAsset,
    SceneCounts,
    SkippedPrim,
    WorldMesh,
)

__all__ = ["IngestedScene", "MaterialTag", "SceneAsset", "SceneCounts", "SkippedPrim", "WorldMesh"]
