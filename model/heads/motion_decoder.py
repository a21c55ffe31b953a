"""The released 4RC motion head (github.com/Luo-Yihang/4RC, ``MotionDecoder`` + ``track_head``).

ΔP of a source frame's pixels to a target frame's time, from the latent alone:

- **Inputs per level** k = 0..3 (the encoder's 4 out layers): the *global half* [C:] of the
  features, taken directly (no projection): the source frame's patch tokens Z_q (h·w, C), the
  target frame's patch tokens Z_τ (h·w, C) and the target's time token T_τ (C).
- **Decoder** (one set of weights shared by the 4 levels, run here as one batch of 4·B sequences,
  level-major): the query sequence is [T_τ, Z_q] (1 + h·w tokens), the memory Z_τ.  K = 4 layers,
  each a :class:`CrossBlock` (pre-LN cross-attention from the query to the memory, LayerScale, MLP,
  LayerScale) then an :class:`AdaLNBlock` (DiT adaLN-Zero self-attention and MLP over the query,
  conditioned on T_τ through ``SiLU → Linear(C, 6C)``).  Every attention has qk-norm and 2-D RoPE
  (frequency 100): patches at (y + 1, x + 1), the time token at (0, 0).  Heads: the preset's
  ``motion_heads`` (16 in the released model).  LayerNorms are torch's default (eps 1e-5).
- **Track DPT** over the 4 decoded levels without the time token: a DPT of width C to 4 channels
  at (14h, 14w), its residual units adding the activated input (``dpt.ResidualConvUnit``);
  ΔP = sign(y)·(exp|y| − 1) (``inv_log``), confidence exp(c) + 1.

ΔP is in the encoder's world frame (the first view's camera for the released model); P_q(τ) is
the source frame's world points plus ΔP.  Pair b of the batch is (source b, target b); pairs are
independent, so batching them equals the official per-target loop.

Parameter names follow the official checkpoint (``motion_decoder.*`` → ``decoder.*``,
``track_head.*`` → ``dpt.*``), so a released checkpoint loads by a prefix rename.
"""

from __future__ import annotations

from collections.abc import Sequence

import torch
import torch.nn.functional as F
from torch import nn

from ..layers import Block, LayerScale, Mlp, PositionGetter, RotaryPositionEmbedding2D
from .dpt import DPT, PATCH_SIZE

NUM_LEVELS = 4
LAYER_SCALE_INIT = 0.01  # the official MotionDecoder's init_values


def inverse_log(y: torch.Tensor) -> torch.Tensor:
    """``sign(y) · (exp|y| − 1)``: the ``inv_log`` activation of the track head."""
    return torch.sign(y) * torch.expm1(torch.abs(y))


class CrossAttention(nn.Module):
    """Multi-head cross-attention with separate ``toq``/``tok``/``tov`` projections, qk-norm
    (``q_norm``, ``k_norm``, before RoPE) and 2-D RoPE.

    ``forward(x (B, N, C), y (B, M, C), pos_q (B|1, N, 2), pos_k (B|1, M, 2)) -> (B, N, C)``.
    """

    def __init__(self, dim: int, num_heads: int, rope: RotaryPositionEmbedding2D) -> None:
        super().__init__()
        if dim % num_heads:
            raise ValueError(f"dim {dim} is not divisible by num_heads {num_heads}")
        self.num_heads = num_heads
        self.head_dim = dim // num_heads
        self.toq = nn.Linear(dim, dim)
        self.tok = nn.Linear(dim, dim)
        self.tov = nn.Linear(dim, dim)
        self.q_norm = nn.LayerNorm(self.head_dim)
        self.k_norm = nn.LayerNorm(self.head_dim)
        self.proj = nn.Linear(dim, dim)
        self.rope = rope

    def _heads(self, t: torch.Tensor) -> torch.Tensor:
        B, N, _ = t.shape
        return t.reshape(B, N, self.num_heads, self.head_dim).transpose(1, 2)

    def forward(self, x: torch.Tensor, y: torch.Tensor, pos_q: torch.Tensor, pos_k: torch.Tensor) -> torch.Tensor:
        B, N, C = x.shape
        q = self.q_norm(self._heads(self.toq(x)))
        k = self.k_norm(self._heads(self.tok(y)))
        v = self._heads(self.tov(y))
        q, k = self.rope(q, pos_q), self.rope(k, pos_k)
        out = F.scaled_dot_product_attention(q, k, v)
        return self.proj(out.transpose(1, 2).reshape(B, N, C))


class CrossBlock(nn.Module):
    """``x += ls1(attn(norm1(x), normy(y))); x += ls2(mlp(norm2(x)))``.

    ``forward(x (B, N, C), y (B, M, C), pos_q, pos_k) -> (B, N, C)``.
    """

    def __init__(self, dim: int, num_heads: int, mlp_ratio: float, rope: RotaryPositionEmbedding2D) -> None:
        super().__init__()
        self.norm1 = nn.LayerNorm(dim)
        self.normy = nn.LayerNorm(dim)
        self.attn = CrossAttention(dim, num_heads, rope)
        self.ls1 = LayerScale(dim, LAYER_SCALE_INIT)
        self.norm2 = nn.LayerNorm(dim)
        self.mlp = Mlp(dim, int(dim * mlp_ratio))
        self.ls2 = LayerScale(dim, LAYER_SCALE_INIT)

    def forward(self, x: torch.Tensor, y: torch.Tensor, pos_q: torch.Tensor, pos_k: torch.Tensor) -> torch.Tensor:
        x = x + self.ls1(self.attn(self.norm1(x), self.normy(y), pos_q, pos_k))
        return x + self.ls2(self.mlp(self.norm2(x)))


class AdaLNBlock(Block):
    """Self-attention block with DiT adaLN-Zero conditioning (no LayerScale, affine LayerNorms):
    ``(shift, scale, gate) × 2 = adaLN_modulation(cond)``,
    ``x += gate_msa · attn(norm1(x)·(1 + scale_msa) + shift_msa)``, then the same for the MLP.

    ``forward(x (B, N, C), cond (B, C), pos (B|1, N, 2)) -> (B, N, C)``.
    """

    def __init__(self, dim: int, num_heads: int, mlp_ratio: float, rope: RotaryPositionEmbedding2D) -> None:
        super().__init__(dim, num_heads, mlp_ratio=mlp_ratio, init_values=None, norm_eps=1e-5, qk_norm=True, rope=rope)
        self.adaLN_modulation = nn.Sequential(nn.SiLU(), nn.Linear(dim, 6 * dim))
        nn.init.zeros_(self.adaLN_modulation[-1].weight)
        nn.init.zeros_(self.adaLN_modulation[-1].bias)

    def forward(self, x: torch.Tensor, cond: torch.Tensor, pos: torch.Tensor) -> torch.Tensor:  # type: ignore[override]
        shift_msa, scale_msa, gate_msa, shift_mlp, scale_mlp, gate_mlp = self.adaLN_modulation(cond)[:, None].chunk(
            6, dim=-1
        )
        x = x + gate_msa * self.attn(self.norm1(x) * (1 + scale_msa) + shift_msa, pos=pos)
        return x + gate_mlp * self.mlp(self.norm2(x) * (1 + scale_mlp) + shift_mlp)


class MotionDecoder(nn.Module):
    """K × (:class:`CrossBlock`, :class:`AdaLNBlock`) over [time token, source patches].

    ``forward(time (N, C), source (N, h, w, C), target (N, h, w, C)) -> (N, h, w, C)``: the decoded
    source patch tokens (the time token's output is dropped, as the track head skips it).
    """

    def __init__(self, dim: int, num_heads: int, depth: int, mlp_ratio: float = 4.0, rope_freq: float = 100.0) -> None:
        super().__init__()
        self.rope = RotaryPositionEmbedding2D(frequency=rope_freq)
        self.cross_blocks = nn.ModuleList([CrossBlock(dim, num_heads, mlp_ratio, self.rope) for _ in range(depth)])
        self.self_blocks = nn.ModuleList([AdaLNBlock(dim, num_heads, mlp_ratio, self.rope) for _ in range(depth)])
        self._position_getter = PositionGetter()

    def forward(self, time: torch.Tensor, source: torch.Tensor, target: torch.Tensor) -> torch.Tensor:
        N, h, w, C = source.shape
        pos_k = self._position_getter(1, h, w, device=source.device) + 1
        pos_q = torch.cat([torch.zeros(1, 1, 2, dtype=pos_k.dtype, device=source.device), pos_k], dim=1)
        x = torch.cat([time[:, None], source.reshape(N, h * w, C)], dim=1)
        y = target.reshape(N, h * w, C)
        for cross, adaln in zip(self.cross_blocks, self.self_blocks):
            x = cross(x, y, pos_q, pos_k)
            x = adaln(x, time, pos_q)
        return x[:, 1:].reshape(N, h, w, C)


class MotionDecoderHead(nn.Module):
    """The released motion head: :class:`MotionDecoder` (``decoder``) + track DPT (``dpt``).

    ``forward(source_tokens (B, 4, h, w, 2C), target_tokens (B, 4, h, w, 2C),
    target_time_token (B, 4, 2C)) -> dict(motion (B, H, W, 3), motion_conf (B, H, W))``,
    H = 14h, W = 14w; the same interface as fourrc's ``MotionHead``.  fp32 even under autocast.
    """

    def __init__(
        self,
        dim: int,
        num_heads: int,
        depth: int,
        features: int,
        out_channels: Sequence[int],
        mlp_ratio: float = 4.0,
        rope_freq: float = 100.0,
        patch_size: int = PATCH_SIZE,
    ) -> None:
        super().__init__()
        self.dim = dim
        self.decoder = MotionDecoder(dim, num_heads, depth, mlp_ratio, rope_freq)
        self.dpt = DPT(dim, features, out_channels, output_dim=4, patch_size=patch_size, skip_activated=True)

    @classmethod
    def from_preset(cls, preset) -> MotionDecoderHead:
        return cls(
            dim=preset.embed_dim,
            num_heads=preset.motion_heads,
            depth=preset.motion_layers,
            features=preset.dpt_features,
            out_channels=tuple(preset.dpt_out_channels),
            mlp_ratio=preset.mlp_ratio,
            rope_freq=preset.rope_freq,
        )

    def forward(
        self, source_tokens: torch.Tensor, target_tokens: torch.Tensor, target_time_token: torch.Tensor
    ) -> dict[str, torch.Tensor]:
        with torch.autocast(device_type=source_tokens.device.type, enabled=False):
            C = self.dim
            B, L, h, w, _ = source_tokens.shape

            def levels(t: torch.Tensor) -> torch.Tensor:  # (B, 4, ..., 2C) -> (4·B, ..., C), level-major
                g = t[..., C:].float().transpose(0, 1)
                return g.reshape(L * B, *g.shape[2:])

            x = self.decoder(levels(target_time_token), levels(source_tokens), levels(target_tokens))
            logits = self.dpt(list(x.reshape(L, B, h, w, C).unbind(0)))  # (B, 4, H, W)
            motion = inverse_log(logits[:, :3]).permute(0, 2, 3, 1).contiguous()
            motion_conf = torch.exp(logits[:, 3]) + 1.0
            return {"motion": motion, "motion_conf": motion_conf}
