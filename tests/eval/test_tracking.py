"""WorldTrack and TAPVid-3D tracking metrics on hand-made cases."""

from __future__ import annotations

import numpy as np
import pytest

from fourrc.eval import metrics as M
from fourrc.eval.align import Sim3


def test_worldtrack_thresholds_are_fixed_and_inclusive():
    gt = np.zeros((1, 5, 3))
    pred = np.zeros((1, 5, 3))
    pred[0, :, 0] = [0.0, 0.25, 0.5, 1.0, 2.0]  # distances, exactly representable
    apd, epe, fractions, n = M.worldtrack_scores(pred, gt)
    assert fractions == {0.1: 0.2, 0.3: 0.4, 0.5: 0.6, 1.0: 0.8}  # 0.5 and 1.0 count (<=)
    assert apd == pytest.approx(0.5) and epe == pytest.approx(0.75) and n == 5


def _tracks(rng, t=6, n=40):
    base = rng.normal(size=(1, n, 3)) * 2 + [0, 0, 5]
    drift = np.cumsum(rng.normal(size=(t, n, 3)) * 0.05, axis=0)
    drift[:, : n // 2] = 0.0  # half the tracks are static
    return base + drift


def test_worldtrack_global_median_scale():
    gt = _tracks(np.random.default_rng(0))
    r = M.worldtrack_metrics(gt * 0.5, gt, alignment="global")
    assert r.protocol == "worldtrack/global-median"
    assert r.apd == 1.0 and r.epe < 1e-12 and r.num_points == gt.shape[0] * gt.shape[1]
    assert r.alignment["scale"] == pytest.approx(2.0)
    # a rotated prediction is not fixed by a scale: error remains, as the protocol intends
    rot = Sim3(1.0, np.array([[0.0, -1, 0], [1, 0, 0], [0, 0, 1]]), np.zeros(3))
    assert M.worldtrack_metrics(rot.apply(gt), gt, alignment="global").epe > 0.5


def test_worldtrack_sim3_closed_and_ransac_recover_the_frame():
    rng = np.random.default_rng(1)
    gt = _tracks(rng)
    q, _ = np.linalg.qr(rng.normal(size=(3, 3)))
    q *= np.sign(np.linalg.det(q))
    truth = Sim3(0.4, q, np.array([1.0, -2.0, 0.5]))
    pred = truth.apply(gt)  # pred = truth(gt)  ->  the alignment must invert it
    closed = M.worldtrack_metrics(pred, gt, alignment="sim3_closed")
    assert closed.protocol == "worldtrack/sim3-closed" and closed.epe < 1e-9 and closed.apd == 1.0
    assert closed.alignment["scale"] == pytest.approx(1 / 0.4)
    pred_out = pred.copy()
    pred_out[:, :4] += 3.0  # 4 wrong tracks
    ransac = M.worldtrack_metrics(pred_out, gt, alignment="sim3", seed=0)
    assert ransac.protocol == "worldtrack/sim3-ransac(seed=0)"
    assert ransac.alignment["seed"] == 0 and ransac.alignment["num_inliers"] == gt.shape[0] * (gt.shape[1] - 4)
    assert ransac.alignment["scale"] == pytest.approx(1 / 0.4, rel=1e-9)
    assert ransac.fractions[1.0] == pytest.approx(36 / 40)  # exactly the 36 good tracks are right
    assert M.worldtrack_metrics(pred_out, gt, alignment="sim3_closed").fractions[0.1] < 36 / 40


def test_worldtrack_dynamic_subset_and_per_traj():
    rng = np.random.default_rng(2)
    gt = _tracks(rng)
    mask = M.worldtrack_dynamic_mask(gt)
    assert not mask[:20].any() and mask[20:].all()
    pred = gt * 0.5
    pred[:, :20] = gt[:, :20] * 10.0  # static tracks badly scaled
    whole = M.worldtrack_metrics(pred, gt, alignment="global")
    dyn = M.worldtrack_metrics(pred, gt, alignment="global", subset="dynamic")
    assert dyn.protocol == "worldtrack/global-median/dynamic" and dyn.num_points == 6 * 20
    assert dyn.apd == 1.0 and whole.apd < 1.0
    per = M.worldtrack_metrics(pred, gt, alignment="per_traj")
    assert per.protocol == "worldtrack/per-traj-median" and per.apd == 1.0
    all_ = M.worldtrack_all(pred, gt, seed=0)
    assert set(all_) == {
        "worldtrack/global-median",
        "worldtrack/per-traj-median",
        "worldtrack/sim3-closed",
        "worldtrack/sim3-ransac(seed=0)",
        "worldtrack/global-median/dynamic",
        "worldtrack/sim3-closed/dynamic",
    }
    assert all(k == v.protocol for k, v in all_.items())


def test_worldtrack_skips_non_finite_predictions_and_aggregates_by_plain_mean():
    gt = _tracks(np.random.default_rng(3))
    pred = gt.copy()
    pred[0, 0] = np.nan
    r = M.worldtrack_metrics(pred, gt, alignment="sim3_closed")
    assert r.num_points == gt.shape[0] * gt.shape[1] - 1 and r.apd == 1.0
    a = M.worldtrack_metrics(gt, gt)
    b = M.worldtrack_metrics(gt * [1, 1, 2], gt)
    agg = M.mean_over_sequences([a, b])
    assert agg["protocol"] == "worldtrack/global-median"
    assert agg["apd"] == pytest.approx((a.apd + b.apd) / 2)
    with pytest.raises(ValueError):
        M.mean_over_sequences([a, M.worldtrack_metrics(gt, gt, alignment="sim3_closed")])


def _tapvid_case():
    """2 frames x 4 tracks at Z = 10 m, fx = fy = 256 at a 256-px short side: τ_δ = δ 10/256."""
    gt = np.zeros((2, 4, 3))
    gt[..., 2] = 10.0
    err = np.array([0.0, 0.05, 0.15625, 1.0])  # 0.15625 = exactly τ_4 -> not within (strict <)
    pred = gt.copy()
    pred[..., 0] += err
    vis = np.ones((2, 4), dtype=bool)
    vis[1, 3] = False
    return pred, gt, vis


def test_tapvid3d_depth_adaptive_thresholds_strict_and_visible_only():
    pred, gt, vis = _tapvid_case()
    r = M.tapvid3d_metrics(pred, gt, vis, np.array([256.0, 256.0, 127.5, 127.5]), (256, 256), scaling="none")
    assert r.protocol == "tapvid3d/none-depth-adaptive" and r.aj is None and r.oa is None
    # per δ: correct GT-visible points among the 7 visible ones
    # δ=1 τ=.039: err 0      -> 2 ;  δ=2 τ=.078: + .05 -> 4 ;  δ=4 τ=.156: 0.15625 not < τ -> 4
    # δ=8 τ=.3125: + .15625 -> 6  ;  δ=16 τ=.625: the 1.0 error is visible only at t=0 -> 6
    assert r.pts_within == {1: 2 / 7, 2: 4 / 7, 4: 4 / 7, 8: 6 / 7, 16: 6 / 7}
    assert r.apd == pytest.approx(np.mean([2, 4, 4, 6, 6]) / 7)
    # the thresholds refer to a 256-px short side: the same camera at 2x resolution gives the same
    r2 = M.tapvid3d_metrics(pred, gt, vis, np.array([512.0, 512.0, 319.5, 255.5]), (512, 640), scaling="none")
    assert r2.pts_within == r.pts_within
    fixed = M.tapvid3d_metrics(
        pred, gt, vis, np.eye(3) * 256, (256, 256), scaling="none", use_fixed_metric_threshold=True
    )
    assert fixed.protocol == "tapvid3d/none-fixed-metric" and fixed.pts_within[1] == 2 / 7


def test_tapvid3d_median_scaling_and_jaccard_occlusion_accuracy():
    pred, gt, vis = _tapvid_case()
    r = M.tapvid3d_metrics(pred / 3.0, gt, vis, np.eye(3) * 256, (256, 256))
    assert r.protocol == "tapvid3d/median-depth-adaptive"
    assert r.scale == pytest.approx(3.0, rel=1e-3)
    pred_vis = vis.copy()
    pred_vis[0, 0] = False  # a correct visible point predicted occluded (not a TP)
    pred_vis[1, 3] = True  # an occluded point predicted visible (an FP at every δ)
    r = M.tapvid3d_metrics(pred, gt, vis, np.eye(3) * 256, (256, 256), pred_visible=pred_vis, scaling="none")
    assert r.oa == pytest.approx(6 / 8)
    # δ=1: correct & pred-visible = {(1,0)} -> TP 1; FP = 1 (occluded) + not-within & pred-visible
    # (points with err .05, .15625, 1.0 at t=0 and err .05, .15625 at t=1) = 1 + 5 -> AJ 1 / (7 + 6)
    assert r.jaccard[1] == pytest.approx(1 / 13)
    # δ=16: within everywhere except err 1.0; TP = 5, FP = 1 (occluded (1,3)) + 1 (t=0 err 1.0)
    assert r.jaccard[16] == pytest.approx(5 / 9)
    assert r.aj == pytest.approx(np.mean(list(r.jaccard.values())))
    # APD ignores the predicted visibility
    assert r.pts_within == M.tapvid3d_metrics(pred, gt, vis, np.eye(3) * 256, (256, 256), scaling="none").pts_within


def test_worldtrack_query_sampling_and_frame0_rebase():
    pm = np.arange(2 * 4 * 6 * 3, dtype=np.float64).reshape(2, 4, 6, 3)  # T=2, h=4, w=6
    uv = np.array([[0.0, 0.0], [11.9, 7.9], [5.0, 3.0], [12.0, 0.0], [-0.5, 1.0]])  # GT image 8 x 12
    tracks, keep = M.worldtrack_sample_queries(pm, uv, (8, 12))
    assert keep.tolist() == [True, True, True, False, False]  # u = 6.0 and u < 0 are out of bounds
    np.testing.assert_array_equal(tracks, pm[:, [0, 3, 1], [0, 5, 2]])  # truncated, no interpolation
    # GT in frame-0 coordinates: a world point seen by two cameras maps to one frame-0 point
    from fourrc.synth import geometry

    w2c = np.stack(
        [geometry.look_at(np.array([5.0, 1, 2]), np.zeros(3)), geometry.look_at(np.array([-3.0, 4, 1]), np.zeros(3))]
    )
    world = np.array([[0.3, -0.2, 0.5], [1.0, 1.0, 0.0]])
    cam = np.stack([geometry.transform_points(e, world) for e in w2c])
    out = M.worldtrack_gt_in_frame0(cam, w2c)
    np.testing.assert_allclose(out[0], cam[0], atol=1e-12)
    np.testing.assert_allclose(out[1], cam[0], atol=1e-12)


def test_dense_tracking_on_a_synthetic_scene_end_to_end():
    """GT from fourrc.synth in the reference camera's frame, a prediction off by a similarity:
    the RANSAC Sim(3) protocol undoes it, the global median scale cannot undo the rotation."""
    from fourrc.synth import generate_scene

    scene = generate_scene(7, 6, 24, 32).in_camera_frame(0)
    gt = scene.positions_multi(3, range(6), dtype=np.float64).reshape(6, -1, 3)  # query = middle view
    rot = np.array([[np.cos(0.3), -np.sin(0.3), 0], [np.sin(0.3), np.cos(0.3), 0], [0, 0, 1]])
    pred = Sim3(0.5, rot, np.array([0.2, 0.0, -0.1])).apply(gt)
    r = M.worldtrack_metrics(pred, gt, alignment="sim3", seed=0)
    assert r.apd == 1.0 and r.epe < 1e-9
    assert M.worldtrack_metrics(pred, gt, alignment="global").apd < 0.9


def test_tapvid3d_median_scale_ignores_a_nan_prediction_as_tapnet_does():
    rng = np.random.default_rng(3)
    gt = rng.uniform(1.0, 3.0, size=(2, 3, 3))
    vis = np.ones((2, 3), bool)
    pred = 0.5 * gt
    pred[1, 2] = np.nan  # one point without a prediction: a miss, the scale of the others stands
    r = M.tapvid3d_metrics(pred, gt, vis, np.eye(3) * 256, (256, 256))
    norms = np.linalg.norm(gt, axis=-1), np.linalg.norm(pred, axis=-1)
    assert r.scale == pytest.approx(np.nanmedian(norms[0]) / np.nanmedian(norms[1]))  # tapnet's medians
    assert 0 < r.apd < 1 and np.isfinite(r.apd)  # the NaN point counts as a miss


def test_tapvid3d_per_trajectory_scaling_uses_each_query_frame():
    pred, gt, vis = _tapvid_case()
    pred = gt.copy()
    pred[:, 0] *= 0.5
    pred[:, 1] *= 4.0  # per-track depth scale errors that one global factor cannot fix
    per = M.tapvid3d_metrics(
        pred, gt, vis, np.eye(3) * 256, (256, 256), scaling="per_trajectory", query_frames=np.array([0, 1, 0, 0])
    )
    assert per.protocol == "tapvid3d/per-trajectory-depth-adaptive" and per.apd == 1.0
    np.testing.assert_allclose(per.scale, [2.0, 0.25, 1.0, 1.0])
    assert M.tapvid3d_metrics(pred, gt, vis, np.eye(3) * 256, (256, 256)).apd < 1.0
    with pytest.raises(ValueError):
        M.tapvid3d_metrics(pred, gt, vis, np.eye(3) * 256, (256, 256), scaling="per_trajectory")
