"""Geometry head D_g (paper §3.3): DualDPT depth + ray map, camera decoder, base point map P_i^{t_i}.

``GeometryHead`` = ``dpt`` (:class:`DualDPT`, DA3 ``head.*``) + ``camera`` (:class:`CameraDecoder`,
DA3 ``cam_dec.*``).  The point map is the unprojection of the predicted z-depth with the *same*
cameras that are returned: the camera decoder's by default, the ray-map recovery's
with ``use_ray_pose=True``.  The paper writes P = t + D·d with d = R K⁻¹ p, which is the same as
the K⁻¹ unprojection of z-depth.

Runs in fp32 even under autocast (DA3 runs its heads under ``autocast(enabled=False)``).
"""

from __future__ import annotations

from collections.abc import Sequence

import torch
from torch import nn

from .. import geometry
from .camera import CameraDecoder
from .dpt import PATCH_SIZE
from .dual_dpt import DualDPT


class GeometryHead(nn.Module):
    """``GeometryHead(dim_in=2C, features, out_channels)`` (or :meth:`from_preset`).

    ``forward(patch_tokens (B, 4, h, w, 2C), camera_token (B, 2C), use_ray_pose=False) -> dict``:

    - ``depth`` (B, H, W) exp; ``depth_conf`` (B, H, W) expp1; H = 14h, W = 14w;
    - ``rays`` (B, 8h, 8w, 6) direction then origin; ``ray_conf`` (B, 8h, 8w) expp1;
    - ``extrinsics`` (B, 3, 4) world-to-camera; ``intrinsics`` (B, 3, 3) pixels of the (H, W) image;
    - ``points`` (B, H, W, 3) world = unproject(depth, intrinsics, extrinsics).

    ``use_ray_pose=True`` (eager only: RANSAC) recovers the cameras from the ray map instead of the
    camera decoder, with a fixed-seed generator (reproducible).

    ``out_size=(Ho, Wo)`` (Ho < 8h, Wo < 8w: a scale of 1/2 or less): the scaled output.  The
    DualDPT runs its last stages at (Ho, Wo) (:class:`DualDPT`), so depth, depth_conf, rays,
    ray_conf and points are all (B, Ho, Wo[, 3|6]); ``intrinsics`` are then in pixels of that
    grid (:func:`fourrc.model.geometry.intrinsics_of_grid`) and the points their unprojection;
    the extrinsics do not change.
    """

    def __init__(self, dim_in: int, features: int, out_channels: Sequence[int], patch_size: int = PATCH_SIZE) -> None:
        super().__init__()
        self.patch_size = patch_size
        self.dpt = DualDPT(dim_in, features, out_channels, patch_size=patch_size)
        self.camera = CameraDecoder(dim_in)

    @classmethod
    def from_preset(cls, preset) -> GeometryHead:
        """From a ``fourrc.model.presets.Preset`` (``embed_dim``, ``head_features``, ``head_out_channels``)."""
        return cls(2 * preset.embed_dim, preset.head_features, tuple(preset.head_out_channels))

    # The heads always run in fp32, also inside a caller's autocast (bf16 training on a GPU): the
    # depth, rays and pose are regressed to a precision bf16 does not hold (a camera step of 0.01
    # in the pose encoding is a few bf16 ulps).  Serving and training both go through these two.
    def dense(self, patch_tokens: torch.Tensor, out_size=None) -> dict[str, torch.Tensor]:
        """The DualDPT on ``patch_tokens`` (N, 4, h, w, 2C), in fp32: depth, depth_conf, ray, ray_conf
        (at ``out_size`` (Ho, Wo) when given)."""
        with torch.autocast(device_type=patch_tokens.device.type, enabled=False):
            return self.dpt(patch_tokens.float(), out_size)

    def pose_encoding(self, camera_token: torch.Tensor) -> torch.Tensor:
        """The camera decoder on ``camera_token`` (N, 2C), in fp32: the (N, 9) pose encoding."""
        with torch.autocast(device_type=camera_token.device.type, enabled=False):
            return self.camera(camera_token.float())

    def forward(
        self, patch_tokens: torch.Tensor, camera_token: torch.Tensor, use_ray_pose: bool = False, out_size=None
    ) -> dict[str, torch.Tensor]:
        with torch.autocast(device_type=patch_tokens.device.type, enabled=False):
            h, w = patch_tokens.shape[2], patch_tokens.shape[3]
            image_hw = (h * self.patch_size, w * self.patch_size)
            out = self.dense(patch_tokens, out_size)
            if use_ray_pose:
                extrinsics, intrinsics = geometry.rays_to_extri_intri(out["ray"], out["ray_conf"], image_hw)
            else:
                pose_enc = self.pose_encoding(camera_token)
                extrinsics, intrinsics = geometry.pose_encoding_to_extri_intri(pose_enc, image_hw)
            if out_size is not None:  # the cameras are of the image; the maps are of the smaller grid
                intrinsics = geometry.intrinsics_of_grid(intrinsics, image_hw, out_size)
            points = geometry.unproject_depth(out["depth"], intrinsics, extrinsics)
            return {
                "depth": out["depth"],
                "depth_conf": out["depth_conf"],
                "rays": out["ray"],
                "ray_conf": out["ray_conf"],
                "extrinsics": extrinsics,
                "intrinsics": intrinsics,
                "points": points,
            }
