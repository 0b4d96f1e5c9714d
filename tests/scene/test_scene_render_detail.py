"""The render-detail asset level (issue 18): the same solids, placements and radio geometry as the
base level, with the tessellation real render assets carry."""

from __future__ import annotations

import json

import numpy as np
import pytest
from typer.testing import CliRunner

from flows.cli.main import app
from lucid_core.errors import LucidInputError
from lucid_core.scene.generator import catalogue as C
from lucid_core.scene.generator import geometry as g
from lucid_core.scene.generator.detail import parse_detail

runner = CliRunner()


def _libraries(build):
    """(base, render) asset libraries built by ``build(rng)`` from the same seed."""
    out = []
    for render in (False, True):
        with g.render_detail(render):
            out.append(build(np.random.default_rng(0)))
    return out


def _compare(base, render) -> tuple[float, float]:
    """Worst relative bbox deviation (of the asset's extent) and worst relative area change."""
    wb = wa = 0.0
    assert [s.path for s in base.all] == [s.path for s in render.all]
    for a, b in zip(base.all, render.all):
        assert a.material == b.material
        ba, bb = a.mesh.bbox(), b.mesh.bbox()
        ext = np.maximum(ba[1] - ba[0], 1e-9)
        wb = max(wb, float((np.abs(bb - ba) / ext).max()))
        aa, ab = g.mesh_area(a.mesh), g.mesh_area(b.mesh)
        wa = max(wa, abs(ab - aa) / aa)
    return wb, wa


@pytest.mark.parametrize("size", ["small", "medium"])
def test_render_assets_keep_bbox_and_material_area(size):
    from lucid_core.scene.generator.layout import make_layout
    from lucid_core.scene.generator.warehouse import _geo

    geo = _geo(make_layout(size, None))
    base, render = _libraries(lambda rng: C.build_library(size, rng, geo))
    wb, wa = _compare(base, render)
    assert wb <= 0.01 and wa <= 0.01, (size, wb, wa)  # one asset file = one material
    tb = sum(s.mesh.n_triangles for s in base.all)
    tr = sum(s.mesh.n_triangles for s in render.all)
    assert tr > 2 * tb  # tessellation was added


def test_render_highbay_goods_keep_bbox_and_area():
    from lucid_core.scene.generator import highbay as H

    lay = H.make_highbay_layout("small", None)

    def build(rng):
        lib = C.build_library("small", rng, H._geo(lay))
        H._goods_library(lib, lay, rng, 0)
        return lib

    wb, wa = _compare(*_libraries(build))
    assert wb <= 0.01 and wa <= 0.01


def test_render_primitives_same_solid():
    # a chamfered box keeps its chamfer (same solid), a sharp box gets a bevel that costs <= 0.5 %
    lo, hi = (0.0, 0.0, 0.0), (1.2, 0.1, 0.022)
    base = g.chamfer_box(lo, hi, 0.004)
    with g.render_detail():
        r = g.chamfer_box(lo, hi, 0.004)
        sharp = g.box(lo, hi)
        cyl = g.cylinder((0, 0, 0), (0, 0, 0.9), 0.3, 24)
        prism = g.cylinder((0, 0, 0), (0, 0, 0.9), 0.3, 12)
    assert abs(g.mesh_area(r) - g.mesh_area(base)) < 1e-6 * g.mesh_area(base) + 1e-9
    assert np.allclose(r.bbox(), base.bbox(), atol=1e-6)
    plain = 2 * (1.2 * 0.1 + 0.1 * 0.022 + 0.022 * 1.2)
    assert 0.995 * plain <= g.mesh_area(sharp) < plain and np.allclose(sharp.bbox(), [lo, hi], atol=1e-6)
    assert r.n_triangles > base.n_triangles and sharp.n_triangles > 12
    b24, b12 = g.cylinder((0, 0, 0), (0, 0, 0.9), 0.3, 24), g.cylinder((0, 0, 0), (0, 0, 0.9), 0.3, 12)
    assert abs(g.mesh_area(cyl) / g.mesh_area(b24) - 1) < 0.01 and cyl.n_triangles >= 4 * b24.n_triangles
    assert abs(g.mesh_area(prism) / g.mesh_area(b12) - 1) < 1e-5  # a prism stays on its polygon
    # watertight: every edge of the render box is used by exactly two faces
    P = np.round(sharp.points.astype(np.float64), 6)
    _, vid = np.unique(P, axis=0, return_inverse=True)
    q = vid.reshape(-1)[sharp.indices].reshape(-1, 4)
    e = np.sort(np.concatenate([q[:, [0, 1]], q[:, [1, 2]], q[:, [2, 3]], q[:, [3, 0]]]), axis=1)
    e = e[e[:, 0] != e[:, 1]]  # quads collapsed to triangles at a bevel's end
    _, cnt = np.unique(e, axis=0, return_counts=True)
    assert (cnt == 2).all()


def test_same_seed_same_placements_and_more_faces(tmp_path):
    gts, stages = {}, {}
    for d in ("base", "render"):
        out = tmp_path / d
        res = runner.invoke(app, ["scene", "generate", "--out", str(out), "--size", "small", "--detail", d, "--json"])
        assert res.exit_code == 0, res.output
        gts[d] = json.loads((out / "ground_truth.json").read_text())
        stages[d] = (out / "warehouse.usda").read_text()
    assert gts["render"]["detail_level"] == "render" and gts["base"]["detail_level"] == "base"
    assert stages["base"] == stages["render"]  # same placements, same asset files referenced
    assert gts["base"]["placements"] == gts["render"]["placements"]
    assert gts["render"]["faces"] >= 3 * gts["base"]["faces"]


def test_parse_detail():
    assert parse_detail(None) == (None, False) and parse_detail("render") == (None, True)
    assert parse_detail(-1) == (None, False) and parse_detail(2) == (2, False) and parse_detail("base") == (None, False)
    with pytest.raises(LucidInputError) as e:
        parse_detail("fancy")
    assert e.value.field == "scene.detail"


def _one_line_error(res, field):
    assert res.exit_code == 2, res.output
    lines = [ln for ln in res.output.strip().splitlines() if ln.strip()]
    assert len(lines) == 1 and lines[0].startswith(f"error: {field}"), res.output


def test_bad_input_one_line_errors(tmp_path):
    _one_line_error(runner.invoke(app, ["scene", "generate", "--out", str(tmp_path / "a"), "--detail", "fancy"]),
                    "--detail")
    _one_line_error(runner.invoke(app, ["scene", "generate", "--out", str(tmp_path / "b"), "--set",
                                        "scene.detail=ultra"]), "scene.detail")
    assert not (tmp_path / "a").exists() and not (tmp_path / "b").exists()
    src = tmp_path / "s.usda"
    src.write_text('#usda 1.0\n(\n    upAxis = "Z"\n)\ndef Xform "World"\n{\n}\n')
    for r in ("0", "1.5", "-0.1"):
        _one_line_error(runner.invoke(app, ["scene", "convert", str(src), "--out", str(tmp_path / "t"), "--retain", r]),
                        "--retain")
    # a stage with nothing a tagger could give a material (no Mesh, no gprim)
    res = runner.invoke(app, ["scene", "convert", str(src), "--out", str(tmp_path / "t")])
    assert res.exit_code == 2 and len(res.output.strip().splitlines()) == 1 and "error:" in res.output, res.output


def test_no_taggable_material_one_line_error(tmp_path):
    # a mesh whose only possible tag names no ITU material the twin can use at the carrier
    src = tmp_path / "m.usda"
    src.write_text('#usda 1.0\n(\n    upAxis = "Z"\n    metersPerUnit = 1\n)\ndef Xform "World"\n{\n'
                   '    def Mesh "Teapot"\n    {\n        int[] faceVertexCounts = [3]\n'
                   '        int[] faceVertexIndices = [0, 1, 2]\n        point3f[] points = [(0, 0, 0), (1, 0, 0), (0, 1, 0)]\n'
                   '    }\n}\n')
    ov = tmp_path / "ov.toml"
    ov.write_text('"*" = "gold"\n')
    res = runner.invoke(app, ["scene", "convert", str(src), "--out", str(tmp_path / "t"), "--set",
                              f"scene.tag_overrides={ov}"])
    _one_line_error(res, "--overrides")
