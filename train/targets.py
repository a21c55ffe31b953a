"""Ground truth in the model's world frame, scale-normalised (paper §3.4).

- **World frame.**  The model's world is the camera of the reference view (view 0 for < 3
  views, else the view the encoder selected, ``EncoderOutput.reference_view``).  Training uses
  the encoder's own selection (DA3's ``saddle_balanced`` default, as served), so the GT is built
  *after* the encoder pass: extrinsics E_k <- E_k E_r⁻¹, points and motion X <- R_r X + t_r.
- **Scale.**  s = 1 / mean ‖P‖ over the valid pixels of all frames' GT point maps (in that
  frame), so the average distance of the valid 3D points to the origin is 1 (VGGT/DA3); the same
  s multiplies depth, camera translations (and centres) and motion.
- **Rays** (DA3): per ray-map pixel (8h x 8w), direction d = R_c2w K⁻¹ [u, v, 1]ᵀ (unnormalised:
  camera-frame z = 1) and origin = camera centre, both in the world frame.  Ray-map pixel (i, j)
  covers the image area of its (W / 8w) x (H / 8h) cell, whose centre is at integer-centre pixel
  coordinates u = (i + 0.5) W / 8w - 0.5 (DA3 ``camray_to_caminfo``'s NDC grid).
- **Camera** (DA3 pose encoding, ``fourrc.model.geometry``): [t = camera centre, q (x, y, z, w)
  of the c2w rotation with w >= 0, fov_h, fov_w].
"""

from __future__ import annotations

from dataclasses import dataclass

import torch

from fourrc.model import geometry

from .data import Clip


@dataclass
class Targets:
    """GT of one clip in the reference frame, scale-normalised (S frames, H x W, ray map hr x wr).

    ``depth`` (S, H, W), ``depth_valid`` (S, H, W) bool, ``rays`` (S, hr, wr, 6),
    ``pose_enc`` (S, 9), ``extrinsics`` (S, 3, 4), ``points`` (S, H, W, 3) (each frame's point map),
    ``motion`` (S, H, W, 3) ΔP from the query frame to every frame's time (zero at the query),
    ``motion_valid`` (H, W) bool (query pixels with a GT surface point), ``scale`` s,
    ``reference_view`` r, ``matches`` (S, h·w) long (:func:`patch_matches`).  Floats float32."""

    depth: torch.Tensor
    depth_valid: torch.Tensor
    rays: torch.Tensor
    pose_enc: torch.Tensor
    extrinsics: torch.Tensor
    points: torch.Tensor
    motion: torch.Tensor
    motion_valid: torch.Tensor
    scale: float
    reference_view: int
    matches: torch.Tensor

    def to(self, device) -> Targets:
        """The same targets with every tensor on ``device``."""
        return Targets(**{k: v.to(device) if torch.is_tensor(v) else v for k, v in vars(self).items()})


def rebase_extrinsics(extrinsics: torch.Tensor, ref: int) -> torch.Tensor:
    """(S, 3, 4) w2c -> w2c with camera ``ref``'s frame as the world: E_k E_ref⁻¹."""
    inv = geometry.invert_se3(geometry.as_homogeneous(extrinsics[ref]))
    return geometry.compose_se3(extrinsics, inv)


def normalization_scale(points: torch.Tensor, valid: torch.Tensor) -> float:
    """1 / mean ‖P‖ over the valid points (the factor that makes the mean distance to the origin 1)."""
    d = points[valid].norm(dim=-1)
    if d.numel() == 0:
        return 1.0
    return float(1.0 / d.mean().clamp_min(1e-8))


def ray_targets(
    extrinsics: torch.Tensor, intrinsics: torch.Tensor, image_hw: tuple[int, int], ray_hw: tuple[int, int]
) -> torch.Tensor:
    """GT ray maps (S, hr, wr, 6) = [direction (camera z = 1, world frame) ‖ origin (camera centre)]
    of w2c ``extrinsics`` (S, 3, 4) and pixel ``intrinsics`` (S, 3, 3) of the (H, W) image."""
    H, W = image_hw
    hr, wr = ray_hw
    dt = extrinsics.dtype
    u = (torch.arange(wr, dtype=dt) + 0.5) * (W / wr) - 0.5
    v = (torch.arange(hr, dtype=dt) + 0.5) * (H / hr) - 0.5
    K = intrinsics.to(dt)
    fx, fy = K[:, 0, 0, None, None], K[:, 1, 1, None, None]
    cx, cy, skew = K[:, 0, 2, None, None], K[:, 1, 2, None, None], K[:, 0, 1, None, None]
    y = (v[None, :, None] - cy) / fy
    x = (u[None, None, :] - cx - skew * y) / fx
    y = y.expand_as(x)
    d_cam = torch.stack([x, y, torch.ones_like(x)], dim=-1)  # (S, hr, wr, 3)
    R = extrinsics[:, :3, :3]
    t = extrinsics[:, :3, 3]
    d_world = torch.einsum("sji,shwj->shwi", R, d_cam)  # Rᵀ d
    centre = -torch.einsum("sji,sj->si", R, t)
    origin = centre[:, None, None, :].expand_as(d_world)
    return torch.cat([d_world, origin], dim=-1)


def build_targets(clip: Clip, reference_view: int, ray_hw: tuple[int, int]) -> Targets:
    """GT of ``clip`` in the frame of view ``reference_view``, scale-normalised (module docstring)."""
    S, H, W = clip.depth.shape
    r = int(reference_view)
    ext = rebase_extrinsics(clip.extrinsics.double(), r)
    K = clip.intrinsics.double()
    depth = clip.depth.double()
    valid = (depth > 0) & torch.isfinite(depth)
    points = geometry.unproject_depth(depth, K, ext)  # (S, H, W, 3), reference frame
    s = normalization_scale(points, valid)

    E_r = geometry.as_homogeneous(clip.extrinsics[r].double())
    pos = clip.positions.double()  # (S, H, W, 3) synth world
    motion_valid = torch.isfinite(pos).all(dim=-1).all(dim=0)
    delta = pos - pos[clip.query : clip.query + 1]
    motion = torch.einsum("ij,shwj->shwi", E_r[:3, :3], torch.nan_to_num(delta)) * s  # ΔP rotates, no translation
    motion = torch.where(motion_valid[None, ..., None], motion, torch.zeros_like(motion))

    ext_s = torch.cat([ext[:, :3, :3], ext[:, :3, 3:] * s], dim=-1)
    rays = ray_targets(ext_s, K, (H, W), ray_hw)
    pose_enc = geometry.extri_intri_to_pose_encoding(ext_s, K, (H, W))
    return Targets(
        depth=(depth * s).float(),
        depth_valid=valid,
        rays=rays.float(),
        pose_enc=pose_enc.float(),
        extrinsics=ext_s.float(),
        points=(points * s).float(),
        motion=motion.float(),
        motion_valid=motion_valid,
        scale=s,
        reference_view=r,
        matches=patch_matches(clip),
    )


def patch_matches(clip: Clip, patch: int = 14, depth_rtol: float = 0.03) -> torch.Tensor:
    """(S, h·w) long: for each frame k, the index (row-major) of frame k's patch in which the
    surface point seen at the centre of each query-frame patch lies at time t_k; -1 where the
    centre sees nothing, or the point leaves the image or is hidden at t_k (its depth differs from
    frame k's rendered depth by more than ``depth_rtol``).  Exact synth GT (the clip's world
    frame, no rebasing needed): the targets of ``losses.correspondence_loss``."""
    S, H, W, _ = clip.positions.shape
    h, w = H // patch, W // patch
    v = torch.arange(h) * patch + patch // 2
    u = torch.arange(w) * patch + patch // 2
    X = clip.positions[:, v][:, :, u].reshape(S, h * w, 3)  # (S, hw, 3) world, at each frame's time
    E = clip.extrinsics
    cam = torch.einsum("sij,snj->sni", E[:, :, :3], X) + E[:, None, :, 3]
    z = cam[..., 2]
    uv = torch.einsum("sij,snj->sni", clip.intrinsics, cam)[..., :2] / z[..., None]
    pu, pv = uv[..., 0].round().long(), uv[..., 1].round().long()
    ok = torch.isfinite(z) & (z > 0) & (pu >= 0) & (pu < W) & (pv >= 0) & (pv < H)
    pu, pv = pu.clamp(0, W - 1), pv.clamp(0, H - 1)
    seen = clip.depth[torch.arange(S)[:, None], pv, pu].double()
    ok &= (seen > 0) & ((seen - z).abs() <= depth_rtol * z)
    idx = (pv // patch).clamp(max=h - 1) * w + (pu // patch).clamp(max=w - 1)
    return torch.where(ok, idx, torch.full_like(idx, -1))
