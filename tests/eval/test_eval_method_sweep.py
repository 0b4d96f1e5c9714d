"""``method_sweep_bars`` / ``plot_method_sweep``: the grouped-bar figure of the runtime/QoS results."""

import numpy as np
import pytest

from lucid_core.eval.figures import method_sweep_bars, plot_method_sweep

ROWS = [
    {"method": "cbs", "robots": 8, "runtime_mean_ms": 12.0, "runtime_ci95_ms": 2.0},
    {"method": "cbs", "robots": 4, "runtime_mean_ms": 3.0, "runtime_ci95_ms": float("nan")},
    {"method": "wcbs", "robots": 4, "runtime_mean_ms": 900.0, "runtime_ci95_ms": 50.0},
    {"method": "wcbs", "robots": 8, "runtime_mean_ms": float("nan"), "runtime_ci95_ms": 1.0},
    {"method": "fcn", "robots": 12, "runtime_mean_ms": 20.0, "runtime_ci95_ms": 5.0},
]


def test_layout_groups_sorts_and_skips():
    xs, bars = method_sweep_bars(ROWS, "runtime_mean_ms", ci="runtime_ci95_ms")
    assert xs == [4, 8, 12]
    assert list(bars) == ["cbs", "wcbs", "fcn"]  # first-seen order, not alphabetical
    w = 0.8 / 3
    np.testing.assert_allclose(bars["cbs"]["pos"], [0 - w, 1 - w])  # sorted by robots, left slot
    np.testing.assert_allclose(bars["cbs"]["value"], [3.0, 12.0])
    np.testing.assert_allclose(bars["cbs"]["err"], [0.0, 2.0])  # NaN CI -> no whisker
    np.testing.assert_allclose(bars["wcbs"]["pos"], [0.0])  # the NaN value at 8 robots leaves a gap
    np.testing.assert_allclose(bars["fcn"]["pos"], [2 + w])


def test_layout_reads_csv_strings():
    rows = [{k: str(v) for k, v in r.items()} for r in ROWS]
    xs, bars = method_sweep_bars(rows, "runtime_mean_ms", ci="runtime_ci95_ms")
    assert xs == ["4", "8", "12"]  # numeric order, not "12" < "4"
    np.testing.assert_allclose(bars["wcbs"]["value"], [900.0])


def test_bad_rows_raise():
    with pytest.raises(ValueError, match="no rows"):
        method_sweep_bars([], "runtime_mean_ms")
    with pytest.raises(ValueError, match="rate_mean_mbps"):
        method_sweep_bars(ROWS, "rate_mean_mbps")


def test_plot_writes_a_drawn_png(tmp_path):
    import matplotlib.image as mpimg

    p = plot_method_sweep(tmp_path / "sub" / "rt.png", ROWS, "runtime_mean_ms", ci="runtime_ci95_ms",
                          log_y=True, labels={"fcn": "FastConfigNet"}, title="t")
    img = mpimg.imread(p)
    assert img.shape[0] > 100 and img.shape[1] > 100
    assert img[..., :3].std() > 0.05  # bars and text, not a blank canvas
    q = plot_method_sweep(tmp_path / "lin.png", [dict(r, runtime_mean_ms=1.0) for r in ROWS], "runtime_mean_ms")
    assert q.read_bytes() != p.read_bytes()  # other values, other picture
