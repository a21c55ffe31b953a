"""Model presets: architecture numbers, and which of the two 4RC designs a model follows.

Two designs share every module (``design``):

- ``"4rc"``: the released 4RC network (github.com/Luo-Yihang/4RC, class ``Arc``): one learned time
  token inserted after the camera token at ``alt_start``, the official motion decoder (cross- then
  AdaLN self-attention blocks over the global half of the features, ``heads/motion_decoder.py``)
  and its track DPT, images in [0, 1], reference view "first".  ``4rc-giant`` is the released
  model exactly (ViT-g, what ``Arc.from_pretrained("Luo-Yihang/4RC")`` builds); ``4rc-small`` is
  the same design at ViT-S width; ``4rc-tiny`` at our tiny width (tests, training on a CPU).
- ``"fourrc"``: fourrc's first design, written from the paper before the code was released: a
  timestamp-embedding time token (``time_embedding.py``), our motion head (``heads/motion.py``),
  ImageNet-normalised images and DA3's reference-view selection.  ``tiny`` (the shipped default
  weights were trained on it) and the DA3 sizes ``small``/``base``/``large``/``giant``, whose
  encoder and geometry head are DA3's (``configs/da3-*.yaml``): DA3 any-view checkpoints load into
  them.  Its motion head scales with the preset: hidden = embed dim, heads = embed_dim / 64
  (1536 / 16 for giant), 4 layers.

This module imports no torch.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass


@dataclass(frozen=True)
class Preset:
    """Architecture numbers of one model size.

    Encoder: ``embed_dim`` C, ``depth`` blocks, ``num_heads``, ``ffn`` ("mlp" = fc1/GELU/fc2 with
    hidden ``mlp_ratio * C``; "swiglu" = DINOv2's fused SwiGLU, hidden int(2/3 * 4C) rounded up to 8),
    ``out_layers`` (the 4 blocks whose outputs feed the heads), ``alt_start`` (= qk-norm start =
    RoPE start; block i is global iff i >= alt_start and i odd).  Heads: DualDPT ``dpt_features``
    and ``dpt_out_channels``; camera encoder width C with ``cam_enc_heads`` heads; motion head
    ``motion_layers`` / ``motion_dim`` / ``motion_heads``.  ``da3_name`` is the DA3 preset of the
    same architecture (None for ``tiny``).  ``design``: "4rc" (the released network) or "fourrc"
    (see the module docstring).
    """

    name: str
    embed_dim: int
    depth: int
    num_heads: int
    ffn: str
    out_layers: tuple[int, int, int, int]
    alt_start: int
    dpt_features: int
    dpt_out_channels: tuple[int, int, int, int]
    motion_dim: int
    motion_heads: int
    motion_layers: int = 4
    mlp_ratio: float = 4.0
    cam_enc_heads: int = 16  # DA3's CameraEnc always uses 16 heads (head dim 24 for small)
    cam_enc_depth: int = 4
    cam_dec_depth: int = 2  # DA3's CameraDec MLP trunk: Linear-ReLU-Linear-ReLU
    patch_size: int = 14
    img_size: int = 518  # the pos-embed table covers 37 x 37 patches + cls
    rope_freq: float = 100.0
    da3_name: str | None = None
    design: str = "fourrc"

    @property
    def released_design(self) -> bool:
        """True for the released 4RC design (learned time token, official motion decoder)."""
        return self.design == "4rc"

    @property
    def feature_dim(self) -> int:
        """2C: width of the out-layer features [local ‖ global]."""
        return 2 * self.embed_dim

    # Aliases read by the heads (``GeometryHead.from_preset``).
    @property
    def head_features(self) -> int:
        return self.dpt_features

    @property
    def head_out_channels(self) -> tuple[int, int, int, int]:
        return self.dpt_out_channels

    @property
    def head_dim(self) -> int:
        return self.embed_dim // self.num_heads

    @property
    def global_blocks(self) -> tuple[int, ...]:
        return tuple(i for i in range(self.depth) if i >= self.alt_start and i % 2 == 1)

    def to_dict(self) -> dict:
        return asdict(self)


def _check(p: Preset) -> Preset:
    # The schedule rules DA3 relies on: every out layer is a global block preceded by a local one,
    # so [local ‖ global] is always defined.
    assert p.embed_dim % p.num_heads == 0 and p.head_dim % 4 == 0, p.name
    assert all(i in p.global_blocks for i in p.out_layers), p.name
    assert p.motion_dim % p.motion_heads == 0, p.name
    assert p.design in DESIGNS, p.name
    # The released motion decoder reads the encoder's global half directly (no projection).
    assert not p.released_design or p.motion_dim == p.embed_dim, p.name
    return p


DESIGNS = ("4rc", "fourrc")


PRESETS: dict[str, Preset] = {
    p.name: _check(p)
    for p in (
        Preset(
            name="tiny",
            embed_dim=192,
            depth=10,
            num_heads=3,
            ffn="mlp",
            out_layers=(3, 5, 7, 9),
            alt_start=2,
            dpt_features=32,
            dpt_out_channels=(24, 48, 96, 192),
            motion_dim=192,
            motion_heads=3,
        ),
        Preset(
            name="small",
            embed_dim=384,
            depth=12,
            num_heads=6,
            ffn="mlp",
            out_layers=(5, 7, 9, 11),
            alt_start=4,
            dpt_features=64,
            dpt_out_channels=(48, 96, 192, 384),
            motion_dim=384,
            motion_heads=6,
            da3_name="da3-small",
        ),
        Preset(
            name="base",
            embed_dim=768,
            depth=12,
            num_heads=12,
            ffn="mlp",
            out_layers=(5, 7, 9, 11),
            alt_start=4,
            dpt_features=128,
            dpt_out_channels=(96, 192, 384, 768),
            motion_dim=768,
            motion_heads=12,
            da3_name="da3-base",
        ),
        Preset(
            name="large",
            embed_dim=1024,
            depth=24,
            num_heads=16,
            ffn="mlp",
            out_layers=(11, 15, 19, 23),
            alt_start=8,
            dpt_features=256,
            dpt_out_channels=(256, 512, 1024, 1024),
            motion_dim=1024,
            motion_heads=16,
            da3_name="da3-large",
        ),
        Preset(
            name="giant",
            embed_dim=1536,
            depth=40,
            num_heads=24,
            ffn="swiglu",
            out_layers=(19, 27, 33, 39),
            alt_start=13,
            dpt_features=256,
            dpt_out_channels=(256, 512, 1024, 1024),
            motion_dim=1536,
            motion_heads=16,
            da3_name="da3-giant",
        ),
        # The released design.  Numbers of 4rc-small / 4rc-giant are the official code's (``Arc``
        # and its ViT-S variant); 4rc-tiny is our tiny width with 4 motion heads (head dim 48).
        Preset(
            name="4rc-tiny",
            embed_dim=192,
            depth=10,
            num_heads=3,
            ffn="mlp",
            out_layers=(3, 5, 7, 9),
            alt_start=2,
            dpt_features=32,
            dpt_out_channels=(24, 48, 96, 192),
            motion_dim=192,
            motion_heads=4,
            design="4rc",
        ),
        Preset(
            name="4rc-small",
            embed_dim=384,
            depth=12,
            num_heads=6,
            ffn="mlp",
            out_layers=(5, 7, 9, 11),
            alt_start=4,
            dpt_features=64,
            dpt_out_channels=(48, 96, 192, 384),
            motion_dim=384,
            motion_heads=16,
            design="4rc",
        ),
        Preset(
            name="4rc-giant",
            embed_dim=1536,
            depth=40,
            num_heads=24,
            ffn="swiglu",
            out_layers=(19, 27, 33, 39),
            alt_start=13,
            dpt_features=256,
            dpt_out_channels=(256, 512, 1024, 1024),
            motion_dim=1536,
            motion_heads=16,
            design="4rc",
        ),
    )
}

DA3_NAMES: dict[str, str] = {p.da3_name: p.name for p in PRESETS.values() if p.da3_name}
# (embed_dim, depth) of a released-layout checkpoint -> its preset.
RELEASED_BY_SHAPE: dict[tuple[int, int], str] = {
    (p.embed_dim, p.depth): p.name for p in PRESETS.values() if p.released_design
}


def get_preset(name: str | Preset) -> Preset:
    """The preset called ``name`` (a DA3 name such as "da3-small" is accepted too)."""
    if isinstance(name, Preset):
        return name
    key = DA3_NAMES.get(name, name)
    if key not in PRESETS:
        raise KeyError(f"unknown preset {name!r}; known: {', '.join(PRESETS)}")
    return PRESETS[key]
