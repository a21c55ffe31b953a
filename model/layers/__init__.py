"""Transformer building blocks shared by the encoder, the camera encoder and the motion head.

API (all ``torch.nn.Module`` unless noted; shapes B batch, N tokens, C width, D head dim):

- ``RotaryPositionEmbedding2D(frequency=100.0)``: ``(tokens (B, heads, N, D), positions (B, N, 2)
  integer (y, x)) -> (B, heads, N, D)``; first D/2 channels rotated by y, last D/2 by x,
  rotate-half convention (DA3/VGGT class).
- ``PositionGetter()`` (plain callable): ``(batch, h, w, device) -> (batch, h*w, 2)`` long (y, x)
  row-major; add your own offsets.
- ``Attention(dim, num_heads, qkv_bias=True, proj_bias=True, qk_norm=False, qk_norm_eps=1e-5,
  rope=None)``: ``(x (B, N, C), pos (B, N, 2) | None, attn_mask=None) -> (B, N, C)``; self-attention
  only (cross-attention is the motion head's own).
- ``Mlp(in, hidden, out, act_layer=nn.GELU)``, ``SwiGLUFFN(in, hidden, out)`` (+ ``swiglu_hidden``).
- ``LayerScale(dim, init_values=1.0)``: ``x * gamma``.
- ``Block(dim, num_heads, mlp_ratio=4.0, ffn="mlp"|"swiglu", init_values=1.0, norm_eps=1e-6,
  qk_norm=False, rope=None)``: pre-norm block, ``(x (B, N, C), pos=None, attn_mask=None) -> x``.
- ``PatchEmbed(patch_size=14, in_chans=3, embed_dim)``: ``(B, 3, H, W) -> (B, h*w, C)``.

Parameter names match DINOv2 / DA3 (``qkv``, ``proj``, ``q_norm``, ``k_norm``, ``norm1``, ``ls1.gamma``,
``mlp.fc1`` / ``mlp.w12``, ...), so DA3 checkpoints load by a prefix rename.
"""

from .attention import Attention
from .block import Block
from .layer_scale import LayerScale
from .mlp import Mlp, SwiGLUFFN, swiglu_hidden
from .patch_embed import PatchEmbed
from .rope import PositionGetter, RotaryPositionEmbedding2D

__all__ = [
    "Attention",
    "Block",
    "LayerScale",
    "Mlp",
    "PatchEmbed",
    "PositionGetter",
    "RotaryPositionEmbedding2D",
    "SwiGLUFFN",
    "swiglu_hidden",
]
