"""``lucid report`` on a small real lake, rendered in headless Chromium (the Debian ``chromium``
package that scripts/install_system.sh installs): every image loads, every table has rows, the
console stays clean and the first screen is not blank. Issue 16, "Must show"."""

from __future__ import annotations

import io
import json
from pathlib import Path

import pytest
from typer.testing import CliRunner

from tests.report.small_lake import CHEAP, fill_small_lake

CHROMIUM = Path("/usr/bin/chromium")


@pytest.fixture(scope="module")
def built(tmp_path_factory):
    """The lake, one result file with a figure, and the report the CLI built from both."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from flows.cli.main import app
    from lucid_core.eval.results import write_result

    root = tmp_path_factory.mktemp("report")
    cfg, name = fill_small_lake(root)
    results = root / "results"
    fig, ax = plt.subplots(figsize=(3, 2), dpi=80)
    ax.plot([4, 8, 12], [1.0, 0.8, 0.5], "o-")
    results.mkdir()
    fig.savefig(results / "rescue_test.png")
    plt.close(fig)
    write_result("rescue_test", [{"robots": 4, "variant": "WCBS staged", "rescued": 1, "share": 0.5}],
                 title="rescue <b>test</b>", command="python benchmarks/rescue.py --results", out_dir=results,
                 figures=["rescue_test.png"], paper={"claim": "none"})
    out = root / "report"
    sets = [x for s in [f'pipeline.data_dir="{root / "data"}"', *CHEAP] for x in ("--set", s)]
    res = CliRunner().invoke(app, ["report", "--out", str(out), "--results", str(results), *sets])
    assert res.exit_code == 0, res.output
    assert res.output.strip().splitlines()[-1].endswith("index.html")
    return out, name


def test_report_holds_every_section_with_provenance(built):
    out, name = built
    manifest = json.loads((out / "report.json").read_text())
    by_key = {s["key"]: s for s in manifest["sections"]}
    html = (out / "index.html").read_text()
    # lake sections have content; the radio maps show both planners' trajectories
    assert by_key["twins"]["empty"] is None and name in html
    comp = [s for k, s in by_key.items() if k.startswith("comparison-")]
    assert len(comp) == 1 and comp[0]["empty"] is None and comp[0]["figures"]
    assert len(by_key["radio-maps"]["figures"]) == 2
    # no MLflow store in this lake: the section says so instead of disappearing
    assert "no MLflow store" in by_key["surrogate"]["empty"]
    # the one result file is shown (escaped), every missing expected one says why and how to fill it
    assert by_key["result-rescue-test"]["empty"] is None and "rescue &lt;b&gt;test&lt;/b&gt;" in html
    for key in ("result-phases", "result-surrogate-loto", "result-rrm-oracle", "result-intent-table1"):
        assert by_key[key]["empty"] and "fill it with" in by_key[key]["empty"], key
    for f in [f for s in manifest["sections"] for f in s["figures"]]:
        assert (out / f).is_file(), f


@pytest.mark.skipif(not CHROMIUM.is_file(), reason="/usr/bin/chromium is absent: run scripts/install_system.sh "
                                                     "(the Debian chromium package)")
def test_report_renders_in_headless_chromium(built):
    from PIL import Image
    from playwright.sync_api import sync_playwright

    out, _ = built
    errors: list[str] = []
    with sync_playwright() as p:
        browser = p.chromium.launch(executable_path=str(CHROMIUM), args=["--no-sandbox"], headless=True)
        try:
            page = browser.new_page(viewport={"width": 1280, "height": 800})
            page.on("console", lambda m: errors.append(f"console: {m.text}") if m.type == "error" else None)
            page.on("pageerror", lambda e: errors.append(f"pageerror: {e}"))
            page.goto((out / "index.html").resolve().as_uri(), wait_until="load")
            imgs = page.evaluate("""() => Array.from(document.images).map(i => (
                {src: i.getAttribute('src'), complete: i.complete, w: i.naturalWidth}))""")
            tables = page.evaluate("""() => Array.from(document.querySelectorAll('table')).map(t => (
                {caption: t.caption ? t.caption.textContent : '', rows: t.querySelectorAll('tbody tr').length}))""")
            shot = page.screenshot(full_page=False)
        finally:
            browser.close()
    assert len(imgs) >= 4, imgs  # comparison, 2 radio maps, the result file's figure
    assert all(i["complete"] and i["w"] > 0 for i in imgs), [i for i in imgs if not i["w"]]
    assert tables and all(t["rows"] > 0 for t in tables), [t for t in tables if not t["rows"]]
    assert not errors, errors
    im = Image.open(io.BytesIO(shot)).convert("RGB")
    assert im.size == (1280, 800)
    colours = im.getcolors(maxcolors=1 << 20)
    assert colours is not None and len(colours) > 50, "the first screen is (nearly) one colour"
    top = max(c for c, _ in colours)
    assert top < 0.97 * im.size[0] * im.size[1], "one colour covers the first screen"


@pytest.mark.slow
def test_report_flow_rebuilds_the_page_and_publishes_its_empty_sections(built, prefect_harness):
    import asyncio

    from prefect.client.orchestration import get_client
    from prefect.client.schemas.filters import ArtifactFilter, ArtifactFilterFlowRunId

    from flows.report import report

    out, _ = built
    root = out.parent
    # the manifest's date has one-second resolution: mark the old page instead, the rebuild replaces it
    (out / "index.html").write_text("stale page")
    sets = [f'pipeline.data_dir="{root / "data"}"', *CHEAP]
    state = report(out_dir=str(out), results_dir=str(root / "results"), sets=sets, return_state=True)
    res = state.result()
    manifest = json.loads((out / "report.json").read_text())
    assert res["index"] == str(out / "index.html") and manifest.get("lucid_report")
    assert "stale page" not in (out / "index.html").read_text()
    assert "FastConfigNet: the registered champion" in res["empty"]

    async def artifacts():
        async with get_client() as client:
            return await client.read_artifacts(artifact_filter=ArtifactFilter(
                flow_run_id=ArtifactFilterFlowRunId(any_=[state.state_details.flow_run_id])))

    md = [a.data for a in asyncio.run(artifacts()) if a.type == "markdown"]
    assert md and str(out / "index.html") in md[0] and "no MLflow store" in md[0]
