"""Multi-head self-attention with optional QK-norm and 2-D RoPE (DA3's ``layers/attention.py``)."""

from __future__ import annotations

import torch
import torch.nn.functional as F
from torch import nn

from .rope import RotaryPositionEmbedding2D


class Attention(nn.Module):
    """Self-attention: fused ``qkv`` Linear, optional per-head LayerNorm on q and k (``q_norm``,
    ``k_norm``, applied *before* RoPE), optional RoPE, SDPA with the default 1/sqrt(D) scale, and
    the output ``proj``.

    ``forward(x (B, N, dim), pos (B, N, 2) | None, attn_mask=None) -> (B, N, dim)``.
    RoPE is applied only when both ``rope`` and ``pos`` are given.
    """

    def __init__(
        self,
        dim: int,
        num_heads: int,
        qkv_bias: bool = True,
        proj_bias: bool = True,
        qk_norm: bool = False,
        qk_norm_eps: float = 1e-5,
        rope: RotaryPositionEmbedding2D | None = None,
    ) -> None:
        super().__init__()
        if dim % num_heads:
            raise ValueError(f"dim {dim} is not divisible by num_heads {num_heads}")
        self.num_heads = num_heads
        self.head_dim = dim // num_heads
        self.qkv = nn.Linear(dim, 3 * dim, bias=qkv_bias)
        # DA3 builds qk-norm with nn.LayerNorm's default eps (1e-5), unlike the block norms.
        self.q_norm = nn.LayerNorm(self.head_dim, eps=qk_norm_eps) if qk_norm else nn.Identity()
        self.k_norm = nn.LayerNorm(self.head_dim, eps=qk_norm_eps) if qk_norm else nn.Identity()
        self.proj = nn.Linear(dim, dim, bias=proj_bias)
        self.rope = rope

    def forward(
        self, x: torch.Tensor, pos: torch.Tensor | None = None, attn_mask: torch.Tensor | None = None
    ) -> torch.Tensor:
        B, N, C = x.shape
        qkv = self.qkv(x).reshape(B, N, 3, self.num_heads, self.head_dim).permute(2, 0, 3, 1, 4)
        q, k, v = qkv.unbind(0)  # (B, heads, N, D)
        q, k = self.q_norm(q), self.k_norm(k)
        if self.rope is not None and pos is not None:
            table = self.rope.table(pos, self.head_dim, q.dtype)  # one table for q and k
            q, k = self.rope.rotate(q, table), self.rope.rotate(k, table)
        x = F.scaled_dot_product_attention(q, k, v, attn_mask=attn_mask)
        return self.proj(x.transpose(1, 2).reshape(B, N, C))
