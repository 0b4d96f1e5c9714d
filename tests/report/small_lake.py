"""The smallest real lake a report can show everything from: a generated small warehouse,
converted, ray-traced cheaply, two evaluated points (CBS, wireless CBS) and a one-seed design
comparison, all through the stage functions the CLI and the flows call."""

from __future__ import annotations

from pathlib import Path

# cheap ray tracing: the report is under test here, not the radio maps
CHEAP = ["radio.samples_per_tx=30000", "radio.max_depth=2", "nav.heightmap_cell_m=0.2", "scene.retain=0.3",
         "eval.plan_time_limit_s=5.0"]


# the embedded tagger's model costs ~25 s CPU on this scene; a person's overrides settle every
# asset before any backend runs (the report does not read materials)
TAGS = '"**/*rack*" = "metal"\n"*" = "concrete"\n'


def small_lake_config(root: Path):
    from lucid_core.config import load_config

    root.mkdir(parents=True, exist_ok=True)
    (root / "tags.toml").write_text(TAGS)
    return load_config(None, [f'pipeline.data_dir="{root / "data"}"', f'scene.tag_overrides="{root / "tags.toml"}"',
                              *CHEAP])


def fill_small_lake(root: Path):
    """generate -> convert -> build twin -> 2 evaluations -> 1-seed comparison at 2 rates, 4 robots.
    Returns (cfg, twin name)."""
    from lucid_core.eval.compare import run_comparison
    from lucid_core.lake import Lake
    from lucid_core.stages import build_twin, convert_scene, evaluate_point, generate_scene, register

    cfg = small_lake_config(root)
    lake = Lake.from_config(cfg)
    gen = generate_scene(cfg, root / "wh", size="small")
    conv = convert_scene(cfg, gen["stage"], root / "twin")
    register(lake, conv.rows)
    built = build_twin(cfg, lake, conv.twin_dir, twin_id=conv.twin_id, scene_id=conv.scene_id)
    register(lake, built.rows)
    rows = [evaluate_point(cfg, lake, built.radio_map_id, 4, 3.0, p, seed=0, source="test")["row"]
            for p in ("cbs", "wcbs")]
    register(lake, {"evaluations": rows})
    run_comparison(cfg, built.radio_map_id, ["separated", "lucid"], [4], [3.0, 6.0], 1)
    return cfg, conv.name
