"""Camera encoder: DA3's ``CameraEnc`` (``model/cam_enc.py``), pose conditioning.

Given world-to-camera extrinsics and pixel intrinsics, each view's pose is encoded like the camera
decoder's target, the *camera-to-world* ``[t (3), q (x, y, z, w) (4), fov_h, fov_w]``, lifted to C
by ``pose_branch`` (Mlp 9 -> C/2 -> C, GELU), normalised (``token_norm``), mixed across the S views
of a sample by ``trunk`` (4 blocks, always 16 heads, MLP 4x, LayerScale 0.01, LN eps 1e-5, no
RoPE, no qk-norm) and normalised again (``trunk_norm``).  The (B, S, C) result replaces token slot 0
at block alt_start instead of the learned camera tokens.  Runs in fp32 (autocast off), as DA3.

Names equal DA3's ``cam_enc.*``.  Inputs are used as given (DA3's network does the same; its API
first makes view 0 the identity and divides translations by the median camera distance, see
:func:`normalize_extrinsics`).
"""

from __future__ import annotations

import torch
from torch import nn

from .. import geometry
from ..layers import Block, Mlp
from ..presets import Preset, get_preset


def normalize_extrinsics(extrinsics: torch.Tensor) -> torch.Tensor:
    """DA3's API normalisation of input poses ``(B, S, 3|4, 4)`` world-to-camera -> ``(B, S, 4, 4)``: view 0 becomes the
    identity and translations are divided by the median camera-centre distance (clamped >= 0.1)."""
    ext = geometry.as_homogeneous(extrinsics) @ geometry.invert_se3(geometry.as_homogeneous(extrinsics[:, :1]))
    dists = geometry.invert_se3(ext)[..., :3, 3].norm(dim=-1)
    ext = ext.clone()
    ext[..., :3, 3] = ext[..., :3, 3] / torch.median(dists).clamp(min=0.1)
    return ext


class CameraEncoder(nn.Module):
    """``CameraEncoder(preset)``; ``forward(extrinsics (B, S, 3|4, 4) world-to-camera,
    intrinsics (B, S, 3, 3) pixels, image_size_hw (H, W)) -> (B, S, C)`` float32 camera tokens."""

    def __init__(self, preset: str | Preset) -> None:
        super().__init__()
        p = get_preset(preset)
        C = p.embed_dim
        self.trunk = nn.Sequential(
            *[Block(C, p.cam_enc_heads, mlp_ratio=4.0, init_values=0.01, norm_eps=1e-5) for _ in range(p.cam_enc_depth)]
        )
        self.token_norm = nn.LayerNorm(C)
        self.trunk_norm = nn.LayerNorm(C)
        self.pose_branch = Mlp(9, C // 2, C)

    def forward(
        self, extrinsics: torch.Tensor, intrinsics: torch.Tensor, image_size_hw: tuple[int, int]
    ) -> torch.Tensor:
        with torch.autocast(device_type=extrinsics.device.type, enabled=False):
            # c2w [t, q xyzw, fov_h, fov_w]; the w2c -> c2w inversion is inside
            enc = geometry.extri_intri_to_pose_encoding(extrinsics.float(), intrinsics.float(), image_size_hw)
            tok = self.token_norm(self.pose_branch(enc))
            return self.trunk_norm(self.trunk(tok))
