"""Ray-traced path-gain maps with Sionna RT's ``RadioMapSolver``, cached by content key.

One solver call traces every BS of the layout (one transmitter each, isotropic, vertically
polarised) onto a horizontal plane at the robots' antenna height with ``radio.cell_size_m`` cells
covering the scene footprint. The result is keyed by the twin hash + BS layout + solver parameters
(+ the sionna-rt version) and stored as ``<cache_dir>/<key>.npz``: the same key is never traced
twice.

Dr.Jit reads ``DRJIT_LIBLLVM_PATH`` and ``DRJIT_CACHE_DIR`` when it is first imported; LUCID takes
both from the config (``radio.llvm_path``, ``radio.drjit_cache_dir``) and sets them here, before the
import — lucid_core never reads the environment itself.
"""

from __future__ import annotations

import math
import os
import sys
import time
from pathlib import Path
from typing import Callable, Optional

import numpy as np

from lucid_core.errors import LucidInputError
from lucid_core.lake.hashing import content_hash
from lucid_core.radio.radio_map import RadioMap

_SOLVER_VERSION = 1  # bump when the tracing set-up below changes meaning


def setup_drjit(radio_cfg) -> None:
    """Point Dr.Jit at the configured LLVM library and kernel cache, then select the Mitsuba variant.

    Raises ``LucidInputError`` when the library is missing or Dr.Jit cannot use it.

    The one place ``lucid_core`` writes the environment: Dr.Jit reads its LLVM path and cache
    folder only from environment variables, at import time. The values come from ``cfg.radio``
    (never read from the environment here), so the config stays the single source.
    """
    variant = radio_cfg.variant
    if "drjit" not in sys.modules:
        if variant != "cuda_ad_mono_polarized":
            lib = Path(radio_cfg.llvm_path)
            if not lib.is_file():
                raise LucidInputError(
                    "radio.llvm_path",
                    f"{lib} not found: Sionna RT on the CPU needs LLVM (apt-get install libllvm19) "
                    "or set radio.llvm_path to an installed libLLVM.so",
                )
            os.environ["DRJIT_LIBLLVM_PATH"] = str(lib)
        Path(radio_cfg.drjit_cache_dir).mkdir(parents=True, exist_ok=True)
        os.environ["DRJIT_CACHE_DIR"] = str(Path(radio_cfg.drjit_cache_dir).resolve())
    import drjit as dr
    import mitsuba as mi

    if mi.variant() is not None and (variant == "auto" or mi.variant() == variant):
        return
    try:
        if variant == "auto":
            variant = "cuda_ad_mono_polarized" if dr.has_backend(dr.JitBackend.CUDA) else "llvm_ad_mono_polarized"
        if variant.startswith("llvm") and not dr.has_backend(dr.JitBackend.LLVM):
            raise LucidInputError(
                "radio.llvm_path",
                f"Dr.Jit has no usable LLVM backend (library {radio_cfg.llvm_path}); install libllvm19 "
                "(apt-get install libllvm19) and point radio.llvm_path at libLLVM.so",
            )
        mi.set_variant(variant)
    except (ImportError, AttributeError) as e:
        raise LucidInputError("radio.variant", f"cannot use Mitsuba variant '{variant}': {e}") from None


def import_sionna(radio_cfg):
    """``sionna.rt``, imported after ``setup_drjit``."""
    setup_drjit(radio_cfg)
    import sionna.rt as rt

    return rt


def radio_map_key(twin_id: str, bs_positions: np.ndarray, radio_cfg, *, z_m: float,
                  area: tuple[float, float, float, float]) -> str:
    """Content key of a radio-map set: twin hash + BS layout + every parameter that changes the map."""
    try:
        from importlib.metadata import version

        sionna_version = version("sionna-rt")
    except Exception:  # pragma: no cover - metadata missing in odd installs
        sionna_version = "unknown"
    params = {
        "frequency_hz": radio_cfg.frequency_hz, "cell_size_m": radio_cfg.cell_size_m, "z_m": float(z_m),
        "samples_per_tx": radio_cfg.samples_per_tx, "max_depth": radio_cfg.max_depth, "seed": radio_cfg.seed,
        "tx_power_dbm": radio_cfg.tx_power_dbm, "diffuse_reflection": radio_cfg.diffuse_reflection,
        "refraction": radio_cfg.refraction, "area": [float(a) for a in area],
    }
    if radio_cfg.diffraction:  # only when on: maps cached before the option existed keep their keys
        params["diffraction"] = True
    return content_hash({"twin": twin_id, "bs": np.asarray(bs_positions, np.float64), "params": params,
                         "sionna": sionna_version, "solver": _SOLVER_VERSION}, length=32)


def grid_area(bbox: np.ndarray, cell_size: float) -> tuple[float, float, float, float]:
    """(x0, y0, width, height) m of the map: the footprint, rounded out to whole cells."""
    bbox = np.asarray(bbox, dtype=np.float64)
    w = math.ceil((bbox[1, 0] - bbox[0, 0]) / cell_size - 1e-9) * cell_size
    h = math.ceil((bbox[1, 1] - bbox[0, 1]) / cell_size - 1e-9) * cell_size
    return float(bbox[0, 0]), float(bbox[0, 1]), float(max(w, cell_size)), float(max(h, cell_size))


def trace_radio_map(scene_xml: Path, bs_positions: np.ndarray, radio_cfg, *, bbox: np.ndarray, z_m: float,
                    seed: Optional[int] = None, samples_per_tx: Optional[int] = None) -> tuple[RadioMap, dict]:
    """Load the scene and trace one path-gain map per BS (no cache). Returns the map and timings
    ``{"load_s", "solve_s"}``: load = XML/PLY parse into Sionna; solve = solver until the path-gain
    tensor is materialised in numpy."""
    rt = import_sionna(radio_cfg)
    t0 = time.perf_counter()
    scene = rt.load_scene(str(scene_xml))
    scene.frequency = radio_cfg.frequency_hz
    scene.tx_array = rt.PlanarArray(num_rows=1, num_cols=1, pattern="iso", polarization="V")
    scene.rx_array = rt.PlanarArray(num_rows=1, num_cols=1, pattern="iso", polarization="V")
    for b, p in enumerate(np.asarray(bs_positions, dtype=np.float64)):
        scene.add(rt.Transmitter(f"bs{b}", position=[float(v) for v in p], power_dbm=radio_cfg.tx_power_dbm))
    t1 = time.perf_counter()
    x0, y0, w, h = grid_area(bbox, radio_cfg.cell_size_m)
    rm = rt.RadioMapSolver()(
        scene, center=[x0 + w / 2, y0 + h / 2, float(z_m)], orientation=[0.0, 0.0, 0.0], size=[w, h],
        cell_size=[radio_cfg.cell_size_m, radio_cfg.cell_size_m],
        samples_per_tx=int(samples_per_tx or radio_cfg.samples_per_tx), max_depth=radio_cfg.max_depth,
        los=True, specular_reflection=True, diffuse_reflection=radio_cfg.diffuse_reflection,
        refraction=radio_cfg.refraction,
        # A twin's meshes keep one vertex set per normal bin (decimate), so no two faces share a crease
        # edge and Sionna finds no wedges: its diffraction then needs the free-edge kind to act at all.
        diffraction=radio_cfg.diffraction, edge_diffraction=radio_cfg.diffraction,
        seed=int(radio_cfg.seed if seed is None else seed),
    )
    pg = np.array(rm.path_gain.numpy(), dtype=np.float32)  # [B, ny, nx], materialised
    t2 = time.perf_counter()
    centers = rm.cell_centers.numpy()
    cs = radio_cfg.cell_size_m
    out = RadioMap(path_gain=pg, x0=float(centers[0, 0, 0] - cs / 2), y0=float(centers[0, 0, 1] - cs / 2),
                   cell_size=cs, z_m=float(z_m), bs_positions=np.asarray(bs_positions, np.float64),
                   frequency_hz=radio_cfg.frequency_hz, tx_power_dbm=radio_cfg.tx_power_dbm)
    return out, {"load_s": t1 - t0, "solve_s": t2 - t1}


def solve_radio_maps(twin_dir: Path, bs_positions: np.ndarray, radio_cfg, *, cache_dir: Path, bbox: np.ndarray,
                     floor_z: float = 0.0, twin_id: Optional[str] = None,
                     progress: Optional[Callable[[str], None]] = None) -> RadioMap:
    """Path-gain maps [B, ny, nx] for the twin in ``twin_dir`` at ``floor_z + robot_antenna_height_m``.

    Cached under ``cache_dir/<key>.npz`` (key: twin hash + BS layout + solver parameters); a cache
    hit returns the stored map without importing Sionna.
    """
    from lucid_core.scene.mitsuba_export import twin_hash

    twin_dir = Path(twin_dir)
    twin_id = twin_id or twin_hash(twin_dir)
    z = float(floor_z) + radio_cfg.robot_antenna_height_m
    area = grid_area(bbox, radio_cfg.cell_size_m)
    key = radio_map_key(twin_id, bs_positions, radio_cfg, z_m=z, area=area)
    path = Path(cache_dir) / f"{key}.npz"
    if path.exists():
        if progress:
            progress(f"radio maps: cache hit {path.name}")
        return RadioMap.load(path)
    if progress:
        progress(f"radio maps: tracing {len(bs_positions)} BS, {radio_cfg.samples_per_tx:,} rays each")
    rm, timing = trace_radio_map(twin_dir / "scene.xml", bs_positions, radio_cfg, bbox=bbox, z_m=z)
    rm.key = key
    rm.meta = {"twin_id": twin_id, **timing, "samples_per_tx": radio_cfg.samples_per_tx,
               "max_depth": radio_cfg.max_depth, "seed": radio_cfg.seed}
    rm.save(path)
    return rm
