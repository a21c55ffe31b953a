"""DPT building blocks shared by the geometry head (DualDPT) and the motion head (DA3 ``model/dpt.py``,
``model/utils/head_utils.py``).

Everything here reproduces Depth Anything 3's numerics and parameter names:

- :class:`ResidualConvUnit`: ReLU, conv3x3, ReLU, conv3x3, plus the skip of the *un-activated*
  input.  DA3 builds its ReLU with ``inplace=False``; VGGT's in-place ReLU would overwrite the input
  and make the skip add ReLU(x), which is a different function.
- :class:`FeatureFusionBlock`: ``resConfUnit1`` (lateral, absent in ``refinenet4``), ``resConfUnit2``,
  bilinear upsample (``align_corners=True``) to the next level's size or x2, then the 1x1
  ``out_conv``.
- :func:`make_scratch`: ``layer{1..4}_rn``, 3x3 convs without bias to ``features`` channels.
- The UV positional embedding, added to each level's features after its projection and to the
  fused map after its upsampling, as DA3's heads do: :func:`add_uv_pos_embed` computes it by
  axis (:func:`uv_axes`, :func:`make_sincos_pos_embed`); :func:`create_uv_grid` and
  :func:`position_grid_to_embed` are DA3's full-grid form, kept as the definition it is tested
  equal to.
- :class:`DPT`: a single-branch DPT (DA3's ``DPT`` with ``pos_embed=True`` and the token LayerNorm,
  no sky head), used by the motion head.  DualDPT's main branch is the same computation.

Export notes: sizes are read from tensor shapes only, and the floats derived from them (aspect
ratio, grid spans) are computed as 0-d tensors, because Python float arithmetic on symbolic sizes
does not survive ``torch.export`` (``int / int`` on SymInts fails to trace).  The UV grid is built
with an ``arange`` formula, which equals DA3's ``linspace`` up to fp32 rounding (~1e-7).
"""

from __future__ import annotations

from collections.abc import Sequence

import torch
import torch.nn.functional as F
from torch import nn

PATCH_SIZE = 14
UV_EMBED_RATIO = 0.1  # DA3 ``_add_pos_embed(..., ratio=0.1)``
UV_OMEGA_0 = 100.0  # DA3 ``position_grid_to_embed(..., omega_0=100)``


# --------------------------------------------------------------------------------------------
# UV positional embedding
# --------------------------------------------------------------------------------------------


def _as_scalar(value, like_device, dtype=torch.float32) -> torch.Tensor:
    """A Python number, SymInt or 0-d tensor as a 0-d float tensor (export-safe)."""
    if isinstance(value, torch.Tensor):
        return value.to(device=like_device, dtype=dtype)
    return torch.full((), value, dtype=dtype, device=like_device)


def uv_axes(width, height, aspect_ratio=None, device: torch.device | str | None = None):
    """The two axes of :func:`create_uv_grid`: ``u (width,)`` and ``v (height,)``, fp32."""
    wf = _as_scalar(width, device)
    hf = _as_scalar(height, device)
    a = wf / hf if aspect_ratio is None else _as_scalar(aspect_ratio, device)
    diag = torch.sqrt(a * a + 1.0)
    span_x = a / diag
    span_y = 1.0 / diag
    xs = torch.arange(width, device=device, dtype=torch.float32)
    ys = torch.arange(height, device=device, dtype=torch.float32)
    u = span_x * (2.0 * xs - (wf - 1.0)) / wf
    v = span_y * (2.0 * ys - (hf - 1.0)) / hf
    return u, v


def create_uv_grid(
    width,
    height,
    aspect_ratio=None,
    dtype: torch.dtype | None = None,
    device: torch.device | str | None = None,
) -> torch.Tensor:
    """Normalised UV grid (DA3 ``create_uv_grid``; note: *width first*, as upstream).

    Returns ``(height, width, 2)`` with channel 0 = x (u) and channel 1 = y (v):
    ``x_i = span_x * (2i - (width-1)) / width`` for i = 0..width-1, spanning
    ±span_x·(width−1)/width, and likewise y with ``height``; ``span_x = a/√(a²+1)``,
    ``span_y = 1/√(a²+1)`` with ``a = aspect_ratio`` (default width/height).  This is the closed
    form of DA3's ``linspace(-span·(n−1)/n, span·(n−1)/n, n)``.

    ``width``/``height`` may be ints or symbolic sizes; ``aspect_ratio`` a float or a 0-d tensor.
    """
    u, v = uv_axes(width, height, aspect_ratio, device)
    uu, vv = torch.meshgrid(u, v, indexing="xy")  # (height, width) each
    grid = torch.stack((uu, vv), dim=-1)
    return grid if dtype is None else grid.to(dtype)


def make_sincos_pos_embed(embed_dim: int, pos: torch.Tensor, omega_0: float = UV_OMEGA_0) -> torch.Tensor:
    """1-D sinusoidal embedding (DA3 ``make_sincos_pos_embed``).

    ``pos (...)`` -> ``(M, embed_dim)`` with M = pos.numel(): ``[sin(pos·ω_j), cos(pos·ω_j)]`` for
    j = 0..embed_dim/2−1, ``ω_j = omega_0^(−j/(embed_dim/2))``.  fp32.
    """
    if embed_dim % 2:
        raise ValueError(f"embed_dim must be even, got {embed_dim}")
    omega = torch.arange(embed_dim // 2, dtype=torch.float32, device=pos.device) / (embed_dim / 2.0)
    omega = 1.0 / omega_0**omega
    out = pos.reshape(-1, 1).float() * omega[None]  # (M, D/2) outer product
    return torch.cat([torch.sin(out), torch.cos(out)], dim=1)


def position_grid_to_embed(pos_grid: torch.Tensor, embed_dim: int, omega_0: float = UV_OMEGA_0) -> torch.Tensor:
    """``pos_grid (H, W, 2)`` -> ``(H, W, embed_dim)``: the x channels (embed_dim/2: sin then cos)
    followed by the y channels (DA3 ``position_grid_to_embed``).  embed_dim must be a multiple of 4."""
    H, W = pos_grid.shape[0], pos_grid.shape[1]
    flat = pos_grid.reshape(-1, 2)
    emb_x = make_sincos_pos_embed(embed_dim // 2, flat[:, 0], omega_0)
    emb_y = make_sincos_pos_embed(embed_dim // 2, flat[:, 1], omega_0)
    return torch.cat([emb_x, emb_y], dim=-1).reshape(H, W, embed_dim)


def add_uv_pos_embed(x: torch.Tensor, aspect_ratio, ratio: float = UV_EMBED_RATIO) -> torch.Tensor:
    """DA3 ``_add_pos_embed``: ``x (B, C, h, w)`` + ratio · UV embedding of the (h, w) grid.

    ``aspect_ratio`` is the *image's* W/H (the same at every pyramid level, as in DA3).

    Computed by axis: the embedding's first C/2 channels depend on the column only and the last
    C/2 on the row only (:func:`position_grid_to_embed`), so the sines are taken over w + h
    positions and broadcast in the adds instead of over h·w (the shipped geometry head at 252 px
    runs 1.22x faster for it).  ``(x + e_x) + 0`` and ``(x + 0) + e_y`` are DA3's ``x + e`` bit for bit.
    """
    h, w, C = x.shape[-2], x.shape[-1], x.shape[1]
    u, v = (t.to(x.dtype) for t in uv_axes(w, h, aspect_ratio, x.device))  # DA3 makes the grid in x's dtype
    ex = make_sincos_pos_embed(C // 2, u).to(x.dtype) * ratio  # (w, C/2)
    ey = make_sincos_pos_embed(C // 2, v).to(x.dtype) * ratio  # (h, C/2)
    by_column = torch.cat([ex, torch.zeros_like(ex)], dim=1).transpose(0, 1)[:, None, :]  # (C, 1, w)
    by_row = torch.cat([torch.zeros_like(ey), ey], dim=1).transpose(0, 1)[:, :, None]  # (C, h, 1)
    return x + by_column + by_row


def image_aspect_ratio(h, w, device=None) -> torch.Tensor:
    """The image aspect ratio W/H = (14w)/(14h) as a 0-d fp32 tensor, from the patch grid."""
    return _as_scalar(w, device) / _as_scalar(h, device)


# --------------------------------------------------------------------------------------------
# Fusion blocks
# --------------------------------------------------------------------------------------------


class ResidualConvUnit(nn.Module):
    """``skip + conv2(relu(conv1(relu(x))))``; ``(B, F, h, w) -> (B, F, h, w)``.

    ``skip`` is the raw input ``x`` (DA3, whose ReLU is not in-place), or ``relu(x)`` with
    ``skip_activated=True``: the VGGT-style DPT that the released 4RC uses as its track head builds
    the unit with an in-place ReLU, which overwrites the input before the skip adds it.
    """

    def __init__(self, features: int, skip_activated: bool = False) -> None:
        super().__init__()
        self.conv1 = nn.Conv2d(features, features, 3, 1, 1, bias=True)
        self.conv2 = nn.Conv2d(features, features, 3, 1, 1, bias=True)
        self.activation = nn.ReLU(inplace=False)
        self.skip_activated = skip_activated

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        a = self.activation(x)
        out = self.conv2(self.activation(self.conv1(a)))
        return out + (a if self.skip_activated else x)


class FeatureFusionBlock(nn.Module):
    """Top-down fusion (DA3 ``FeatureFusionBlock`` with ``expand=False``, ``align_corners=True``).

    ``forward(x (B, F, h, w), lateral (B, F, h, w) | None, size (H', W') | None) -> (B, F, H', W')``:
    ``y = x + resConfUnit1(lateral)`` (when the block has a residual unit and a lateral is given),
    ``y = resConfUnit2(y)``, bilinear resize to ``size`` (x2 when None), ``out_conv`` 1x1.
    """

    def __init__(self, features: int, has_residual: bool = True, skip_activated: bool = False) -> None:
        super().__init__()
        self.has_residual = has_residual
        if has_residual:
            self.resConfUnit1 = ResidualConvUnit(features, skip_activated)
        self.resConfUnit2 = ResidualConvUnit(features, skip_activated)
        self.out_conv = nn.Conv2d(features, features, 1, 1, 0, bias=True)

    def forward(self, x: torch.Tensor, lateral: torch.Tensor | None = None, size=None) -> torch.Tensor:
        y = x
        if self.has_residual and lateral is not None:
            y = y + self.resConfUnit1(lateral)
        y = self.resConfUnit2(y)
        if size is None:
            # The same values as DA3's explicit size 2x (align-corners sampling depends on the
            # sizes only), but a constant x2 lets ONNX Runtime run it as its blocked-layout
            # (NCHWc) upsample beside the convs, which a Resize to a computed size is not.
            y = F.interpolate(y, scale_factor=2, mode="bilinear", align_corners=True)
        else:
            y = F.interpolate(y, size=size, mode="bilinear", align_corners=True)
        return self.out_conv(y)


def make_scratch(in_channels: Sequence[int], features: int) -> nn.Module:
    """``scratch`` container with ``layer{1..4}_rn``: conv3x3 (no bias) ``in_channels[k] -> features``."""
    scratch = nn.Module()
    for k, c in enumerate(in_channels):
        setattr(scratch, f"layer{k + 1}_rn", nn.Conv2d(c, features, 3, 1, 1, bias=False))
    return scratch


def make_projects(dim_in: int, out_channels: Sequence[int]) -> nn.ModuleList:
    """``projects[k]``: conv1x1 ``dim_in -> out_channels[k]`` (bias)."""
    return nn.ModuleList([nn.Conv2d(dim_in, oc, 1, 1, 0) for oc in out_channels])


def make_resize_layers(out_channels: Sequence[int]) -> nn.ModuleList:
    """Levels to a common pyramid: x4 (deconv 4/4), x2 (deconv 2/2), identity, /2 (conv3x3 s2)."""
    return nn.ModuleList(
        [
            nn.ConvTranspose2d(out_channels[0], out_channels[0], kernel_size=4, stride=4, padding=0),
            nn.ConvTranspose2d(out_channels[1], out_channels[1], kernel_size=2, stride=2, padding=0),
            nn.Identity(),
            nn.Conv2d(out_channels[3], out_channels[3], kernel_size=3, stride=2, padding=1),
        ]
    )


def make_fusion_chain(scratch: nn.Module, features: int, suffix: str = "", skip_activated: bool = False) -> None:
    """Adds ``refinenet{1..4}{suffix}`` to ``scratch`` (``refinenet4`` without resConfUnit1)."""
    for k in (1, 2, 3, 4):
        setattr(scratch, f"refinenet{k}{suffix}", FeatureFusionBlock(features, k != 4, skip_activated))


def run_fusion_chain(
    scratch: nn.Module, rn: Sequence[torch.Tensor], suffix: str = "", out_size=None
) -> list[torch.Tensor]:
    """Top-down fusion over ``rn`` = [l1_rn (4h..), l2_rn (2h..), l3_rn (h..), l4_rn (h/2..)].

    Returns the 4 fused maps coarse to fine: after refinenet4 (at l3's size), refinenet3 (l2's),
    refinenet2 (l1's) and refinenet1: x2 of l1's = (8h, 8w) for a DPT pyramid, or ``out_size``
    (Ho, Wo) when given (the scaled output: refinenet1's bilinear resampling goes straight to the
    asked size instead of x2; None is exactly DA3's computation).
    """
    l1, l2, l3, l4 = rn
    r4 = getattr(scratch, f"refinenet4{suffix}")
    r3 = getattr(scratch, f"refinenet3{suffix}")
    r2 = getattr(scratch, f"refinenet2{suffix}")
    r1 = getattr(scratch, f"refinenet1{suffix}")
    # l3 is twice l4 only for even grids (l4 = ceil(h/2)), so refinenet4 resizes to l3's size;
    # l2 and l1 are exactly 2x and 4x l3 (transposed convs of stride 2 and 4), so refinenet3 and
    # refinenet2 resize by a constant x2.
    out4 = r4(l4, None, size=l3.shape[2:])
    out3 = r3(out4, l3)
    out2 = r2(out3, l2)
    out1 = r1(out2, l1, size=out_size)
    return [out4, out3, out2, out1]


def tokens_to_pyramid(
    levels: Sequence[torch.Tensor],
    norm: nn.Module,
    projects: nn.ModuleList,
    resize_layers: nn.ModuleList,
    aspect_ratio: torch.Tensor,
) -> list[torch.Tensor]:
    """The shared front of every DA3 DPT: per level k, ``norm`` over tokens, to channels-first,
    ``projects[k]``, + UV embedding, ``resize_layers[k]``.

    ``levels``: 4 tensors (B, h, w, Cin) -> 4 maps (B, oc_k, s_k·h, s_k·w) with s = 4, 2, 1, 1/2.
    """
    out = []
    for k, x in enumerate(levels):
        x = norm(x).permute(0, 3, 1, 2).contiguous()  # (B, Cin, h, w)
        x = projects[k](x)
        x = add_uv_pos_embed(x, aspect_ratio)
        out.append(resize_layers[k](x))
    return out


def split_levels(feats) -> list[torch.Tensor]:
    """Accepts a (B, 4, h, w, Cin) tensor or a sequence of 4 (B, h, w, Cin) tensors."""
    if isinstance(feats, torch.Tensor):
        if feats.dim() != 5 or feats.shape[1] != 4:
            raise ValueError(f"expected (B, 4, h, w, C), got {tuple(feats.shape)}")
        return list(feats.unbind(1))
    feats = list(feats)
    if len(feats) != 4:
        raise ValueError(f"expected 4 levels, got {len(feats)}")
    return feats


class DPT(nn.Module):
    """Single-branch DPT over 4 token levels (DA3's DPT with ``norm_type="layer"``,
    ``pos_embed=True``, no sky head); the computation of DualDPT's main branch.

    ``forward(feats (B, 4, h, w, dim_in) | 4 x (B, h, w, dim_in)) -> (B, output_dim, 14h, 14w)``
    raw logits (the caller applies activations).  Names: ``norm``, ``projects``, ``resize_layers``,
    ``scratch.layer{1..4}_rn``, ``scratch.refinenet{1..4}``, ``scratch.output_conv1``,
    ``scratch.output_conv2.{0,2}`` (also the names of the released 4RC's ``DPTHead``, whose
    computation this is with ``skip_activated=True``, see :class:`ResidualConvUnit`).
    """

    def __init__(
        self,
        dim_in: int,
        features: int,
        out_channels: Sequence[int],
        output_dim: int,
        patch_size: int = PATCH_SIZE,
        skip_activated: bool = False,
    ) -> None:
        super().__init__()
        if len(out_channels) != 4:
            raise ValueError("out_channels must have 4 entries")
        self.patch_size = patch_size
        self.norm = nn.LayerNorm(dim_in)
        self.projects = make_projects(dim_in, out_channels)
        self.resize_layers = make_resize_layers(out_channels)
        self.scratch = make_scratch(out_channels, features)
        make_fusion_chain(self.scratch, features, skip_activated=skip_activated)
        self.scratch.output_conv1 = nn.Conv2d(features, features // 2, 3, 1, 1)
        self.scratch.output_conv2 = nn.Sequential(
            nn.Conv2d(features // 2, 32, 3, 1, 1),
            nn.ReLU(inplace=False),
            nn.Conv2d(32, output_dim, 1, 1, 0),
        )

    def forward(self, feats) -> torch.Tensor:
        levels = split_levels(feats)
        h, w = levels[0].shape[1], levels[0].shape[2]
        aspect = image_aspect_ratio(h, w, levels[0].device)
        pyr = tokens_to_pyramid(levels, self.norm, self.projects, self.resize_layers, aspect)
        sc = self.scratch
        rn = [sc.layer1_rn(pyr[0]), sc.layer2_rn(pyr[1]), sc.layer3_rn(pyr[2]), sc.layer4_rn(pyr[3])]
        fused = run_fusion_chain(sc, rn)[-1]  # (B, F, 8h, 8w)
        fused = sc.output_conv1(fused)
        fused = F.interpolate(
            fused, size=(h * self.patch_size, w * self.patch_size), mode="bilinear", align_corners=True
        )
        fused = add_uv_pos_embed(fused, aspect)
        return sc.output_conv2(fused)
