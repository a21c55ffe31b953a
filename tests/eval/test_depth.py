"""Video-depth metrics: the CUT3R alignments recover known scale / shift; masks; aggregation."""

from __future__ import annotations

import numpy as np
import pytest

from fourrc.eval import metrics as M
from fourrc.eval.depth import lower_median


def _gt(seed=0, shape=(3, 12, 16)):
    return np.random.default_rng(seed).uniform(1.0, 10.0, size=shape).astype(np.float32)


def test_scale_alignment_recovers_the_scale_robustly():
    gt = _gt()
    r = M.depth_metrics(gt / 2.5, gt, alignment="scale")
    assert r.protocol == "cut3r/scale"
    assert r.scale == pytest.approx(2.5, rel=1e-6) and r.abs_rel < 1e-6 and r.delta_1_25 == 1.0
    pred = gt / 2.5
    pred.reshape(-1)[::10] *= 5.0  # 10% gross outliers: L1 (Weiszfeld) ignores them
    r = M.depth_metrics(pred, gt, alignment="scale")
    assert r.scale == pytest.approx(2.5, rel=1e-2)  # 10 IRLS steps from the mean-ratio start
    assert r.delta_1_25 == pytest.approx(0.9, abs=0.01)
    l2 = np.sum(pred * gt) / np.sum(pred * pred)
    assert abs(l2 - 2.5) > 0.3


def test_scale_and_shift_by_adam_recovers_a_small_shift():
    gt = _gt(1)
    pred = (gt - 0.05) / 1.02
    r = M.depth_metrics(pred, gt, alignment="scale&shift")
    assert r.protocol == "cut3r/scale&shift"
    assert r.scale == pytest.approx(1.02, abs=3e-3) and r.shift == pytest.approx(0.05, abs=1.5e-2)
    assert r.abs_rel < 2e-3
    # the median-ratio start alone is worse: the optimisation did improve it
    assert M.depth_metrics(pred, gt, alignment="median").abs_rel > 2 * r.abs_rel


def test_median_metric_and_torch_median_semantics():
    assert lower_median(np.array([4.0, 1.0, 3.0, 2.0])) == 2.0  # torch.median: lower middle
    gt = _gt(2)
    r = M.depth_metrics(gt * 0.2, gt, alignment="median")
    assert r.protocol == "cut3r/median" and r.scale == pytest.approx(5.0, rel=1e-6) and r.abs_rel < 1e-6
    m = M.depth_metrics(gt * 1.1, gt, alignment="metric")
    assert m.protocol == "cut3r/metric" and m.scale == 1.0 and m.abs_rel == pytest.approx(0.1, rel=1e-5)
    assert m.delta_1_25 == 1.0 and m.rmse > 0


def test_valid_mask_clamp_and_clip():
    gt = _gt(3)
    gt[0, 0, :5] = 0.0  # invalid: no GT
    gt[1, 0, :7] = 80.0  # invalid: beyond max_depth
    pred = gt.copy()
    r = M.depth_metrics(pred, gt, alignment="metric", max_depth=70)
    assert r.valid_pixels == gt.size - 12 and r.abs_rel == 0.0
    bad = gt.copy()
    bad[2] = -1.0  # negative predictions: clamped to 1e-5 for the log and ratio metrics
    r = M.depth_metrics(bad, gt, alignment="metric", max_depth=70)
    assert np.isfinite(r.log_rmse) and r.delta_1_25 == pytest.approx((r.valid_pixels - 12 * 16) / r.valid_pixels)
    big = gt * 30.0
    clipped = M.depth_metrics(big, gt, alignment="metric", max_depth=70, post_clip_max=10.0)
    assert clipped.abs_rel < M.depth_metrics(big, gt, alignment="metric", max_depth=70).abs_rel
    extra = np.zeros(gt.shape, dtype=bool)
    extra[0] = True
    assert M.depth_metrics(pred, gt, alignment="metric", max_depth=70, mask=extra).valid_pixels == 12 * 16 - 5


def test_valid_pixel_weighted_aggregation():
    gt_a, gt_b = _gt(4, (1, 4, 4)), _gt(5, (2, 8, 8))
    a = M.depth_metrics(gt_a * 1.5, gt_a, alignment="metric")
    b = M.depth_metrics(gt_b, gt_b, alignment="metric")
    agg = M.aggregate_depth([a, b])
    assert agg["protocol"] == "cut3r/metric" and agg["valid_pixels"] == 16 + 128
    assert agg["abs_rel"] == pytest.approx(0.5 * 16 / 144)
    with pytest.raises(ValueError):
        M.aggregate_depth([a, M.depth_metrics(gt_a, gt_a, alignment="scale")])


def test_resize_to_gt_size():
    pred = np.ones((2, 6, 8), np.float32) * 3.0
    out = M.resize_depth_to(pred, (12, 16))
    assert out.shape == (2, 12, 16) and np.allclose(out, 3.0)
