"""LayerScale: a learned per-channel gain on a residual branch (DINOv2, CaiT)."""

from __future__ import annotations

import torch
from torch import nn


class LayerScale(nn.Module):
    """``forward(x (..., C)) -> x * gamma``; ``gamma`` (C,) initialised to ``init_values``."""

    def __init__(self, dim: int, init_values: float = 1.0) -> None:
        super().__init__()
        self.gamma = nn.Parameter(torch.full((dim,), float(init_values)))

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return x * self.gamma
