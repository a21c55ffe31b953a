"""DualDPT: DA3's any-view dense head (``model/dualdpt.py``), depth + ray map from 4 token levels.

Parameter names are DA3's ``head.*`` keys exactly, so that its checkpoints load as they are: ``norm``, ``projects.{0..3}``,
``resize_layers.{0,1,3}``, ``scratch.layer{1..4}_rn``, ``scratch.refinenet{1..4}``,
``scratch.refinenet{1..4}_aux``, ``scratch.output_conv1``, ``scratch.output_conv2.{0,2}``,
``scratch.output_conv1_aux.{0..3}.{0..4}``, ``scratch.output_conv2_aux.{0..3}.{0,2,5}``.

The LayerNorm inside ``output_conv2_aux`` is ONE module shared by the 4 aux levels, as in DA3
(whose ``ln_seq`` list is unpacked into all four Sequentials).  ``state_dict`` therefore lists it
four times, while DA3's safetensors files hold only ``output_conv2_aux.0.2.*`` (safetensors
de-duplicates shared storage).  A load-state-dict pre-hook fills the missing ``.{1,2,3}.2.*`` keys
from ``.0.2.*``, so a strict ``load_state_dict`` of a DA3 file works.

Computation skipped vs DA3 (same outputs): DA3 runs all four ``output_conv1_aux`` stacks but only
the finest level's result reaches the output; we run only ``output_conv1_aux[3]``.  The other
three stacks and ``output_conv2_aux.{0,1,2}`` keep their weights for key compatibility.
"""

from __future__ import annotations

from collections.abc import Sequence

import torch
import torch.nn.functional as F
from torch import nn

from .dpt import (
    PATCH_SIZE,
    add_uv_pos_embed,
    image_aspect_ratio,
    make_fusion_chain,
    make_projects,
    make_resize_layers,
    make_scratch,
    run_fusion_chain,
    split_levels,
    tokens_to_pyramid,
)

HEAD_FEATURES_2 = 32  # DA3 ``head_features_2``
AUX_LEVELS = 4


class Permute(nn.Module):
    """``x.permute(*dims)`` as a module (DA3 ``head_utils.Permute``; no parameters)."""

    def __init__(self, dims: tuple[int, ...]) -> None:
        super().__init__()
        self.dims = tuple(dims)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return x.permute(*self.dims)


def _aux_out1_block(features: int) -> nn.Sequential:
    """5 plain 3x3 convs, no activations: F -> F/2 -> F -> F/2 -> F -> F/2 (DA3 aux_out1_conv_num=5)."""
    f, f2 = features, features // 2
    return nn.Sequential(
        nn.Conv2d(f, f2, 3, 1, 1),
        nn.Conv2d(f2, f, 3, 1, 1),
        nn.Conv2d(f, f2, 3, 1, 1),
        nn.Conv2d(f2, f, 3, 1, 1),
        nn.Conv2d(f, f2, 3, 1, 1),
    )


class DualDPT(nn.Module):
    """DA3 DualDPT (depth branch + ray branch sharing the token front and ``layer*_rn``).

    ``DualDPT(dim_in=2C, features=F, out_channels=(oc0..oc3))``.

    ``forward(feats) -> dict``, with ``feats`` either a (B, 4, h, w, 2C) tensor or the 4 levels as
    a sequence of (B, h, w, 2C) tensors (DA3's order 0..3), all fp32:

    - ``depth`` (B, 14h, 14w) = exp(ch 0), ``depth_conf`` (B, 14h, 14w) = exp(ch 1) + 1;
    - ``ray`` (B, 8h, 8w, 6): linear, channels 0-2 world direction, 3-5 origin (camera centre);
    - ``ray_conf`` (B, 8h, 8w) = exp(ch 6) + 1.

    ``forward(feats, out_size=(Ho, Wo))``: the scaled output, for Ho < 8h and Wo < 8w (a scale
    of 1/2 or less of the (H, W) image).  Both branches' ``refinenet1`` resample to (Ho, Wo)
    instead of x2, and everything after it (``output_conv1``, the UV embedding,
    ``output_conv2``; the ray branch's ``output_conv1_aux[3]`` and ``output_conv2_aux[3]``) runs
    at (Ho, Wo): depth, depth_conf, ray and ray_conf are all (B, Ho, Wo[, 6]).  Every resampling
    is align-corners bilinear, so output pixel j sits at image pixel j·(W−1)/(Wo−1) (rows alike;
    :func:`fourrc.model.geometry.intrinsics_of_grid`).  ``out_size=None`` is DA3's computation.
    """

    def __init__(self, dim_in: int, features: int, out_channels: Sequence[int], patch_size: int = PATCH_SIZE) -> None:
        super().__init__()
        if len(out_channels) != 4:
            raise ValueError("out_channels must have 4 entries")
        self.patch_size = patch_size
        self.norm = nn.LayerNorm(dim_in)
        self.projects = make_projects(dim_in, out_channels)
        self.resize_layers = make_resize_layers(out_channels)
        self.scratch = make_scratch(out_channels, features)

        # Main (depth) chain and head.
        make_fusion_chain(self.scratch, features)
        self.scratch.output_conv1 = nn.Conv2d(features, features // 2, 3, 1, 1)
        self.scratch.output_conv2 = nn.Sequential(
            nn.Conv2d(features // 2, HEAD_FEATURES_2, 3, 1, 1),
            nn.ReLU(inplace=False),
            nn.Conv2d(HEAD_FEATURES_2, 2, 1, 1, 0),
        )

        # Aux (ray) chain, its per-level necks and heads; one LayerNorm shared by all four heads.
        make_fusion_chain(self.scratch, features, suffix="_aux")
        self.scratch.output_conv1_aux = nn.ModuleList([_aux_out1_block(features) for _ in range(AUX_LEVELS)])
        shared_ln = nn.LayerNorm(HEAD_FEATURES_2)
        self.scratch.output_conv2_aux = nn.ModuleList(
            [
                nn.Sequential(
                    nn.Conv2d(features // 2, HEAD_FEATURES_2, 3, 1, 1),
                    Permute((0, 2, 3, 1)),
                    shared_ln,
                    Permute((0, 3, 1, 2)),
                    nn.ReLU(inplace=False),
                    nn.Conv2d(HEAD_FEATURES_2, 7, 1, 1, 0),
                )
                for _ in range(AUX_LEVELS)
            ]
        )
        self._register_load_state_dict_pre_hook(self._fill_shared_ln_keys)

    @staticmethod
    def _fill_shared_ln_keys(state_dict, prefix, local_metadata, strict, missing_keys, unexpected_keys, error_msgs):
        # DA3 files carry only output_conv2_aux.0.2.* for the LayerNorm the four levels share.
        for k in range(1, AUX_LEVELS):
            for p in ("weight", "bias"):
                src = f"{prefix}scratch.output_conv2_aux.0.2.{p}"
                dst = f"{prefix}scratch.output_conv2_aux.{k}.2.{p}"
                if dst not in state_dict and src in state_dict:
                    state_dict[dst] = state_dict[src]

    def forward(self, feats, out_size=None) -> dict[str, torch.Tensor]:
        levels = split_levels(feats)
        h, w = levels[0].shape[1], levels[0].shape[2]
        aspect = image_aspect_ratio(h, w, levels[0].device)
        pyr = tokens_to_pyramid(levels, self.norm, self.projects, self.resize_layers, aspect)
        sc = self.scratch
        rn = [sc.layer1_rn(pyr[0]), sc.layer2_rn(pyr[1]), sc.layer3_rn(pyr[2]), sc.layer4_rn(pyr[3])]

        # Depth branch: finest fused map (8h, 8w) -> output_conv1 -> full res -> +UV -> output_conv2.
        # Scaled: the fused map is already at out_size, and an align-corners resize to its own
        # size is the identity, so the full-resolution step is left out.
        main = sc.output_conv1(run_fusion_chain(sc, rn, out_size=out_size)[-1])
        if out_size is None:
            full = (h * self.patch_size, w * self.patch_size)
            main = F.interpolate(main, size=full, mode="bilinear", align_corners=True)
        main = sc.output_conv2(add_uv_pos_embed(main, aspect))  # (B, 2, H, W) or (B, 2, Ho, Wo)
        depth = torch.exp(main[:, 0])
        depth_conf = torch.exp(main[:, 1]) + 1.0

        # Ray branch: only the finest aux level reaches the output (see module docstring).
        aux = sc.output_conv1_aux[AUX_LEVELS - 1](run_fusion_chain(sc, rn, suffix="_aux", out_size=out_size)[-1])
        aux = sc.output_conv2_aux[AUX_LEVELS - 1](add_uv_pos_embed(aux, aspect))  # (B, 7, 8h, 8w) or (B, 7, Ho, Wo)
        aux = aux.permute(0, 2, 3, 1)
        ray = aux[..., :6].contiguous()
        ray_conf = torch.exp(aux[..., 6]) + 1.0
        return {"depth": depth, "depth_conf": depth_conf, "ray": ray, "ray_conf": ray_conf}
