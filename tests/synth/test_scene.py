"""Ground-truth self-consistency of fourrc.synth scenes (small clips, a few seconds in all)."""

from __future__ import annotations

import numpy as np
import pytest

from fourrc.synth import BACKGROUND, GROUND, generate_scene, geometry

T, H, W = 8, 48, 64


@pytest.fixture(scope="module")
def scene():
    return generate_scene(3, T, H, W)


def _project(scene, tgt, world):
    cam = geometry.transform_points(scene.extrinsics[tgt], world.reshape(-1, 3))
    uv = geometry.project(cam, scene.intrinsics[tgt])
    return cam[:, 2], np.floor(uv + 0.5).astype(np.int64)


@pytest.mark.parametrize("src,tgt", [(0, 1), (0, T - 1), (T - 1, 0), (3, 5)])
def test_reprojection_of_visible_points_lands_on_the_same_surface_point(scene, src, tgt):
    vis = scene.visibility(src, tgt)
    assert vis.mean() > 0.5  # not vacuous
    world = scene.positions(src, tgt, dtype=np.float64)
    z, pix = _project(scene, tgt, world[vis])
    u, v = pix[:, 0], pix[:, 1]
    assert ((u >= 0) & (u < W) & (v >= 0) & (v < H)).all()
    # same primitive and (within sub-pixel rounding) the same local point
    assert np.array_equal(scene.object_id[tgt][v, u], scene.object_id[src][vis])
    seen = scene.positions(tgt, tgt, dtype=np.float64)[v, u]  # what frame tgt sees there, at tgt
    dist = np.linalg.norm(seen - world[vis], axis=1)
    footprint = z / scene.intrinsics[tgt, 0, 0]  # metres per pixel at that depth
    assert np.median(dist / footprint) < 0.6
    local_dist = np.linalg.norm(scene.local[tgt][v, u] - scene.local[src][vis], axis=1)
    np.testing.assert_allclose(local_dist, dist, atol=1e-4)  # rigid: local distance == world distance
    # the depth test agrees with exact ray casting almost everywhere (differences: silhouettes)
    exact = scene.visibility(src, tgt, method="raycast")
    assert (exact == vis).mean() > 0.97
    assert (vis & ~exact).mean() < 0.01


def test_occlusions_are_detected(scene):
    """Some points that project inside the target image are occluded, and ray casting agrees."""
    src, tgt = 0, T - 1
    world = scene.positions(src, tgt, dtype=np.float64)
    z, pix = _project(scene, tgt, world)
    inside = (z > 0) & (pix[:, 0] >= 0) & (pix[:, 0] < W) & (pix[:, 1] >= 0) & (pix[:, 1] < H)
    vis = scene.visibility(src, tgt).reshape(-1)
    exact = scene.visibility(src, tgt, method="raycast").reshape(-1)
    occluded = inside & ~vis
    assert occluded.sum() > 20
    # most of them by exact ray casting too (the rest: the depth test's nearest pixel across a
    # silhouette); 0.66-0.94 over seeds 1-8 at this size, 0.66 for this one
    assert (~exact[occluded]).mean() > 0.6
    assert not (vis & ~inside).any()


def test_visibility_of_a_frame_in_itself_is_everywhere(scene):
    for t in (0, 4):
        assert scene.visibility(t, t).all()
        assert scene.visibility(t, t, method="raycast").all()


def test_depth_is_camera_z_of_positions_and_unprojects_to_them(scene):
    for t in range(T):
        p = scene.positions(t, t, dtype=np.float64)
        cam = geometry.transform_points(scene.extrinsics[t], p.reshape(-1, 3)).reshape(H, W, 3)
        np.testing.assert_allclose(cam[..., 2], scene.depth[t], rtol=1e-6)
        back = geometry.unproject_depth(scene.depth[t].astype(np.float64), scene.intrinsics[t], scene.extrinsics[t])
        np.testing.assert_allclose(back, p, atol=1e-5 * scene.depth[t].max())
    assert np.isfinite(scene.depth).all() and (scene.depth > 0).all()  # the room is closed


def test_static_scene_points_do_not_move():
    s = generate_scene(3, 5, 32, 40, static_objects=True)
    assert not np.allclose(s.extrinsics[0], s.extrinsics[-1])  # the camera still moves
    for src in (0, 2):
        ref = s.positions(src, src)
        for tgt in range(5):
            assert np.array_equal(s.positions(src, tgt), ref)
    assert not any(s.meta["moving"])


def test_static_camera_keeps_its_pose_while_objects_move():
    s = generate_scene(3, 5, 32, 40, static_camera=True)
    assert np.array_equal(s.extrinsics, np.broadcast_to(s.extrinsics[0], s.extrinsics.shape))
    assert np.abs(s.motion(0, 4)).max() > 0.05


def test_moving_object_moves_and_ground_does_not(scene):
    moving = [i for i, m in enumerate(scene.meta["moving"]) if m]
    assert moving and all(i >= 2 for i in moving)
    flow = np.linalg.norm(scene.motion(0, T - 1), axis=-1)
    ids = scene.object_id[0]
    seen_moving = [i for i in moving if (ids == i).sum() > 5]
    assert seen_moving
    for i in seen_moving:
        assert np.median(flow[ids == i]) > 1e-2
    assert np.array_equal(flow[(ids == GROUND) | (ids == BACKGROUND)], np.zeros(((ids <= 1).sum(),)))
    # the rendered pixels change where the moving object is
    assert np.abs(scene.rgb[0].astype(int) - scene.rgb[T - 1].astype(int)).mean() > 1


def test_deterministic_per_seed_and_prefix_stable():
    a = generate_scene(11, 4, 24, 32)
    b = generate_scene(11, 4, 24, 32)
    for k in ("rgb", "depth", "object_id", "local", "poses", "intrinsics", "extrinsics", "times"):
        assert np.array_equal(getattr(a, k), getattr(b, k)), k
    longer = generate_scene(11, 6, 24, 32)
    assert np.array_equal(longer.rgb[:4], a.rgb) and np.array_equal(longer.poses[:, :4], a.poses)
    other = generate_scene(12, 4, 24, 32)
    assert not np.array_equal(other.rgb, a.rgb)


def test_camera_conventions(scene):
    k = scene.intrinsics[0]
    assert k[0, 2] == W / 2 and k[1, 2] == H / 2 and k[0, 0] == k[1, 1]  # DA3's principal point
    fov = np.rad2deg(2 * np.arctan(0.5 * W / k[0, 0]))
    assert 45 <= fov <= 75
    np.testing.assert_allclose(scene.times, np.arange(T) / 12.0)
    # the camera looks roughly at the scene centre: it projects near the image centre, in front
    z, pix = _project(scene, 0, np.array([0.0, 0.0, 0.6]))
    assert z[0] > 0 and abs(pix[0, 0] - k[0, 2]) < W / 4 and abs(pix[0, 1] - k[1, 2]) < H / 4
    rot = scene.extrinsics[:, :3, :3]
    np.testing.assert_allclose(rot @ np.swapaxes(rot, 1, 2), np.broadcast_to(np.eye(3), rot.shape), atol=1e-12)


def test_tracks_sample_the_dense_ground_truth(scene):
    rng = np.random.default_rng(0)
    pix = np.stack([rng.integers(0, W, 30), rng.integers(0, H, 30)], axis=1)
    targets = [0, 2, 7]
    tr = scene.tracks(2, pix, targets)
    dense = scene.positions_multi(2, targets)
    assert tr.shape == (3, 30, 3)
    np.testing.assert_array_equal(tr, dense[:, pix[:, 1], pix[:, 0]])
    vis = scene.track_visibility(2, pix, targets)
    np.testing.assert_array_equal(vis, scene.visibility_multi(2, targets)[:, pix[:, 1], pix[:, 0]])
    with pytest.raises(ValueError):
        scene.tracks(0, np.array([[W + 3, 0]]), targets)


def test_frame_indices_are_checked_not_wrapped(scene):
    # numpy indexing would read frame T-1 for -1 (and a float index would be truncated)
    T = scene.num_frames
    for call in (
        lambda: scene.positions(-1, 0),
        lambda: scene.positions(0, -1),
        lambda: scene.positions_multi(0, [0, T]),
        lambda: scene.visibility(0, -2),
        lambda: scene.tracks(0, np.array([[1, 1]]), [-1]),
        lambda: scene.tracks(T, np.array([[1, 1]])),
        lambda: scene.track_visibility(0, np.array([[1, 1]]), [T]),
        lambda: scene.in_camera_frame(-1),
        lambda: scene.render(T),
    ):
        with pytest.raises(IndexError, match="out of range"):
            call()
    with pytest.raises(TypeError):
        scene.positions_multi(0, [0.5])
    with pytest.raises(TypeError):
        scene.positions(1.0, 0)
    assert scene.positions_multi(0, []).shape == (0, H, W, 3)
    np.testing.assert_array_equal(scene.positions(np.int64(1), np.int32(2)), scene.positions(1, 2))


def test_in_camera_frame_rebases_world_to_the_reference_camera(scene):
    ref = 3
    c = scene.in_camera_frame(ref)
    np.testing.assert_allclose(c.extrinsics[ref], np.eye(4)[:3], atol=1e-12)
    p_ref = c.positions(ref, ref, dtype=np.float64)
    np.testing.assert_allclose(p_ref[..., 2], scene.depth[ref], rtol=1e-6)
    # same physical motion, other coordinates: w' = E_ref w
    w = scene.positions(0, 5, dtype=np.float64)
    np.testing.assert_allclose(
        c.positions(0, 5, dtype=np.float64), geometry.transform_points(scene.extrinsics[ref], w), atol=1e-9
    )
    np.testing.assert_array_equal(c.visibility(0, 5), scene.visibility(0, 5))
    assert c.meta["world"] == "camera:3"


def test_rerender_reproduces_stored_frames(scene):
    rgb, depth, ids, local = scene.render(5)
    assert np.array_equal(rgb, scene.rgb[5]) and np.array_equal(depth, scene.depth[5])
    assert np.array_equal(ids, scene.object_id[5]) and np.array_equal(local, scene.local[5])


def test_options_are_validated():
    with pytest.raises(TypeError):
        generate_scene(0, 2, 16, 16, not_an_option=1)
    with pytest.raises(ValueError):
        generate_scene(0, 2, 16, 16, num_objects=9)
    s = generate_scene(0, 2, 16, 16, num_objects=1)
    assert s.num_objects == 3


def test_floor_pattern_retextures_only_the_floor():
    """``floor_pattern`` changes the floor's albedo and nothing else: same geometry, same other
    surfaces, and the default is the evaluation scenes' checker."""
    base = generate_scene(3, 2, 24, 32)
    assert np.array_equal(generate_scene(3, 2, 24, 32, floor_pattern="checker").rgb, base.rgb)
    noise = generate_scene(3, 2, 24, 32, floor_pattern="noise")
    for k in ("depth", "object_id", "local", "poses", "intrinsics", "extrinsics"):
        assert np.array_equal(getattr(noise, k), getattr(base, k)), k
    floor = base.object_id == GROUND
    assert floor.any() and not np.array_equal(noise.rgb[floor], base.rgb[floor])
    assert np.array_equal(noise.rgb[~floor], base.rgb[~floor])
    with pytest.raises(ValueError, match="floor_pattern"):
        generate_scene(3, 2, 24, 32, floor_pattern="marble")


def test_a_perfect_prediction_reproduces_the_gt_point_maps_through_the_models_geometry(scene):
    """The GT cameras, passed through the model's pose encoding and back, and the GT depth,
    unprojected as the geometry head does, give the GT world points: the synthetic K uses the
    principal point the model decodes (W/2, H/2).  With (W-1)/2 they missed by ~0.09 m."""
    import torch

    from fourrc.model import geometry as mg

    ext = torch.from_numpy(scene.extrinsics).float()
    K = torch.from_numpy(scene.intrinsics).float()
    enc = mg.extri_intri_to_pose_encoding(ext[None], K[None], (H, W))
    ext2, K2 = mg.pose_encoding_to_extri_intri(enc, (H, W))
    assert torch.allclose(K2[0], K, atol=1e-4) and torch.allclose(ext2[0], ext, atol=1e-4)
    pts = mg.unproject_depth(torch.from_numpy(scene.depth).float()[None], K2, ext2)[0].numpy()
    for t in (0, T - 1):
        gt = scene.positions(t, t)
        ok = np.isfinite(gt).all(-1)
        assert np.abs(pts[t][ok] - gt[ok]).max() < 1e-3


@pytest.mark.parametrize(
    "bad, says",
    [
        ({"fps": float("inf")}, "fps"),
        ({"fps": -12.0}, "fps"),
        ({"fps": 1e-320}, "fps"),
        ({"fov_range": (0.0, 0.0)}, "fov_range"),
        ({"fov_range": (180.0, 180.0)}, "fov_range"),
        ({"object_speed": float("nan")}, "object_speed"),
        ({"camera_speed": float("inf")}, "camera_speed"),
        ({"num_objects": 2.7}, "num_objects"),
        ({"ambient": 2.0}, "ambient"),
    ],
)
def test_bad_options_are_named(bad, says):
    """Each of these was a confusing error (NaN to integer, OverflowError), or rendered a scene
    with no finite depth, times running backwards, or a silently truncated object count."""
    with pytest.raises(ValueError, match=says):
        generate_scene(1, 2, 24, 32, **bad)


def test_an_odd_sized_scene_is_refused_by_save_before_anything_is_written(tmp_path):
    scene = generate_scene(1, 2, 25, 32)
    with pytest.raises(ValueError, match="even"):
        scene.save(tmp_path / "odd")
    assert not (tmp_path / "odd").exists()
