"""The any-view ViT encoder: DA3's DINOv2 backbone with alternating frame-wise / global attention,
plus the 4RC time token.

Exactly DA3's ``DinoVisionTransformer._get_intermediate_layers_not_chunked`` +
``get_intermediate_layers`` when built without a time token:

- patch embed (14x14 conv), cls token, learned 37x37 pos-embed resized by bicubic interpolation with
  the 0.1 scale-factor offset, antialias off, in fp32 (skipped at exactly 518x518);
- block i is global (one attention over all S views) iff i >= alt_start and i odd, else frame-wise;
  qk-norm and RoPE from alt_start on; RoPE positions: frame-wise (y+1, x+1) for patches, (0, 0) for
  token 0; global: every patch (1, 1), token 0 (0, 0);
- at block alt_start token slot 0 (the cls token) is *overwritten* by the camera token: the learned
  reference token for view 0 and the learned source token for the others, or the per-view
  CameraEncoder tokens when poses are given;
- for S >= 3 without poses, a reference view is selected from the cls tokens at the start of block
  alt_start - 1 and moved to position 0 (``reference_view.py``); all outputs are restored to the
  input order, and the chosen view (whose camera defines the world frame) is reported;
- out-layer feature = [previous frame-wise output (un-normalised) ‖ this global output normalised
  by the final LayerNorm (eps 1e-5)], token 0 removed; camera token = token 0 of the
  un-normalised concatenation.  Block LNs eps 1e-6, qk-norm eps 1e-5.

**Time token (4RC, paper §3.2).**  With ``time_token=True`` every view gets a time token at block
alt_start, at the same moment the camera token is written: it is *inserted* right after the camera
token (token 1; the patches follow from token 2), with RoPE position (0, 0) like the camera token,
and takes part in both frame-wise and global attention from there on.  What it is depends on the
preset's design:

- released 4RC (``design="4rc"``): one learned parameter ``time_token`` (1, 1, C), the same for
  every frame (the official ``DinoVisionTransformer``; the frame's time is recovered by attention);
- fourrc's first design: the embedded normalised timestamp (``time_embedding.py``).

Blocks < alt_start are exactly DINOv2/DA3 either way.  The encoded time token of each out layer is
token 1 of the un-normalised [local ‖ global] concatenation (2C), like the camera token; the
released motion decoder reads the global half of all four, fourrc's the last one whole.
"""

from __future__ import annotations

from dataclasses import dataclass

import torch
import torch.nn.functional as F
from torch import nn

from .layers import Block, PatchEmbed, PositionGetter, RotaryPositionEmbedding2D
from .presets import Preset, get_preset
from .reference_view import REF_SELECTION_MIN_VIEWS, gather_views, inverse_index, reorder_index, select_reference_view
from .time_embedding import TimeEmbedding


@dataclass
class EncoderOutput:
    """``patch_tokens`` (B, S, 4, h, w, 2C); ``camera_token`` (B, S, 2C) of the last out layer;
    ``time_token`` (B, S, 4, 2C) (one per out layer) or None; ``reference_view`` (B,) long, the view
    in input order that got the reference camera token (the world frame)."""

    patch_tokens: torch.Tensor
    camera_token: torch.Tensor
    time_token: torch.Tensor | None
    reference_view: torch.Tensor


class AnyViewEncoder(nn.Module):
    """Parameter names equal DA3's ``backbone.pretrained.*`` (``cls_token``, ``camera_token``,
    ``pos_embed``, ``patch_embed.proj``, ``blocks.{i}``, ``norm``) plus ``time_token`` (released
    design; the official ``backbone.pretrained.time_token``) or ``time_embed.*`` (fourrc's).

    ``forward(images (B, S, 3, H, W) normalised as the design wants, timestamps (B, S) seconds |
    None (unused by the released design), cam_tokens (B, S, C) | None,
    ref_view_strategy="saddle_balanced") -> EncoderOutput``.
    """

    def __init__(self, preset: str | Preset, time_token: bool = True) -> None:
        super().__init__()
        p = get_preset(preset)
        self.preset = p
        C = p.embed_dim
        self.embed_dim = C
        self.patch_size = p.patch_size
        self.alt_start = p.alt_start
        self.out_layers = tuple(p.out_layers)
        # An out layer's frame-wise half comes from block i-1; it must already carry the time token.
        assert min(self.out_layers) - 1 >= p.alt_start, "first out layer must follow a local block >= alt_start"
        self.grid = p.img_size // p.patch_size  # 37
        self.patch_embed = PatchEmbed(p.patch_size, 3, C)
        self.cls_token = nn.Parameter(torch.zeros(1, 1, C))
        self.camera_token = nn.Parameter(torch.randn(1, 2, C))  # [reference, source]
        self.pos_embed = nn.Parameter(torch.zeros(1, self.grid * self.grid + 1, C))
        self.rope = RotaryPositionEmbedding2D(p.rope_freq)
        self.position_getter = PositionGetter()
        self.blocks = nn.ModuleList(
            Block(
                C,
                p.num_heads,
                mlp_ratio=p.mlp_ratio,
                ffn=p.ffn,
                init_values=1.0,
                norm_eps=1e-6,
                qk_norm=i >= p.alt_start,
                rope=self.rope if i >= p.alt_start else None,
            )
            for i in range(p.depth)
        )
        self.norm = nn.LayerNorm(C)  # default eps 1e-5, as DA3 (DINOv2 uses 1e-6)
        self.time_embed = TimeEmbedding(C) if time_token and not p.released_design else None
        self.time_token = nn.Parameter(torch.randn(1, 1, C)) if time_token and p.released_design else None
        nn.init.trunc_normal_(self.pos_embed, std=0.02)
        nn.init.normal_(self.cls_token, std=1e-6)

    @property
    def has_time_token(self) -> bool:
        return self.time_embed is not None or self.time_token is not None

    def is_global(self, i: int) -> bool:
        return i >= self.alt_start and i % 2 == 1

    def interpolate_pos_encoding(self, h: int, w: int) -> torch.Tensor:
        """``(1, 1 + h*w, C)``: the pos-embed table resized to an h x w patch grid (DINOv2 recipe)."""
        M = self.grid
        if h == M and w == M:  # DA3: token count == 1370 and H == W, i.e. 518x518
            return self.pos_embed
        pe = self.pos_embed.float()
        patch = pe[:, 1:].reshape(1, M, M, -1).permute(0, 3, 1, 2)
        # Scale factor (not size) with DINOv2's historical 0.1 offset, for bit-compatibility.
        patch = F.interpolate(patch, scale_factor=((h + 0.1) / M, (w + 0.1) / M), mode="bicubic", antialias=False)
        assert patch.shape[-2:] == (h, w), (patch.shape, h, w)
        patch = patch.permute(0, 2, 3, 1).reshape(1, h * w, -1)
        return torch.cat((pe[:, :1], patch), dim=1)

    def prepare_tokens(self, images: torch.Tensor) -> torch.Tensor:
        """``(B, S, 3, H, W) -> (B, S, 1 + h*w, C)``: cls + patch tokens with positional embedding."""
        B, S, _, H, W = images.shape
        p = self.patch_size
        x = self.patch_embed(images.reshape(B * S, 3, H, W))
        x = torch.cat((self.cls_token.expand(B * S, -1, -1).to(x.dtype), x), dim=1)
        x = x + self.interpolate_pos_encoding(H // p, W // p).to(x.dtype)
        return x.reshape(B, S, x.shape[1], -1)

    def positions(self, h: int, w: int, extra: int, device: torch.device) -> tuple[torch.Tensor, torch.Tensor]:
        """RoPE positions for one view, ``(1, 1 + extra + h*w, 2)`` each: (frame-wise, global);
        the camera token and the ``extra`` (time) token at (0, 0)."""
        patch = self.position_getter(1, h, w, device) + 1
        special = torch.zeros(1, 1 + extra, 2, dtype=patch.dtype, device=device)
        local = torch.cat([special, patch], dim=1)
        glob = torch.cat([special, torch.ones_like(patch)], dim=1)
        return local, glob

    def forward(
        self,
        images: torch.Tensor,
        timestamps: torch.Tensor | None = None,
        cam_tokens: torch.Tensor | None = None,
        ref_view_strategy: str = "saddle_balanced",
    ) -> EncoderOutput:
        B, S, _, H, W = images.shape
        p = self.patch_size
        h, w = H // p, W // p
        C = self.embed_dim
        device = images.device
        time_tok = None
        if self.time_token is not None:
            time_tok = self.time_token.expand(B, S, C)
        elif self.time_embed is not None:
            if timestamps is None:
                raise ValueError("this encoder has a time token: pass timestamps (B, S) in seconds")
            time_tok = self.time_embed(timestamps.reshape(B, S).to(device))  # (B, S, C) fp32
        if cam_tokens is not None and cam_tokens.shape != (B, S, C):
            raise ValueError(f"cam_tokens must be {(B, S, C)}, got {tuple(cam_tokens.shape)}")

        x = self.prepare_tokens(images)
        extra = 1 if time_tok is not None else 0
        pos_l1, pos_g1 = self.positions(h, w, extra, device)
        pos_local = pos_l1.expand(B * S, -1, -1)
        pos_global = pos_g1.repeat(1, S, 1).expand(B, -1, -1)

        order = None
        local_x = x
        outs: list[torch.Tensor] = []
        last_out = max(self.out_layers)
        for i, blk in enumerate(self.blocks):
            if i == self.alt_start - 1 and S >= REF_SELECTION_MIN_VIEWS and cam_tokens is None:
                ref = select_reference_view(x[:, :, 0], ref_view_strategy)
                order = reorder_index(ref, S)
                x, local_x = gather_views(x, order), gather_views(local_x, order)
            if i == self.alt_start:
                if cam_tokens is None:
                    cam = torch.cat(
                        (self.camera_token[:, :1].expand(B, 1, C), self.camera_token[:, 1:].expand(B, S - 1, C)), dim=1
                    )
                else:
                    cam = cam_tokens
                parts = [cam[:, :, None].to(x.dtype)]
                if time_tok is not None:
                    t = gather_views(time_tok, order) if order is not None else time_tok
                    parts.append(t[:, :, None].to(x.dtype))
                x = torch.cat([*parts, x[:, :, 1:]], dim=2)
            N = x.shape[2]
            if self.is_global(i):
                pos = pos_global if i >= self.alt_start else None
                x = blk(x.reshape(B, S * N, C), pos=pos).reshape(B, S, N, C)
            else:
                pos = pos_local if i >= self.alt_start else None
                x = blk(x.reshape(B * S, N, C), pos=pos).reshape(B, S, N, C)
                local_x = x
            if i in self.out_layers:
                outs.append(torch.cat((local_x, x), dim=-1))
            if i == last_out:
                break  # later blocks feed no output

        restore = inverse_index(order) if order is not None else None
        if restore is not None:
            outs = [gather_views(o, restore) for o in outs]
        first = 1 + extra  # patches start after the camera (and time) token
        feats = [torch.cat((o[:, :, first:, :C], self.norm(o[:, :, first:, C:])), dim=-1) for o in outs]
        patch_tokens = torch.stack(feats, dim=2).reshape(B, S, len(feats), h, w, 2 * C)
        camera_token = outs[-1][:, :, 0].contiguous()
        time_out = torch.stack([o[:, :, 1] for o in outs], dim=2) if time_tok is not None else None
        reference_view = order[:, 0].clone() if order is not None else torch.zeros(B, dtype=torch.long, device=device)
        return EncoderOutput(patch_tokens.contiguous(), camera_token, time_out, reference_view)
