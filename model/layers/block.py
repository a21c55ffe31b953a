"""Pre-norm transformer block (DINOv2 / DA3 ``layers/block.py``)."""

from __future__ import annotations

import torch
from torch import nn

from .attention import Attention
from .layer_scale import LayerScale
from .mlp import Mlp, SwiGLUFFN, swiglu_hidden
from .rope import RotaryPositionEmbedding2D


class Block(nn.Module):
    """``x = x + ls1(attn(norm1(x), pos)); x = x + ls2(mlp(norm2(x)))``.

    ``ffn``: ``"mlp"`` (fc1/fc2, exact GELU) or ``"swiglu"`` (w12/w3; hidden width from
    :func:`swiglu_hidden` of ``dim * mlp_ratio``).  ``norm_eps`` 1e-6 for the backbone (DINOv2),
    1e-5 for DA3's camera encoder trunk.  ``init_values`` is the LayerScale init (1.0 backbone,
    0.01 camera encoder); ``None`` disables LayerScale (Identity, no keys).

    ``forward(x (B, N, dim), pos (B, N, 2) | None = None, attn_mask=None) -> (B, N, dim)``.
    """

    def __init__(
        self,
        dim: int,
        num_heads: int,
        mlp_ratio: float = 4.0,
        qkv_bias: bool = True,
        proj_bias: bool = True,
        ffn_bias: bool = True,
        ffn: str = "mlp",
        init_values: float | None = 1.0,
        norm_eps: float = 1e-6,
        qk_norm: bool = False,
        rope: RotaryPositionEmbedding2D | None = None,
    ) -> None:
        super().__init__()
        self.norm1 = nn.LayerNorm(dim, eps=norm_eps)
        self.attn = Attention(dim, num_heads, qkv_bias=qkv_bias, proj_bias=proj_bias, qk_norm=qk_norm, rope=rope)
        self.ls1 = LayerScale(dim, init_values) if init_values is not None else nn.Identity()
        self.norm2 = nn.LayerNorm(dim, eps=norm_eps)
        hidden = int(dim * mlp_ratio)
        if ffn == "mlp":
            self.mlp: nn.Module = Mlp(dim, hidden, bias=ffn_bias)
        elif ffn == "swiglu":
            self.mlp = SwiGLUFFN(dim, swiglu_hidden(hidden), bias=ffn_bias)
        else:
            raise ValueError(f"unknown ffn {ffn!r} (expected 'mlp' or 'swiglu')")
        self.ls2 = LayerScale(dim, init_values) if init_values is not None else nn.Identity()

    def forward(
        self, x: torch.Tensor, pos: torch.Tensor | None = None, attn_mask: torch.Tensor | None = None
    ) -> torch.Tensor:
        x = x + self.ls1(self.attn(self.norm1(x), pos=pos, attn_mask=attn_mask))
        return x + self.ls2(self.mlp(self.norm2(x)))
