"""Feed-forward networks: the GELU MLP and the SwiGLU FFN of DINOv2 (same parameter names)."""

from __future__ import annotations

import torch
import torch.nn.functional as F
from torch import nn


class Mlp(nn.Module):
    """``fc1 -> act -> fc2``; ``forward(x (..., in)) -> (..., out)``.  Exact GELU by default."""

    def __init__(
        self,
        in_features: int,
        hidden_features: int | None = None,
        out_features: int | None = None,
        act_layer: type[nn.Module] = nn.GELU,
        bias: bool = True,
    ) -> None:
        super().__init__()
        hidden_features = hidden_features or in_features
        out_features = out_features or in_features
        self.fc1 = nn.Linear(in_features, hidden_features, bias=bias)
        self.act = act_layer()
        self.fc2 = nn.Linear(hidden_features, out_features, bias=bias)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return self.fc2(self.act(self.fc1(x)))


def swiglu_hidden(hidden_features: int) -> int:
    """DINOv2's fused-SwiGLU width: ``int(hidden * 2/3)`` rounded up to a multiple of 8
    (giant: 4 * 1536 = 6144 -> 4096)."""
    return (int(hidden_features * 2 / 3) + 7) // 8 * 8


class SwiGLUFFN(nn.Module):
    """SwiGLU: ``w3(silu(x1) * x2)`` with ``(x1, x2) = w12(x).chunk(2)``.

    ``hidden_features`` is the *actual* hidden width (4096 for the giant); use
    :func:`swiglu_hidden` to derive it from the nominal MLP width.
    ``forward(x (..., in)) -> (..., out)``.
    """

    def __init__(
        self, in_features: int, hidden_features: int, out_features: int | None = None, bias: bool = True
    ) -> None:
        super().__init__()
        out_features = out_features or in_features
        self.w12 = nn.Linear(in_features, 2 * hidden_features, bias=bias)
        self.w3 = nn.Linear(hidden_features, out_features, bias=bias)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        x1, x2 = self.w12(x).chunk(2, dim=-1)
        return self.w3(F.silu(x1) * x2)
