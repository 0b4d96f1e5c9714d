"""Radio twin parameters: BS layout, carrier, Sionna RT radio-map solver. Metres, Hz, dBm."""

from typing import Optional

from pydantic import Field

from lucid_core.config.base import Section


class RadioConfig(Section):
    frequency_hz: float = Field(5.8e9, gt=0)
    bs_positions: list[list[float]] = Field(
        default_factory=list,
        # Kept a list, not Optional: an empty list of access points is no layout at all, so "empty =
        # choose one" cannot be confused with a real value, and TOML can write [] but not null.
        description="ceiling access points [[x, y, z], ...] in metres; empty (the default) = the scene's own "
                    "access points (report.json), else 4 laid out automatically",
    )
    bs_height_m: float = Field(4.0, gt=0)
    tx_power_dbm: float = 20.0
    robot_antenna_height_m: float = Field(0.5, gt=0)
    cell_size_m: float = Field(0.5, gt=0)
    samples_per_tx: int = Field(1_000_000, gt=0)
    max_depth: int = Field(3, ge=0)
    seed: int = 0
    gain_floor_db: float = Field(-150.0, description="path gain assigned to cells no ray reached, dB")
    llvm_path: str = Field(
        "/usr/lib/x86_64-linux-gnu/libLLVM.so.19.1",
        description="libLLVM that Dr.Jit's LLVM backend loads (set as DRJIT_LIBLLVM_PATH before import)",
    )
    drjit_cache_dir: Optional[str] = Field(None, description="Dr.Jit kernel cache (DRJIT_CACHE_DIR; unset: "
                                           "<pipeline.data_dir>/drjit_cache)")
    variant: str = Field(
        "llvm_ad_mono_polarized",
        description="Mitsuba variant; cuda_ad_mono_polarized on a GPU host, auto = CUDA if present else LLVM",
    )
    diffuse_reflection: bool = False
    diffraction: bool = Field(
        False,
        description="Sionna RT diffraction in the radio-map solver (wedges and free edges: a twin's faces "
                    "share no crease edges); fills geometric shadows, about 2-4x the solve time (docs/twin.md)",
    )
    refraction: bool = True
    cache_subdir: str = Field("radio_maps", description="radio-map cache folder under pipeline.data_dir")
