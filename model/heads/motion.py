"""fourrc's first motion head D_m (paper §3.3, appendix A): dense 3-D displacement ΔP_q^{t_q→τ}.

This is the head of ``Preset.design == "fourrc"``, written from the paper before the 4RC code was
released; the released design's head is ``motion_decoder.py``.

``ΔP = D_m(Ẑ_q, T̂_τ, Ẑ_τ)``: the source frame's patch tokens are the queries, the target frame's
time token conditions the self-attention blocks through AdaLN, and cross-attention reads the
target frame's patch tokens.  The paper fixes the outline (K layers of alternating self- and
cross-attention, AdaLN time conditioning in the self-attention blocks, applied to the 4 DPT
feature layers, outputs fused by a DPT); everything below marked *choice* is ours.

Design
------
- **Levels.**  Appendix A: "we extract the feature tokens from the 19-th, 27-th, 33-rd, and 39-th
  blocks of the encoder.  We therefore apply the motion head to these layers, concatenate the
  resulting outputs, and fuse them through the DPT head".  The inputs are the same 4 out-layer
  features the geometry head reads, (B, 4, h, w, 2C).  Per level k there are separate input
  projections ``source_proj[k]`` and ``target_proj[k]`` = LayerNorm(2C) + Linear(2C → D) (*choice*:
  the levels differ in statistics, the shared transformer does not).
- **One transformer for all levels** (*choice*: "the motion head is applied to these layers"
  reads as one head), run as a single batch of 4·B sequences, level-major (index = k·B + b).
  K = ``preset.motion_layers`` (4) layers, width D = ``preset.motion_dim``, ``preset.motion_heads``
  heads (giant: 1536 / 16, as the paper).
- **Time conditioning.**  ``c = time_embed(T̂_τ)`` = LayerNorm(2C) + Linear(2C → D), shared by all
  layers; each layer maps ``SiLU(c)`` through its own Linear(D → 6D) to (shift, scale, gate) for the
  self-attention and for the MLP (DiT's adaLN-Zero, Peebles & Xie 2023).
- **Layer** (pre-norm residual; N = h·w tokens of the source frame, M = h·w of the target):

  1. ``x += gate_msa · SelfAttn(LN(x)·(1 + scale_msa) + shift_msa)`` over the source tokens;
  2. ``x += CrossAttn(LN_q(x), LN_kv(z_τ))`` from the source tokens to the target tokens (pre-LN on
     both sides, not modulated);
  3. ``x += gate_mlp · MLP(LN(x)·(1 + scale_mlp) + shift_mlp)``, MLP 4x with exact GELU.

  The modulated LayerNorms have no affine parameters (DiT).  Both attentions use qk-norm
  (per-head LayerNorm on q and k, before RoPE, as the encoder) and 2-D RoPE (frequency 100) on the
  integer (y, x) patch positions.  Source and target frames share the patch grid, so in the
  cross-attention RoPE makes the logits depend on the relative offset between a source and a
  target patch: a locality prior for matching (*choice*).
- **Fusion.**  The 4 level outputs, (B, h, w, D) each, go through a DPT with the same blocks as the
  DualDPT main branch (own weights; token LayerNorm(D), which also serves as the transformer's
  final norm; UV positional embedding) to 4 channels at (14h, 14w): ΔP xyz (linear, world
  coordinates, the frame of the geometry head's ``points``) and a confidence (expp1).
- **Initialisation.**  adaLN-Zero: every modulation Linear is zero, so each layer starts as
  cross-attention + identity, and the ΔP rows of the last DPT conv are zero, so an untrained head
  predicts ΔP = 0 exactly (static-scene prior; training starts from the DA3 geometry).
- **Zero-motion rule.**  P_i(τ) = P_i + ΔP; for τ = t_i the displacement is zero *by definition*.
  The composed model (``fourrc.model.fourrc``) returns zeros without running this head in that case;
  the head itself does not special-case it.

Runs in fp32 even under autocast (like the other heads).  Export-friendly: sizes come from tensor
shapes, SDPA, no data-dependent control flow.
"""

from __future__ import annotations

from collections.abc import Sequence

import torch
import torch.nn.functional as F
from torch import nn

from ..layers import Attention, Mlp, PositionGetter, RotaryPositionEmbedding2D
from .dpt import DPT, PATCH_SIZE

NUM_LEVELS = 4


def modulate(x: torch.Tensor, shift: torch.Tensor, scale: torch.Tensor) -> torch.Tensor:
    """AdaLN modulation ``x·(1 + scale) + shift``; x (B, N, D), shift/scale (B, 1, D)."""
    return x * (1.0 + scale) + shift


class CrossAttention(nn.Module):
    """Multi-head cross-attention with qk-norm and 2-D RoPE.

    ``forward(x (B, N, D), memory (B, M, D), pos_q (B|1, N, 2), pos_k (B|1, M, 2)) -> (B, N, D)``.
    Names: ``q``, ``kv`` (fused), ``q_norm``, ``k_norm``, ``proj``.
    """

    def __init__(
        self, dim: int, num_heads: int, qk_norm: bool = True, rope: RotaryPositionEmbedding2D | None = None
    ) -> None:
        super().__init__()
        if dim % num_heads:
            raise ValueError(f"dim {dim} is not divisible by num_heads {num_heads}")
        self.num_heads = num_heads
        self.head_dim = dim // num_heads
        self.q = nn.Linear(dim, dim)
        self.kv = nn.Linear(dim, 2 * dim)
        self.q_norm = nn.LayerNorm(self.head_dim) if qk_norm else nn.Identity()
        self.k_norm = nn.LayerNorm(self.head_dim) if qk_norm else nn.Identity()
        self.proj = nn.Linear(dim, dim)
        self.rope = rope

    def forward(
        self,
        x: torch.Tensor,
        memory: torch.Tensor,
        pos_q: torch.Tensor | None = None,
        pos_k: torch.Tensor | None = None,
    ) -> torch.Tensor:
        B, N, D = x.shape
        M = memory.shape[1]
        q = self.q(x).reshape(B, N, self.num_heads, self.head_dim).transpose(1, 2)
        kv = self.kv(memory).reshape(B, M, 2, self.num_heads, self.head_dim).permute(2, 0, 3, 1, 4)
        k, v = kv.unbind(0)
        q, k = self.q_norm(q), self.k_norm(k)
        if self.rope is not None and pos_q is not None and pos_k is not None:
            table_q = self.rope.table(pos_q, self.head_dim, q.dtype)
            table_k = table_q if pos_k is pos_q else self.rope.table(pos_k, self.head_dim, k.dtype)
            q, k = self.rope.rotate(q, table_q), self.rope.rotate(k, table_k)
        out = F.scaled_dot_product_attention(q, k, v)
        return self.proj(out.transpose(1, 2).reshape(B, N, D))


class MotionBlock(nn.Module):
    """One motion-decoder layer: adaLN-modulated self-attention, cross-attention, adaLN MLP.

    ``forward(x (B, N, D), memory (B, M, D), cond (B, D), pos (1|B, N, 2)) -> (B, N, D)``
    (source and target share the grid, so one position tensor serves both).
    """

    def __init__(self, dim: int, num_heads: int, mlp_ratio: float, rope: RotaryPositionEmbedding2D) -> None:
        super().__init__()
        self.norm1 = nn.LayerNorm(dim, elementwise_affine=False, eps=1e-6)
        self.attn = Attention(dim, num_heads, qkv_bias=True, qk_norm=True, rope=rope)
        self.norm_q = nn.LayerNorm(dim, eps=1e-6)
        self.norm_kv = nn.LayerNorm(dim, eps=1e-6)
        self.cross_attn = CrossAttention(dim, num_heads, qk_norm=True, rope=rope)
        self.norm2 = nn.LayerNorm(dim, elementwise_affine=False, eps=1e-6)
        self.mlp = Mlp(dim, int(dim * mlp_ratio), dim)
        self.adaLN_modulation = nn.Sequential(nn.SiLU(), nn.Linear(dim, 6 * dim))

    def forward(self, x: torch.Tensor, memory: torch.Tensor, cond: torch.Tensor, pos: torch.Tensor) -> torch.Tensor:
        shift_msa, scale_msa, gate_msa, shift_mlp, scale_mlp, gate_mlp = self.adaLN_modulation(cond)[:, None].chunk(
            6, dim=-1
        )
        x = x + gate_msa * self.attn(modulate(self.norm1(x), shift_msa, scale_msa), pos)
        x = x + self.cross_attn(self.norm_q(x), self.norm_kv(memory), pos, pos)
        x = x + gate_mlp * self.mlp(modulate(self.norm2(x), shift_mlp, scale_mlp))
        return x


class MotionHead(nn.Module):
    """``MotionHead(feature_dim=2C, dim=D, num_heads, depth=K, features, out_channels)`` (or
    :meth:`from_preset`).

    ``forward(source_tokens (B, 4, h, w, 2C), target_tokens (B, 4, h, w, 2C),
    target_time_token (B, 4, 2C), the time token of each out layer, of which this head reads the
    last) -> dict(motion (B, H, W, 3), motion_conf (B, H, W))`` with
    H = 14h, W = 14w; ``motion`` = ΔP (linear, world frame), ``motion_conf`` = exp(·) + 1.
    Pair b of the batch is (source b, target b).  See the module docstring for the design.
    """

    def __init__(
        self,
        feature_dim: int,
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
        self.patch_size = patch_size
        self.source_proj = nn.ModuleList(
            [nn.Sequential(nn.LayerNorm(feature_dim), nn.Linear(feature_dim, dim)) for _ in range(NUM_LEVELS)]
        )
        self.target_proj = nn.ModuleList(
            [nn.Sequential(nn.LayerNorm(feature_dim), nn.Linear(feature_dim, dim)) for _ in range(NUM_LEVELS)]
        )
        self.time_embed = nn.Sequential(nn.LayerNorm(feature_dim), nn.Linear(feature_dim, dim))
        self.rope = RotaryPositionEmbedding2D(frequency=rope_freq)
        self.blocks = nn.ModuleList([MotionBlock(dim, num_heads, mlp_ratio, self.rope) for _ in range(depth)])
        self.dpt = DPT(dim, features, out_channels, output_dim=4, patch_size=patch_size)
        self._position_getter = PositionGetter()
        self.reset_zero_init()

    @classmethod
    def from_preset(cls, preset) -> MotionHead:
        """From a ``fourrc.model.presets.Preset`` (``feature_dim``, ``motion_dim``, ``motion_heads``,
        ``motion_layers``, ``dpt_features``, ``dpt_out_channels``, ``mlp_ratio``, ``rope_freq``)."""
        return cls(
            feature_dim=2 * preset.embed_dim,
            dim=preset.motion_dim,
            num_heads=preset.motion_heads,
            depth=preset.motion_layers,
            features=preset.head_features,
            out_channels=tuple(preset.head_out_channels),
            mlp_ratio=getattr(preset, "mlp_ratio", 4.0),
            rope_freq=getattr(preset, "rope_freq", 100.0),
        )

    @torch.no_grad()
    def reset_zero_init(self) -> None:
        """adaLN-Zero (all modulation Linears) and the ΔP rows of the last DPT conv to zero."""
        for blk in self.blocks:
            nn.init.zeros_(blk.adaLN_modulation[-1].weight)
            nn.init.zeros_(blk.adaLN_modulation[-1].bias)
        last = self.dpt.scratch.output_conv2[-1]
        last.weight[:3].zero_()
        last.bias[:3].zero_()

    def _embed_levels(self, tokens: torch.Tensor, proj: nn.ModuleList) -> torch.Tensor:
        # (B, 4, h, w, 2C) -> (4·B, h·w, D), level-major.
        B, L, h, w, _ = tokens.shape
        levels = [proj[k](tokens[:, k].reshape(B, h * w, -1)) for k in range(NUM_LEVELS)]
        return torch.stack(levels, dim=0).reshape(NUM_LEVELS * B, h * w, self.dim)

    def forward(
        self, source_tokens: torch.Tensor, target_tokens: torch.Tensor, target_time_token: torch.Tensor
    ) -> dict[str, torch.Tensor]:
        with torch.autocast(device_type=source_tokens.device.type, enabled=False):
            source_tokens = source_tokens.float()
            target_tokens = target_tokens.float()
            target_time_token = target_time_token[:, -1].float()
            B, _, h, w, _ = source_tokens.shape
            x = self._embed_levels(source_tokens, self.source_proj)
            memory = self._embed_levels(target_tokens, self.target_proj)
            cond = self.time_embed(target_time_token)  # (B, D)
            cond = cond[None].expand(NUM_LEVELS, B, self.dim).reshape(NUM_LEVELS * B, self.dim)
            pos = self._position_getter(1, h, w, device=x.device)  # (1, h·w, 2), broadcast over 4·B
            for blk in self.blocks:
                x = blk(x, memory, cond, pos)
            levels = x.reshape(NUM_LEVELS, B, h, w, self.dim).unbind(0)
            logits = self.dpt(list(levels))  # (B, 4, H, W)
            motion = logits[:, :3].permute(0, 2, 3, 1).contiguous()
            motion_conf = torch.exp(logits[:, 3]) + 1.0
            return {"motion": motion, "motion_conf": motion_conf}
