"""The few-shot figure: one bar per group and size, reference lines, a readable PNG."""

from __future__ import annotations

import matplotlib.image as mpimg

from lucid_core.eval.figures import plot_fewshot


def test_plot_fewshot_writes_a_png_with_gaps_for_missing_sizes(tmp_path):
    m = lambda a: {"accuracy": a, "f1": a - 0.01, "loss": 1 - a}  # noqa: E731
    groups = {"Radio map I": {0: m(0.97), 50: m(0.98), 200: m(0.99)}, "unseen twin A": {0: m(0.90), 500: m(0.99)}}
    p = plot_fewshot(tmp_path / "f.png", groups, reference={"paper": {"accuracy": 0.9905, "f1": 0.9822, "loss": 0.0415}},
                     title="t")
    img = mpimg.imread(p)
    assert img.shape[0] > 300 and img.shape[1] > 1000
    assert img[..., :3].std() > 0.05  # not a blank canvas
    assert p.stat().st_size < 300_000
