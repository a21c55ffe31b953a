"""fourrc.model.geometry: rotations, pose encoding, SE(3), unprojection, ray-pose recovery."""

from __future__ import annotations

import math

import pytest
import torch

from fourrc.model import geometry as G

torch.set_num_threads(2)


def _random_rotations(n: int, gen: torch.Generator) -> torch.Tensor:
    q = torch.randn(n, 4, generator=gen, dtype=torch.float64)
    return G.quat_to_mat(q / q.norm(dim=-1, keepdim=True))


def _random_w2c(n: int, gen: torch.Generator) -> torch.Tensor:
    R = _random_rotations(n, gen)
    t = torch.randn(n, 3, 1, generator=gen, dtype=torch.float64)
    return torch.cat([R, t], dim=-1)


# ---------------------------------------------------------------------------------- rotations


def test_quat_to_mat_is_a_rotation_and_matches_axis_angle():
    # 90 degrees about z, scalar last; q scaled by 3 must give the same matrix (2/|q|^2 normalisation).
    s = math.sqrt(0.5)
    q = torch.tensor([0.0, 0.0, s, s], dtype=torch.float64) * 3.0
    R = G.quat_to_mat(q)
    expected = torch.tensor([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]], dtype=torch.float64)
    torch.testing.assert_close(R, expected, atol=1e-12, rtol=0)


def test_mat_to_quat_round_trip_including_near_180_degrees():
    gen = torch.Generator().manual_seed(1)
    R = _random_rotations(64, gen)
    # Rotations by ~180 degrees (w ~ 0) exercise the non-r candidates of mat_to_quat.
    axes = torch.nn.functional.normalize(torch.randn(8, 3, generator=gen, dtype=torch.float64), dim=-1)
    q180 = torch.cat([axes, torch.full((8, 1), 1e-9, dtype=torch.float64)], dim=-1)
    R = torch.cat([R, G.quat_to_mat(q180)])
    q = G.mat_to_quat(R)
    assert (q[..., 3] >= 0).all()
    torch.testing.assert_close(q.norm(dim=-1), torch.ones(len(q), dtype=torch.float64), atol=1e-9, rtol=0)
    torch.testing.assert_close(G.quat_to_mat(q), R, atol=1e-9, rtol=0)


# ---------------------------------------------------------------------------------- SE(3)


def test_invert_and_compose_se3():
    gen = torch.Generator().manual_seed(2)
    T = _random_w2c(5, gen)
    eye = torch.eye(4, dtype=torch.float64)[:3].expand(5, 3, 4)
    torch.testing.assert_close(G.compose_se3(T, G.invert_se3(T)), eye, atol=1e-12, rtol=0)
    torch.testing.assert_close(G.compose_se3(G.invert_se3(T), T), eye, atol=1e-12, rtol=0)
    T4 = G.as_homogeneous(T)
    assert T4.shape == (5, 4, 4)
    torch.testing.assert_close(G.invert_se3(T4), torch.linalg.inv(T4), atol=1e-12, rtol=0)
    # compose applies the right operand first
    p = torch.randn(5, 3, 1, generator=gen, dtype=torch.float64)
    A, B = T, _random_w2c(5, gen)
    AB = G.compose_se3(A, B)
    lhs = AB[..., :3] @ p + AB[..., 3:]
    rhs = A[..., :3] @ (B[..., :3] @ p + B[..., 3:]) + A[..., 3:]
    torch.testing.assert_close(lhs, rhs, atol=1e-12, rtol=0)


# ---------------------------------------------------------------------------------- pose encoding


def test_known_pose_encoding_decodes_to_hand_computed_w2c_and_K():
    s = math.sqrt(0.5)
    # c2w: rotation 90 deg about z, camera centre (1, 2, 3); fov_h = 2 atan(0.5), fov_w = pi/2.
    enc = torch.tensor([[1.0, 2.0, 3.0, 0.0, 0.0, s, s, 2 * math.atan(0.5), math.pi / 2]], dtype=torch.float64)
    H, W = 28, 42
    w2c, K = G.pose_encoding_to_extri_intri(enc, (H, W))
    # w2c = [R^T | -R^T t] with R^T = [[0, 1, 0], [-1, 0, 0], [0, 0, 1]]
    expected_w2c = torch.tensor(
        [[[0.0, 1.0, 0.0, -2.0], [-1.0, 0.0, 0.0, 1.0], [0.0, 0.0, 1.0, -3.0]]], dtype=torch.float64
    )
    # fy = (28/2)/tan(atan(0.5)) = 28, fx = (42/2)/tan(pi/4) = 21, principal point (W/2, H/2)
    expected_K = torch.tensor([[[21.0, 0.0, 21.0], [0.0, 28.0, 14.0], [0.0, 0.0, 1.0]]], dtype=torch.float64)
    torch.testing.assert_close(w2c, expected_w2c, atol=1e-12, rtol=0)
    torch.testing.assert_close(K, expected_K, atol=1e-12, rtol=0)
    # The camera centre maps to the camera origin.
    centre = torch.tensor([1.0, 2.0, 3.0], dtype=torch.float64)
    torch.testing.assert_close(
        w2c[0, :, :3] @ centre + w2c[0, :, 3], torch.zeros(3, dtype=torch.float64), atol=1e-12, rtol=0
    )


def test_pose_encoding_round_trips_are_identity():
    gen = torch.Generator().manual_seed(3)
    n, H, W = 16, 98, 140
    q = torch.nn.functional.normalize(torch.randn(n, 4, generator=gen, dtype=torch.float64), dim=-1)
    q = torch.where(q[:, 3:] < 0, -q, q)
    t = torch.randn(n, 3, generator=gen, dtype=torch.float64)
    fov = 0.3 + 2.0 * torch.rand(n, 2, generator=gen, dtype=torch.float64)
    enc = torch.cat([t, q, fov], dim=-1).reshape(2, 8, 9)  # extra leading dims are supported
    w2c, K = G.pose_encoding_to_extri_intri(enc, (H, W))
    assert w2c.shape == (2, 8, 3, 4) and K.shape == (2, 8, 3, 3)
    enc2 = G.extri_intri_to_pose_encoding(w2c, K, (H, W))
    torch.testing.assert_close(enc2.double(), enc, atol=1e-5, rtol=0)
    # and the other way round, for cameras with a centred principal point; 4x4 extrinsics accepted
    w2c2, K2 = G.pose_encoding_to_extri_intri(G.extri_intri_to_pose_encoding(G.as_homogeneous(w2c), K, (H, W)), (H, W))
    torch.testing.assert_close(w2c2.double(), w2c, atol=1e-5, rtol=0)
    torch.testing.assert_close(K2.double(), K, atol=1e-3, rtol=1e-6)


def test_extri_intri_to_pose_encoding_uses_the_c2w_pose():
    # Identity rotation, camera centre c: the w2c translation is -c, and the encoding stores +c.
    c = torch.tensor([0.5, -1.0, 2.0])
    w2c = torch.cat([torch.eye(3), -c[:, None]], dim=-1)[None]
    K = G.make_intrinsics(torch.tensor([50.0]), torch.tensor([60.0]), torch.tensor(32.0), torch.tensor(24.0))
    enc = G.extri_intri_to_pose_encoding(w2c, K, (48, 64))
    torch.testing.assert_close(enc[0, :3], c)
    torch.testing.assert_close(enc[0, 3:7], torch.tensor([0.0, 0.0, 0.0, 1.0]))
    torch.testing.assert_close(enc[0, 7], torch.tensor(2 * math.atan(24 / 60)))
    torch.testing.assert_close(enc[0, 8], torch.tensor(2 * math.atan(32 / 50)))


# ---------------------------------------------------------------------------------- unprojection


def test_unprojection_projects_back_to_integer_pixels_with_the_depth():
    gen = torch.Generator().manual_seed(4)
    B, H, W = 3, 7, 11
    depth = 0.5 + torch.rand(B, H, W, generator=gen, dtype=torch.float64) * 4
    fx = 20 + 10 * torch.rand(B, generator=gen, dtype=torch.float64)
    fy = 20 + 10 * torch.rand(B, generator=gen, dtype=torch.float64)
    K = G.make_intrinsics(
        fx, fy, torch.full((B,), 5.3, dtype=torch.float64), torch.full((B,), 3.1, dtype=torch.float64)
    )
    K[:, 0, 1] = 0.7  # skew is handled too
    w2c = _random_w2c(B, gen)
    pts = G.unproject_depth(depth, K, w2c)
    assert pts.shape == (B, H, W, 3)
    uv, z = G.project_points(pts, K, w2c)
    vv, uu = torch.meshgrid(torch.arange(H, dtype=torch.float64), torch.arange(W, dtype=torch.float64), indexing="ij")
    torch.testing.assert_close(uv, torch.stack([uu, vv], -1).expand(B, H, W, 2), atol=1e-9, rtol=0)
    torch.testing.assert_close(z, depth, atol=1e-9, rtol=0)


def test_unprojection_hand_computed_point():
    # identity camera: pixel (u, v) = (3, 1) at depth 2 with f = 10, c = (2, 2) -> (0.2, -0.2, 2)
    depth = torch.full((1, 4, 5), 2.0)
    K = G.make_intrinsics(torch.tensor([10.0]), torch.tensor([10.0]), torch.tensor(2.0), torch.tensor(2.0))
    pts = G.unproject_depth(depth, K, torch.eye(4)[:3][None])
    torch.testing.assert_close(pts[0, 1, 3], torch.tensor([0.2, -0.2, 2.0]))
    # a camera translated by w2c t = (0, 0, -1) (centre at z = 1) shifts world z by +1
    w2c = torch.cat([torch.eye(3), torch.tensor([[0.0], [0.0], [-1.0]])], dim=-1)[None]
    torch.testing.assert_close(G.unproject_depth(depth, K, w2c)[0, 1, 3], torch.tensor([0.2, -0.2, 3.0]))


def test_intrinsics_of_grid_hand_computed():
    # W = 57, Wo = 15: αx = 56/14 = 4; H = 43, Ho = 22: αy = 42/21 = 2
    K = torch.tensor([[[100.0, 0.8, 28.5], [0.0, 90.0, 21.5], [0.0, 0.0, 1.0]]])
    got = G.intrinsics_of_grid(K, (43, 57), (22, 15))
    want = torch.tensor([[[25.0, 0.2, 7.125], [0.0, 45.0, 10.75], [0.0, 0.0, 1.0]]])
    torch.testing.assert_close(got, want)
    torch.testing.assert_close(G.intrinsics_of_grid(K, (43, 57), (43, 57)), K)  # same size: identity


def test_a_grids_intrinsics_unproject_its_pixels_to_the_images_rays():
    """Grid pixel (j, i) of an align-corners (Ho, Wo) resampling sits at image pixel
    (j·αx, i·αy): unprojecting a grid depth with K_s gives the points of those image pixels, and
    projecting a point with K_s gives its image pixel divided by (αx, αy)."""
    gen = torch.Generator().manual_seed(11)
    B, H, W = 2, 84, 112
    Ho, Wo = H // 4, W // 4
    fx = 80 + 40 * torch.rand(B, generator=gen, dtype=torch.float64)
    K = G.make_intrinsics(
        fx, fx * 1.1, torch.tensor(W / 2, dtype=torch.float64), torch.tensor(H / 2, dtype=torch.float64)
    )
    K[:, 0, 1] = 0.4
    w2c = _random_w2c(B, gen)
    K_s = G.intrinsics_of_grid(K, (H, W), (Ho, Wo))
    depth_s = 0.5 + torch.rand(B, Ho, Wo, generator=gen, dtype=torch.float64) * 4
    pts = G.unproject_depth(depth_s, K_s, w2c)
    ax, ay = (W - 1) / (Wo - 1), (H - 1) / (Ho - 1)
    uv, z = G.project_points(pts, K, w2c)  # in the image's pixels
    i, j = torch.meshgrid(torch.arange(Ho, dtype=torch.float64), torch.arange(Wo, dtype=torch.float64), indexing="ij")
    torch.testing.assert_close(uv, torch.stack([j * ax, i * ay], -1).expand(B, Ho, Wo, 2), atol=1e-9, rtol=0)
    torch.testing.assert_close(z, depth_s, atol=1e-9, rtol=0)
    uv_s, _ = G.project_points(pts, K_s, w2c)
    torch.testing.assert_close(uv_s, torch.stack([j, i], -1).expand(B, Ho, Wo, 2), atol=1e-9, rtol=0)


# ---------------------------------------------------------------------------------- ray pose


def _synthetic_ray_map(c2w: torch.Tensor, f_img: torch.Tensor, image_hw, ray_hw) -> torch.Tensor:
    """Ray map at ray resolution from a camera with a centred principal point:
    direction = R K_r^-1 (u + 0.5, v + 0.5, 1) at ray resolution, origin = camera centre."""
    (H, W), (h, w) = image_hw, ray_hw
    fx_r = f_img[:, 0] * w / W
    fy_r = f_img[:, 1] * h / H
    v, u = torch.meshgrid(torch.arange(h, dtype=torch.float64), torch.arange(w, dtype=torch.float64), indexing="ij")
    x = (u + 0.5 - w / 2)[None] / fx_r[:, None, None]
    y = (v + 0.5 - h / 2)[None] / fy_r[:, None, None]
    cam = torch.stack([x, y, torch.ones_like(x)], dim=-1)  # (B, h, w, 3)
    d = torch.einsum("bij,bhwj->bhwi", c2w[:, :, :3], cam)
    o = c2w[:, None, None, :, 3].expand_as(d)
    return torch.cat([d, o], dim=-1)


def _looking_forward_c2w(B: int, gen: torch.Generator) -> torch.Tensor:
    # Small rotations keep the world-frame ray z components away from zero (as for real frames
    # near the reference view).
    aa = 0.3 * torch.randn(B, 3, generator=gen, dtype=torch.float64)
    angle = aa.norm(dim=-1, keepdim=True)
    q = torch.cat([aa / angle * torch.sin(angle / 2), torch.cos(angle / 2)], dim=-1)
    R = G.quat_to_mat(q)
    t = torch.randn(B, 3, 1, generator=gen, dtype=torch.float64)
    return torch.cat([R, t], dim=-1)


def test_ray_pose_recovers_a_known_centred_camera():
    gen = torch.Generator().manual_seed(5)
    B, H, W = 3, 42, 70  # patch grid 3 x 5 -> ray map 24 x 40
    c2w = _looking_forward_c2w(B, gen)
    f_img = torch.stack(
        [
            40 + 30 * torch.rand(B, generator=gen, dtype=torch.float64),
            40 + 30 * torch.rand(B, generator=gen, dtype=torch.float64),
        ],
        -1,
    )
    rays = _synthetic_ray_map(c2w, f_img, (H, W), (24, 40)).float()
    conf = 1.0 + torch.rand(B, 24, 40, generator=gen)
    R, T, f_ndc, pp_ndc = G.recover_camera_from_rays(rays, conf)
    torch.testing.assert_close(R.double(), c2w[:, :, :3], atol=1e-5, rtol=0)
    torch.testing.assert_close(T.double(), c2w[:, :, 3], atol=1e-5, rtol=0)
    torch.testing.assert_close(
        f_ndc.double(), torch.stack([2 * f_img[:, 0] / W, 2 * f_img[:, 1] / H], -1), atol=1e-5, rtol=0
    )
    torch.testing.assert_close(pp_ndc.double(), torch.ones(B, 2, dtype=torch.float64), atol=1e-5, rtol=0)
    assert torch.allclose(torch.linalg.det(R), torch.ones(B), atol=1e-5)

    w2c, K = G.rays_to_extri_intri(rays, conf, (H, W))
    torch.testing.assert_close(w2c.double(), G.invert_se3(c2w), atol=1e-5, rtol=0)
    expected_K = G.make_intrinsics(
        f_img[:, 0], f_img[:, 1], torch.tensor(W / 2.0, dtype=torch.float64), torch.tensor(H / 2.0, dtype=torch.float64)
    )
    torch.testing.assert_close(K.double(), expected_K, atol=1e-3, rtol=1e-5)


def test_ray_pose_is_robust_to_low_confidence_outliers_and_reproducible():
    gen = torch.Generator().manual_seed(6)
    B, H, W, h, w = 2, 56, 56, 32, 32
    c2w = _looking_forward_c2w(B, gen)
    f_img = torch.full((B, 2), 50.0, dtype=torch.float64)
    rays = _synthetic_ray_map(c2w, f_img, (H, W), (h, w)).float()
    conf = 5.0 + torch.rand(B, h, w, generator=gen)
    bad = torch.rand(B, h, w, generator=gen) < 0.15
    noise = torch.randn(B, h, w, 3, generator=gen)
    rays[..., :3] = torch.where(bad[..., None], noise, rays[..., :3])
    conf = torch.where(bad, torch.full_like(conf, 1.0), conf)
    R, T, f_ndc, _ = G.recover_camera_from_rays(rays, conf)
    # Outliers that land within the 0.2 inlier threshold by chance still pull the refit a little.
    torch.testing.assert_close(R.double(), c2w[:, :, :3], atol=1e-3, rtol=0)
    torch.testing.assert_close(
        f_ndc.double(), torch.full((B, 2), 2 * 50.0 / 56, dtype=torch.float64), atol=1e-3, rtol=0
    )
    # default generator is seeded: identical results on a second call; batch == per frame
    R2, T2, f2, pp2 = G.recover_camera_from_rays(rays, conf)
    assert torch.equal(R, R2) and torch.equal(f_ndc, f2)
    R1, _, f1, _ = G.recover_camera_from_rays(rays[1:], conf[1:])
    torch.testing.assert_close(R1, R[1:], atol=1e-6, rtol=0)


def test_ray_pose_refuses_a_ray_map_smaller_than_the_sample():
    with pytest.raises(ValueError):
        G.recover_camera_from_rays(torch.randn(1, 2, 2, 6), torch.ones(1, 2, 2))
