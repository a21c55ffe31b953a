"""Camera-pose metrics (ATE / RPE after Sim(3) Umeyama on camera centres) on hand-made cases."""

from __future__ import annotations

import numpy as np
import pytest

from fourrc.eval import metrics as M
from fourrc.synth import generate_scene, geometry


def _rz(deg):
    return geometry.rotation_from_axis_angle(np.array([0.0, 0.0, np.deg2rad(deg)]))


def _traj(rng, n=30):
    rot = geometry.rotation_from_axis_angle(rng.normal(size=(n, 3)) * 0.3)
    pos = np.cumsum(rng.normal(size=(n, 3)), axis=0)
    return geometry.rigid(rot, pos)


def test_a_similarity_transformed_trajectory_has_zero_error():
    rng = np.random.default_rng(0)
    ref = _traj(rng)
    sim = M.Sim3(3.0, _rz(40), np.array([1.0, 2.0, 3.0]))
    est = ref.copy()
    est[:, :3, :3] = sim.rotation @ ref[:, :3, :3]
    est[:, :3, 3] = sim.apply(ref[:, :3, 3])
    r = M.pose_metrics(est, ref)
    assert r.protocol == "cut3r-evo/sim3-umeyama" and r.num_poses == 30
    assert r.ate < 1e-9 and r.rpe_trans < 1e-9 and r.rpe_rot < 1e-6
    assert r.alignment["scale"] == pytest.approx(1 / 3.0)
    # (3, 4) inputs and world-to-camera inputs give the same
    r34 = M.pose_metrics(est[:, :3], ref[:, :3])
    w2c = M.pose_metrics_w2c(np.linalg.inv(est), np.linalg.inv(ref)[:, :3])
    assert r34.ate == r.ate and w2c.ate < 1e-9


def test_rpe_by_hand():
    ref = np.broadcast_to(np.eye(4), (3, 4, 4)).copy()
    est = ref.copy()
    est[1, 0, 3] = 1.0  # pose 1 displaced by 1 m: both pairs (0,1), (1,2) see a 1 m error
    assert M.rpe(est, ref) == pytest.approx((1.0, 0.0))
    est = ref.copy()
    est[1, :3, :3] = _rz(10)
    t, r = M.rpe(est, ref)
    assert t == pytest.approx(0.0) and r == pytest.approx(10.0)
    est[2, :3, :3] = _rz(10)  # only pair (0,1) rotates now -> RMSE over 2 pairs
    assert M.rpe(est, ref)[1] == pytest.approx(np.sqrt(100 / 2))


def test_ate_is_rmse_of_centre_errors():
    ref = np.broadcast_to(np.eye(4), (4, 4, 4)).copy()
    est = ref.copy()
    est[:, 0, 3] = [3.0, 0.0, 0.0, 4.0]
    assert M.ate(est, ref) == pytest.approx(np.sqrt((9 + 16) / 4))


def test_rotation_angle_is_accurate_everywhere():
    for deg in (0.0, 1e-6, 0.5, 90.0, 179.999, 180.0):
        rot = geometry.rotation_from_axis_angle(np.array([[1.0, 2.0, 3.0]]) / np.sqrt(14) * np.deg2rad(deg))
        assert np.rad2deg(M.rotation_angle(rot))[0] == pytest.approx(deg, abs=1e-9)


def test_c2w_from_w2c_inverts():
    rng = np.random.default_rng(1)
    c2w = _traj(rng, 5)
    np.testing.assert_allclose(M.c2w_from_w2c(np.linalg.inv(c2w)[:, :3]), c2w, atol=1e-12)


def test_on_a_synthetic_camera_path_a_noisy_estimate_scores_its_noise():
    scene = generate_scene(1, 12, 16, 16, static_objects=True)
    ref = scene.cam_to_world()
    noisy = ref.copy()
    offsets = np.random.default_rng(2).normal(size=(12, 3)) * 0.01
    noisy[:, :3, 3] += offsets
    r = M.pose_metrics_w2c(geometry.invert_rigid(noisy), scene.extrinsics)
    assert 0.3 * 0.01 * np.sqrt(3) < r.ate <= np.sqrt(np.mean(np.sum(offsets**2, 1))) + 1e-12
    assert r.rpe_rot < 1e-6


def test_a_camera_on_a_straight_line_is_scored_where_evo_refuses():
    """Rank-1 covariance (collinear reference centres): evo's Umeyama raises, ours too by default;
    with allow_rank_one the numbers exist and do not depend on the estimate's rotation about that
    line (the part of the alignment the data cannot determine)."""
    rng = np.random.default_rng(4)
    n = 8
    ref = geometry.rigid(
        geometry.rotation_from_axis_angle(rng.normal(size=(n, 3)) * 0.05), np.outer(np.arange(n), [0.14, 0.02, 0.01])
    )  # a dolly along a line
    est = ref.copy()
    est[:, :3, 3] += rng.normal(size=(n, 3)) * 0.02
    with pytest.raises(ValueError, match="degenerate"):
        M.pose_metrics(est, ref)
    r = M.pose_metrics(est, ref, allow_rank_one=True)
    assert np.isfinite([r.ate, r.rpe_trans, r.rpe_rot]).all() and 0 < r.ate < 0.05
    # the same estimate seen from a rotated world (about any axis) scores the same
    rot = M.Sim3(1.0, geometry.rotation_from_axis_angle(np.array([0.3, -0.2, 0.5])), np.zeros(3))
    turned = est.copy()
    turned[:, :3, :3] = rot.rotation @ est[:, :3, :3]
    turned[:, :3, 3] = rot.apply(est[:, :3, 3])
    r2 = M.pose_metrics(turned, ref, allow_rank_one=True)
    assert r2.ate == pytest.approx(r.ate, rel=1e-6) and r2.rpe_trans == pytest.approx(r.rpe_trans, rel=1e-6)
    assert r2.rpe_rot == pytest.approx(r.rpe_rot, rel=1e-6)
    with pytest.raises(ValueError):  # a constant side stays undefined
        M.pose_metrics(np.repeat(est[:1], n, axis=0), ref, allow_rank_one=True)
