"""One tag-cache rule: scene.tag_cache_dir, or <pipeline.data_dir>/cache/tags when it is empty;
`lucid scene tag` and `lucid scene convert` both follow it (so they share one cache)."""

from __future__ import annotations

import json

from typer.testing import CliRunner

from flows.cli.main import app
from lucid_core.config.loader import load_config
from lucid_core.scene.tagging import tag_cache_dir


def test_unset_tag_cache_dir_derives_from_data_dir(tmp_path):
    cfg = load_config(None, [f"pipeline.data_dir={tmp_path / 'd'}"])
    assert cfg.scene.tag_cache_dir == str(tmp_path / "d" / "cache" / "tags")  # derived when the config loads
    assert tag_cache_dir(cfg) == tmp_path / "d" / "cache" / "tags"
    cfg = load_config(None, [f"pipeline.data_dir={tmp_path / 'd'}", 'scene.tag_cache_dir=""'])  # empty = unset
    assert tag_cache_dir(cfg) == tmp_path / "d" / "cache" / "tags"
    cfg = load_config(None, [f"pipeline.data_dir={tmp_path / 'd'}", f"scene.tag_cache_dir={tmp_path / 'tc'}"])
    assert tag_cache_dir(cfg) == tmp_path / "tc"


def test_tag_and_convert_share_the_cache(tmp_path):
    from lucid_core.scene.generator import generate_warehouse

    generate_warehouse(tmp_path / "wh", size="small", seed=0)
    stage = str(tmp_path / "wh" / "warehouse.usda")
    sets = ["--set", f"pipeline.data_dir={tmp_path / 'data'}"]
    cache = tmp_path / "data" / "cache" / "tags"
    r = CliRunner().invoke(app, ["scene", "convert", stage, "--out", str(tmp_path / "twin"), "--retain", "0.5", *sets])
    assert r.exit_code == 0, r.output
    assert list(cache.glob("*.json"))  # convert wrote its tags under <data_dir>/cache/tags
    r = CliRunner().invoke(app, ["scene", "tag", stage, "--json", "--out", str(tmp_path / "tags.json"), *sets])
    assert r.exit_code == 0, r.output
    res = json.loads(r.stdout.strip().splitlines()[-1])
    # `scene tag` found every asset in the cache convert wrote: one cache, not two
    assert res["summary"]["cache_hits"] == len(res["assets"]) > 0
