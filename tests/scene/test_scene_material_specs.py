"""The material registry (lucid_core.scene.material_specs) is the one place a material is described:
a record registered at run time is taggable by the rules, known to the embedding and colour
backends, and exported with its thickness, with no other edit."""

from __future__ import annotations

import re
from types import SimpleNamespace

import numpy as np
import pytest

from lucid_core.scene import material_specs as ms
from lucid_core.scene.materials import all_itu_materials, canonicalize, itu_catalogue
from lucid_core.scene.mitsuba_export import DEFAULT_THICKNESS_M, export_scene
from lucid_core.scene.tagging import embedded, rules
from lucid_core.scene.tagging.base import path_tokens


@pytest.fixture
def without_marble():
    """The registry without its marble record; the original is put back afterwards."""
    old = ms.unregister("marble")
    try:
        yield old
    finally:
        ms.register(old, replace=True)


def _tile_mesh():
    v = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0]], dtype=np.float64)
    return SimpleNamespace(vertices=v, faces=np.array([[0, 1, 2]]), normals=np.tile([[0, 0, 1.0]], (3, 1)))


def _xml_thickness(out, material):
    xml = export_scene({material: _tile_mesh()}, out).xml_path.read_text()
    return float(re.search(rf'id="itu_{material}">\s*<string[^>]*/>\s*<float name="thickness" value="([^"]+)"', xml)[1])


def test_every_record_is_a_sionna_material():
    ids = set(all_itu_materials())
    assert set(ms.MATERIALS) == ids  # one record per ITU material sionna-rt defines
    for s in ms.MATERIALS.values():
        assert s.fallback is None or s.fallback in ids
    assert "vacuum" not in itu_catalogue(5.8e9) and "vacuum" in ms.non_taggable()


def test_one_word_means_one_material():
    with pytest.raises(ValueError, match="steel"):
        ms.register(ms.MaterialSpec("marble", synonyms=("steel",)), replace=True)
    with pytest.raises(ValueError, match="already registered"):
        ms.register(ms.MaterialSpec("marble"))
    assert canonicalize("granite") == "marble"  # a refused record leaves the registry as it was


def test_a_registered_material_is_taggable_exportable_and_known_to_the_backends(without_marble, tmp_path):
    cands = itu_catalogue(5.8e9)
    digest_without = ms.digest()
    # without its record the material has no words, description, colour or thickness
    assert canonicalize("terrazzo") is None and canonicalize("granite") is None
    assert rules.keyword_scores(path_tokens("Floors/Terrazzo_Windowsill.usd"), cands)["marble"] == 0.0
    assert "terrazzo floor" not in embedded.description_texts(tuple(cands))[0]
    assert _xml_thickness(tmp_path / "a", "marble") == DEFAULT_THICKNESS_M

    ms.register(ms.MaterialSpec("marble", synonyms=("terrazzo", "granite"), keywords=("quartzite",),
                                keyword_weights={"quartzite": 2.0}, object_words=(("windowsill vanity_top", 1.1),),
                                descriptions=("terrazzo floor",), colour_prototypes=((0.1, 0.9, 0.1),),
                                thickness_m=0.042))
    assert ms.digest() != digest_without  # cached tags of the old rules are not reused
    # canonicaliser (VLM answers, overrides) and keyword rules of the embedded tagger
    assert canonicalize("Terrazzo tiles") == "marble" and canonicalize("granite") == "marble"
    k = rules.keyword_scores(path_tokens("Floors/Terrazzo_Windowsill.usd"), cands)
    assert k["marble"] == pytest.approx(1.0 * rules.MATERIAL_WORD + 1.3 * 1.1)  # material word + head noun
    assert rules.keyword_scores(path_tokens("Quartzite.usd"), cands)["marble"] == pytest.approx(2.0)
    assert rules.keyword_scores(path_tokens("Vanity_Top.usd"), cands)["marble"] == pytest.approx(1.3 * 1.1)
    # the embedding backend's descriptions and the colour backend's prototypes
    texts, owner = embedded.description_texts(tuple(cands))
    assert cands[owner[texts.index("terrazzo floor")]] == "marble"
    green = np.full((256, 256, 3), 255, np.uint8)  # white background, green object
    green[64:192, 64:192] = (25, 230, 25)
    term = embedded.EmbeddedTagger._image_term(green, cands)
    assert cands[int(np.argmax(term))] == "marble"
    # the exporter's slab thickness
    assert _xml_thickness(tmp_path / "b", "marble") == pytest.approx(0.042)
