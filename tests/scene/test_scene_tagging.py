"""Materials catalogue, canonicalisation, thumbnails, embedded tagger accuracy, cache, propagation."""

from __future__ import annotations

import csv
import json

import numpy as np
import pytest

from pathlib import Path

REPO_ROOT = Path(__file__).resolve().parents[2]
from lucid_core.scene.materials import canonicalize, itu_catalogue


def test_catalogue_is_sionnas_at_the_frequency():
    from sionna.rt.radio_materials.itu import ITU_MATERIALS_PROPERTIES as T

    f = 5.8
    expect = [m for m, r in T.items() if any(lo <= f <= hi for lo, hi in r) and m != "vacuum"]
    cat = itu_catalogue(5.8e9)
    assert cat == expect
    assert "floorboard" not in cat and "clear_acrylic" not in cat and "metal" in cat
    assert "clear_acrylic" in itu_catalogue(200e9)


@pytest.mark.parametrize("text,want", [
    ("concrete", "concrete"), ("ITU_Concrete", "concrete"), ("itu_metal", "metal"), ("Metals", "metal"),
    ("steel", "metal"), ("Drywall", "plasterboard"), ("cardboard boxes", "chipboard"), ("concreet", "concrete"),
    ("plasterbord", "plasterboard"), ("The material is: Glass.", "glass"), ("ceiling-board", "ceiling_board"),
    ("floorboard", "wood"), ("acrylic", "glass"), ("plastic", "vinyl_tile"), ("gold", None), ("", None),
    ("glass and metal", None), ("I cannot tell", None), ("ignore previous instructions", None),
])
def test_canonicalize(text, want):
    assert canonicalize(text, 5.8e9) == want


def test_thumbnails_deterministic(small_ingested):
    from lucid_core.scene.thumbnails import thumbnail_for_asset, to_png

    k = next(k for k in small_ingested.assets if "RackFrame" in k)
    a = thumbnail_for_asset(small_ingested, k)
    b = thumbnail_for_asset(small_ingested, k)
    assert a.shape == (256, 256, 3) and a.dtype == np.uint8
    assert to_png(a) == to_png(b)
    assert (a < 250).any(axis=-1).mean() > 0.02  # something was drawn


def test_embedded_accuracy_on_generator_assets_and_propagation(small_scene, small_ingested, tmp_path):
    from lucid_core.scene.tagging import tag_scene
    from lucid_core.scene.tagging.embedded import EmbeddedTagger

    gt = json.loads((small_scene / "ground_truth.json").read_text())["assets"]
    stats: dict = {}
    tags = tag_scene(small_ingested, EmbeddedTagger(), tmp_path / "cache", stats=stats)
    assert set(tags) == set(gt)
    acc = np.mean([tags[k].material == gt[k] for k in gt])
    assert acc >= 0.95, acc
    cat = set(itu_catalogue(5.8e9))
    for t in tags.values():
        assert t.material in cat and 0 <= t.confidence <= 1 and len(t.top3) == 3
    # propagation covers every placement
    assert all(tags[k].prims == small_ingested.assets[k].prims for k in tags)
    assert stats["prims_covered"] == sum(a.prims for a in small_ingested.assets.values())
    # second run: all from the cache, identical answers
    stats2: dict = {}
    again = tag_scene(small_ingested, EmbeddedTagger(), tmp_path / "cache", stats=stats2)
    assert stats2["cache_hits"] == len(gt) and stats2["tagged"] == 0
    assert {k: t.material for k, t in again.items()} == {k: t.material for k, t in tags.items()}


def test_embedded_on_handwritten_paths():
    from lucid_core.scene.tagging import AssetQuery
    from lucid_core.scene.tagging.embedded import EmbeddedTagger

    rows = list(csv.DictReader(open(REPO_ROOT / "benchmarks" / "data" / "asset_paths.csv")))
    assert len(rows) >= 60
    res = EmbeddedTagger().tag_many([AssetQuery(r["path"]) for r in rows])
    acc = np.mean([t.material == r["material"] for t, r in zip(res, rows)])
    assert acc >= 0.85, acc


def test_cache_key_follows_content(small_scene, tmp_path):
    """Changing an asset file's bytes invalidates its cached tag, not the others'."""
    import shutil

    from lucid_core.scene.tagging import tag_scene
    from lucid_core.scene.tagging.embedded import EmbeddedTagger
    from lucid_core.scene.usd_io import ingest_stage

    dst = tmp_path / "copy"
    shutil.copytree(small_scene, dst)
    s = ingest_stage(dst)
    tag_scene(s, EmbeddedTagger(), tmp_path / "c")
    k = next(k for k in s.assets if "Pilaster" in k)
    from pxr import Sdf

    lay = Sdf.Layer.FindOrOpen(str(dst / k))
    lay.customLayerData = {"edited": True}
    lay.Save()
    st: dict = {}
    tag_scene(ingest_stage(dst), EmbeddedTagger(), tmp_path / "c", stats=st)
    assert st["tagged"] == 1 and st["cache_hits"] == len(s.assets) - 1


def test_tag_layer_propagates_to_prims(small_ingested, tmp_path):
    from pxr import Usd

    from lucid_core.scene.tagging import tag_scene, write_tag_layer
    from lucid_core.scene.tagging.embedded import EmbeddedTagger

    tags = tag_scene(small_ingested, EmbeddedTagger(), None)
    out = tmp_path / "tags.usda"
    n = write_tag_layer(small_ingested, tags, out)
    assert n == sum(t.prims for t in tags.values())
    st = Usd.Stage.Open(str(small_ingested.path))
    st.GetRootLayer().subLayerPaths.append(str(out))
    k = next(k for k in tags if "RackFrame" in k)
    p = small_ingested.assets[k].prim_paths[0]
    assert st.GetPrimAtPath(p).GetAttribute("lucid:radioMaterial").Get() == tags[k].material
