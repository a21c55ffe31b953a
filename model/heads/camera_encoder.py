"""Camera encoder: DA3's ``CameraEnc`` (``model/cam_enc.py``), pose conditioning (spec §3.4).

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
import torch.nn.functional as F
from torch import nn

from ..layers import Block, Mlp
from ..presets import Preset, get_preset


def _affine_inverse(A: torch.Tensor) -> torch.Tensor:
    """Inverse of rigid transforms ``(..., 3|4, 4)`` (the bottom row, if any, is kept)."""
    R, T = A[..., :3, :3], A[..., :3, 3:]
    top = torch.cat([R.mT, -R.mT @ T], dim=-1)
    return torch.cat([top, A[..., 3:, :]], dim=-2)


def _mat_to_quat(m: torch.Tensor) -> torch.Tensor:
    """Rotation matrices ``(..., 3, 3)`` -> quaternions ``(..., 4)`` (x, y, z, w), w >= 0
    (DA3 ``model/utils/transform.py::mat_to_quat``, the numerically stable branch selection)."""
    batch = m.shape[:-2]
    m00, m01, m02, m10, m11, m12, m20, m21, m22 = torch.unbind(m.reshape(batch + (9,)), dim=-1)
    q_abs = torch.sqrt(
        torch.clamp(
            torch.stack(
                [1.0 + m00 + m11 + m22, 1.0 + m00 - m11 - m22, 1.0 - m00 + m11 - m22, 1.0 - m00 - m11 + m22],
                dim=-1,
            ),
            min=0.0,
        )
    )
    cands = torch.stack(
        [
            torch.stack([q_abs[..., 0] ** 2, m21 - m12, m02 - m20, m10 - m01], dim=-1),
            torch.stack([m21 - m12, q_abs[..., 1] ** 2, m10 + m01, m02 + m20], dim=-1),
            torch.stack([m02 - m20, m10 + m01, q_abs[..., 2] ** 2, m12 + m21], dim=-1),
            torch.stack([m10 - m01, m20 + m02, m21 + m12, q_abs[..., 3] ** 2], dim=-1),
        ],
        dim=-2,
    )
    cands = cands / (2.0 * q_abs[..., None].clamp(min=0.1))
    best = F.one_hot(q_abs.argmax(dim=-1), num_classes=4).to(cands.dtype)  # (..., 4)
    wxyz = (cands * best[..., None]).sum(dim=-2)
    xyzw = wxyz[..., [1, 2, 3, 0]]
    return torch.where(xyzw[..., 3:4] < 0, -xyzw, xyzw)


def extri_intri_to_pose_encoding(c2w: torch.Tensor, intrinsics: torch.Tensor, image_size_hw: tuple[int, int]) -> torch.Tensor:
    """``c2w (B, S, 3|4, 4)``, ``intrinsics (B, S, 3, 3)`` -> ``(B, S, 9)`` float32
    ``[t, q (xyzw), fov_h, fov_w]`` with ``fov = 2 atan((size / 2) / focal)``."""
    H, W = image_size_hw
    quat = _mat_to_quat(c2w[..., :3, :3])
    fov_h = 2 * torch.atan((H / 2) / intrinsics[..., 1, 1])
    fov_w = 2 * torch.atan((W / 2) / intrinsics[..., 0, 0])
    return torch.cat([c2w[..., :3, 3], quat, fov_h[..., None], fov_w[..., None]], dim=-1).float()


def normalize_extrinsics(extrinsics: torch.Tensor) -> torch.Tensor:
    """DA3's API normalisation of input poses ``(B, S, 4, 4)`` world-to-camera: view 0 becomes the
    identity and translations are divided by the median camera-centre distance (clamped >= 0.1)."""
    ext = extrinsics @ _affine_inverse(extrinsics[:, :1])
    dists = _affine_inverse(ext)[..., :3, 3].norm(dim=-1)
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
            *[
                Block(C, p.cam_enc_heads, mlp_ratio=4.0, init_values=0.01, norm_eps=1e-5)
                for _ in range(p.cam_enc_depth)
            ]
        )
        self.token_norm = nn.LayerNorm(C)
        self.trunk_norm = nn.LayerNorm(C)
        self.pose_branch = Mlp(9, C // 2, C)

    def forward(self, extrinsics: torch.Tensor, intrinsics: torch.Tensor, image_size_hw: tuple[int, int]) -> torch.Tensor:
        with torch.autocast(device_type=extrinsics.device.type, enabled=False):
            enc = extri_intri_to_pose_encoding(_affine_inverse(extrinsics.float()), intrinsics.float(), image_size_hw)
            tok = self.token_norm(self.pose_branch(enc))
            return self.trunk_norm(self.trunk(tok))
