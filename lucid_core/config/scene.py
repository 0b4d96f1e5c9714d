"""Scene generation, ingestion, tagging and decimation parameters."""

from typing import Annotated, Literal, Optional

from pydantic import Field, field_validator

from lucid_core.config.base import Section, none_for


class SceneConfig(Section):
    # a free string checked against the generator's registry when used (lucid_core.scene.generator
    # .profiles), so the config layer does not import the generator
    profile: str = Field("standard", description="generator profile: 'standard' (the original 8 m warehouse) or "
                         "'highbay' (10 m racks under a 12 m roof, fire wall, APs over the aisles; sizes small, medium)")
    size: Literal["small", "medium", "paper"] = Field("small", description="generated warehouse size")
    seed: int = 0
    # a free string checked by the generator's registry (lucid_core.scene.generator.detail), like profile
    detail: str = Field("base", description="generated assets' detail: 'base' (the radio geometry, the size's "
                        "own tessellation) or 'render' (the same solids with the render tessellation real assets "
                        "carry: rounded/chamfered edges, many-segment cylinders, subdivided panels); '0'-'2' = "
                        "an explicit base level of detail (tessellation, nail heads, bolts), '-1' = the size's own")

    @field_validator("detail", mode="before")
    @classmethod
    def _detail_text(cls, v):
        # earlier configs wrote the level of detail as an int (-1..2)
        return str(v) if isinstance(v, int) and not isinstance(v, bool) else v
    tagger: Literal["embedded", "vlm"] = "embedded"
    vlm_endpoint: str = Field("http://127.0.0.1:8000/v1", description="OpenAI-compatible base URL")
    vlm_model: str = "Qwen/Qwen2-VL-7B-Instruct"
    vlm_timeout_s: float = Field(30.0, gt=0)
    vlm_api_key: Annotated[Optional[str], none_for("")] = Field(
        None, description="API key of the VLM endpoint; None (unset; \"\" in an old file means the same) = none sent")
    low_confidence: float = Field(0.5, ge=0, le=1, description="tags below this confidence are flagged")
    layout: str = Field("rows", description="generator layout: 'rows', inline JSON or a JSON file of Layout overrides")
    tag_cache_dir: Optional[str] = Field(None, description="material-tag cache, keyed by asset content hash "
                                         "(unset: <pipeline.data_dir>/cache/tags)")
    vlm_max_transport_failures: int = Field(2, ge=1, description="consecutive timeouts/errors before the VLM endpoint counts as down")
    retain: float = Field(0.1, gt=0, le=1, description="decimation face ratio target")
    # Why a ceiling: on a coarse scene (the small generated warehouse: every face belongs to a box)
    # 10 % is only reachable with metre-sized voxels, which erase walls, boxes and pallets and leave
    # a twin of rack beams. 0.5 m = the radio map's cell: the decimation may drop detail below the
    # resolution the twin is sampled at, never above it.
    max_voxel_m: Annotated[Optional[float], none_for(0)] = Field(
        0.5, gt=0, description="largest voxel (m) the ratio search may use; None (--set scene.max_voxel_m=none, "
        "or 0 as old files wrote it) = no limit. A retain target that needs larger voxels is not met: the twin "
        "keeps this resolution and report.json says voxel_limited")
    normal_bins: int = Field(6, ge=1, description="normal quantisation bins per axis (cube-map faces x bins^2)")
    cluster_positions: Literal["quadric", "mean"] = Field(
        "quadric", description="where a merged vertex goes: 'quadric' = nearest the planes of its faces and "
                               "border edges (keeps corners and extents), 'mean' = the members' mean (shrinks parts)")
    # Why a pre-pass (a deviation from the paper's pure vertex clustering): render tessellation
    # (subdivided panels, rounded edges, 100-sided cylinders) carries no radio geometry, but a global
    # voxel can only remove it by being as large as the subdivision, which erases the small real
    # solids elsewhere. The pre-pass removes it first, losslessly up to lossless_error_m, and the
    # clustering then spends the budget (still output / input faces) on what is left.
    lossless_prepass: bool = Field(True, description="run the lossless pre-pass (coplanar and near-degenerate "
                                   "tessellation removed per mesh, open boundaries and materials kept) before the "
                                   "voxel clustering; retain stays output / input faces")
    lossless_error_m: float = Field(0.002, gt=0, le=0.01, description="largest surface deviation (m) a pre-pass "
                                    "collapse may cause (2 mm = λ/26 at 5.8 GHz; and 1 % of a thin part's thickness)")
    # ---- ingestion of third-party USD (issue 20)
    load_payloads: bool = Field(True, description="load payloads (USD's default); false = "
                                "InitialLoadSet.LoadNone, payload geometry left out (CLI --no-payloads)")
    allow_missing: bool = Field(False, description="a referenced/payloaded file that cannot be opened is an error; "
                                "true = warn, go on without it and record it (CLI --allow-missing)")
    time_code: str = Field("default", description="time at which transforms, points, visibility and instancer "
                           "arrays are read: 'default', 'earliest' or a number")
    purposes: list[Literal["default", "render", "proxy", "guide"]] = Field(
        ["default", "render"], min_length=1, description="computed purposes kept (guide and proxy are helpers "
                                                          "and stand-ins, not the render geometry)")
    gprim_edge_m: Annotated[Optional[float], none_for(0)] = Field(
        None, gt=0, description="longest chord (m) of a tessellated implicit gprim (Sphere, Cylinder, ...); "
        "None (unset; 0 in an old file means the same) = radio.cell_size_m")
    # Why 0.45: measured with the embedded tagger, the 36 assets of the small generated warehouse
    # (warehouse vocabulary) score 0.55-1.0, and objects outside it score 0.19-0.39 (chess pawn
    # 0.24, king 0.39, board 0.39, teapot 0.19, shader ball 0.20, cup 0.20; the issue saw chess
    # pieces at 0.18-0.27): the threshold sits in the gap. Below low_confidence (0.5), which only flags.
    tag_review_below: float = Field(0.45, ge=0, le=1, description="tags below this confidence are marked "
                                    "needs_review (lake, report.json, lucid scene tag)")
    tag_overrides: Annotated[Optional[str], none_for("")] = Field(
        None, description="TOML file of asset path or glob -> ITU material; wins over every tagger backend "
        "(CLI lucid scene tag --overrides); None (unset; \"\" in an old file means the same) = no overrides")
