"""Camera decoder: DA3's ``CameraDec`` (``model/cam_dec.py``), the default pose path.

An MLP on the (un-normalised, 2C) camera token of the last out layer predicts the 9-d
*camera-to-world* pose encoding ``[t (3), q (x, y, z, w) (4), fov_h, fov_w]``;
:func:`fourrc.model.geometry.pose_encoding_to_extri_intri` turns it into world-to-camera
extrinsics and pixel intrinsics.  Names: ``backbone.{0,2}``, ``fc_t``, ``fc_qvec``, ``fc_fov.0``.
"""

from __future__ import annotations

import torch
from torch import nn


class CameraDecoder(nn.Module):
    """``CameraDecoder(dim_in=2C)``; ``forward(camera_token (B, 2C)) -> pose_encoding (B, 9)``.

    Trunk Linear-ReLU-Linear-ReLU (2C -> 2C -> 2C), then ``fc_t`` (linear, 3), ``fc_qvec``
    (linear, 4, not normalised: the decoding normalises through 2/|q|²) and ``fc_fov`` (2, ReLU).
    Any leading batch shape is accepted: ``(..., 2C) -> (..., 9)``.
    """

    def __init__(self, dim_in: int) -> None:
        super().__init__()
        self.backbone = nn.Sequential(
            nn.Linear(dim_in, dim_in),
            nn.ReLU(),
            nn.Linear(dim_in, dim_in),
            nn.ReLU(),
        )
        self.fc_t = nn.Linear(dim_in, 3)
        self.fc_qvec = nn.Linear(dim_in, 4)
        self.fc_fov = nn.Sequential(nn.Linear(dim_in, 2), nn.ReLU())

    def forward(self, camera_token: torch.Tensor) -> torch.Tensor:
        feat = self.backbone(camera_token.float())
        return torch.cat([self.fc_t(feat), self.fc_qvec(feat), self.fc_fov(feat)], dim=-1)
