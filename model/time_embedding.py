"""fourrc's timestamp time token (paper §3.2): what it encodes and where it enters the encoder.

The paper appends "a dedicated time token T_i" to each view's tokens and uses the encoded token
as the AdaLN condition of the motion head; it does not say how time is encoded.  Our documented
choices:

- **Normalised time.**  Timestamps t_i in seconds are normalised over the clip,
  ``u_i = (t_i - t_min) / (t_max - t_min)`` (0 when all are equal), so the encoding is invariant
  to the frame rate and to the clip's start offset: the same motion sampled at 15 or 30 fps, or
  cut from the middle of a video, gets the same conditioning.  Training samples frames "in strict
  temporal order with a random interval of 1 to 5 frames" (appendix A), i.e. clips of varying
  duration, which the relative time covers.
- **Embedding.**  ``u`` gets sinusoidal features with log-spaced angular frequencies
  ``pi * 2^(k * log2(max_freq) / (F - 1))``, k = 0..F-1 (F = 64, from pi to 1024 pi, so steps down
  to ~1/1000 of a clip remain distinguishable), [sin ‖ cos] -> 2F, then an MLP (Linear, SiLU,
  Linear) to C, added to a learned base token.  Computed in fp32.
- **Placement** (see ``encoder.py``): inserted after the camera token of every view at block
  ``alt_start`` (when the camera token overwrites slot 0), with RoPE position (0, 0) like the
  camera token, as the released 4RC places its learned token; blocks < alt_start are exactly
  DINOv2/DA3 and a DA3 checkpoint initialises everything but this module.

This is fourrc's first design (``Preset.design == "fourrc"``).  The released 4RC uses one learned
token instead, the same for every frame (``AnyViewEncoder.time_token``).
"""

from __future__ import annotations

import math

import torch
from torch import nn

from .layers import Mlp


def normalize_timestamps(timestamps: torch.Tensor) -> torch.Tensor:
    """``(B, S)`` seconds -> ``(B, S)`` in [0, 1] per clip (row); 0 where a clip's timestamps are
    all equal (one frame, or no time information)."""
    t = timestamps.to(torch.float64)  # seconds of a long video lose precision in fp32 differences
    t0 = t.min(dim=-1, keepdim=True).values
    span = t.max(dim=-1, keepdim=True).values - t0
    u = torch.where(span > 0, (t - t0) / torch.where(span > 0, span, torch.ones_like(span)), torch.zeros_like(t))
    return u.to(torch.float32)


class TimeEmbedding(nn.Module):
    """``forward(timestamps (B, S) seconds) -> (B, S, C)`` float32 time tokens (before the encoder
    blocks).  Parameters: ``base_token`` (C,), ``mlp.fc1`` (C, 2F), ``mlp.fc2`` (C, C)."""

    def __init__(self, dim: int, num_freqs: int = 64, max_freq: float = 1024.0) -> None:
        super().__init__()
        self.dim = dim
        self.num_freqs = num_freqs
        exps = torch.arange(num_freqs, dtype=torch.float64) * (math.log2(max_freq) / max(num_freqs - 1, 1))
        self.register_buffer("freqs", (math.pi * 2.0**exps).to(torch.float32), persistent=False)
        self.base_token = nn.Parameter(torch.zeros(dim))
        self.mlp = Mlp(2 * num_freqs, dim, dim, act_layer=nn.SiLU)
        nn.init.normal_(self.base_token, std=0.02)

    def features(self, timestamps: torch.Tensor) -> torch.Tensor:
        """``(B, S)`` seconds -> ``(B, S, 2F)`` sinusoidal features of the normalised time."""
        ang = normalize_timestamps(timestamps)[..., None] * self.freqs.to(timestamps.device)
        return torch.cat((ang.sin(), ang.cos()), dim=-1)

    def forward(self, timestamps: torch.Tensor) -> torch.Tensor:
        with torch.autocast(device_type=timestamps.device.type, enabled=False):
            feats = self.features(timestamps).to(self.base_token.dtype)
            return self.base_token + self.mlp(feats)
