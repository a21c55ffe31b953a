"""MotionHead: shapes, adaLN-Zero / ΔP = 0 at init, conditioning on the target time token and the
target tokens, use of all 4 levels, RoPE as a relative-offset prior, batch independence."""

from __future__ import annotations

import pytest
import torch

from fourrc.model.heads.motion import CrossAttention, MotionHead
from fourrc.model.layers import RotaryPositionEmbedding2D
from fourrc.model.presets import get_preset

torch.set_num_threads(2)

DIM2C = 384  # tiny: 2C


def _randomise_zero_init(head: MotionHead, seed: int = 0) -> MotionHead:
    """Give the adaLN-Zero modulations and the ΔP conv rows random values (as after training), so
    the tests see the conditioning paths and not only the residual stream."""
    g = torch.Generator().manual_seed(seed)
    with torch.no_grad():
        for blk in head.blocks:
            lin = blk.adaLN_modulation[-1]
            lin.weight.copy_(0.05 * torch.randn(lin.weight.shape, generator=g))
            lin.bias.copy_(0.05 * torch.randn(lin.bias.shape, generator=g))
        last = head.dpt.scratch.output_conv2[-1]
        last.weight[:3].copy_(0.2 * torch.randn(last.weight[:3].shape, generator=g))
        last.bias[:3].copy_(0.1 * torch.randn(3, generator=g))
    return head


@pytest.fixture(scope="module")
def trained_like() -> MotionHead:
    torch.manual_seed(0)
    return _randomise_zero_init(MotionHead.from_preset(get_preset("tiny")).eval())


def _inputs(B: int, h: int, w: int, seed: int = 0):
    g = torch.Generator().manual_seed(seed)
    src = torch.randn(B, 4, h, w, DIM2C, generator=g)
    tgt = torch.randn(B, 4, h, w, DIM2C, generator=g)
    tt = torch.randn(B, 4, DIM2C, generator=g)
    return src, tgt, tt


def test_from_preset_uses_the_preset_numbers():
    p = get_preset("tiny")
    head = MotionHead.from_preset(p)
    assert len(head.blocks) == p.motion_layers == 4
    assert head.dim == p.motion_dim == 192
    assert head.blocks[0].attn.num_heads == p.motion_heads == 3
    assert head.blocks[0].cross_attn.num_heads == 3
    assert head.source_proj[0][1].in_features == DIM2C and head.source_proj[0][1].out_features == 192
    assert len(head.source_proj) == len(head.target_proj) == 4
    assert head.dpt.projects[0].in_channels == 192 and head.dpt.scratch.layer1_rn.out_channels == p.dpt_features
    # one transformer for the 4 levels: the block weights exist once
    assert sum(1 for n, _ in head.named_parameters() if n.endswith("attn.qkv.weight")) == 4


def test_shapes_and_zero_motion_at_init():
    torch.manual_seed(1)
    head = MotionHead.from_preset(get_preset("tiny")).eval()
    src, tgt, tt = _inputs(2, 3, 4)
    with torch.no_grad():
        out = head(src, tgt, tt)
    assert set(out) == {"motion", "motion_conf"}
    assert out["motion"].shape == (2, 42, 56, 3) and out["motion"].is_contiguous()
    assert out["motion_conf"].shape == (2, 42, 56)
    assert out["motion"].dtype == torch.float32
    assert torch.count_nonzero(out["motion"]) == 0  # ΔP = 0 exactly for an untrained head
    assert (out["motion_conf"] > 1).all()
    # adaLN-Zero: every modulation starts at zero
    for blk in head.blocks:
        assert torch.count_nonzero(blk.adaLN_modulation[-1].weight) == 0
        assert torch.count_nonzero(blk.adaLN_modulation[-1].bias) == 0


def test_output_depends_on_target_time_token_and_target_tokens(trained_like):
    src, tgt, tt = _inputs(2, 3, 4, seed=2)
    with torch.no_grad():
        base = trained_like(src, tgt, tt)["motion"]
        other_time = trained_like(src, tgt, tt + torch.randn_like(tt))["motion"]
        other_tgt = trained_like(src, tgt + torch.randn_like(tgt), tt)["motion"]
        same = trained_like(src, tgt, tt)["motion"]
    assert base.abs().mean() > 1e-3
    torch.testing.assert_close(same, base, atol=0, rtol=0)
    assert (other_time - base).abs().mean() > 1e-3 * base.abs().mean()
    assert (other_tgt - base).abs().mean() > 1e-3 * base.abs().mean()


def test_untrained_head_ignores_the_time_token_before_the_dpt():
    # With adaLN-Zero the modulated branches are off, so the time token has no effect yet (the
    # conditioning is learned), while the target tokens act through the ungated cross-attention.
    torch.manual_seed(3)
    head = MotionHead.from_preset(get_preset("tiny")).eval()
    src, tgt, tt = _inputs(1, 2, 3, seed=3)
    with torch.no_grad():
        a = head(src, tgt, tt)["motion_conf"]
        b = head(src, tgt, torch.randn_like(tt))["motion_conf"]
        c = head(src, torch.randn_like(tgt), tt)["motion_conf"]
    torch.testing.assert_close(a, b, atol=0, rtol=0)
    assert not torch.allclose(a, c)


@pytest.mark.parametrize("level", [0, 1, 2, 3])
def test_every_level_reaches_the_output(trained_like, level):
    src, tgt, tt = _inputs(1, 2, 3, seed=4)
    src2 = src.clone()
    src2[:, level] += torch.randn_like(src2[:, level])
    with torch.no_grad():
        a = trained_like(src, tgt, tt)["motion"]
        b = trained_like(src2, tgt, tt)["motion"]
    assert (a - b).abs().max() > 1e-4


def test_batch_equals_per_pair(trained_like):
    src, tgt, tt = _inputs(3, 2, 3, seed=5)
    with torch.no_grad():
        batch = trained_like(src, tgt, tt)
        single = [trained_like(src[i : i + 1], tgt[i : i + 1], tt[i : i + 1]) for i in range(3)]
    for k in batch:
        torch.testing.assert_close(batch[k], torch.cat([s[k] for s in single]), atol=1e-5, rtol=1e-5)


def test_runs_in_fp32_under_autocast(trained_like):
    src, tgt, tt = _inputs(1, 2, 2, seed=6)
    src, tgt, tt = src.bfloat16(), tgt.bfloat16(), tt.bfloat16()
    with torch.no_grad():
        ref = trained_like(src.float(), tgt.float(), tt.float())
        with torch.autocast("cpu", dtype=torch.bfloat16):
            out = trained_like(src, tgt, tt)
    for k in ref:
        assert out[k].dtype == torch.float32
        torch.testing.assert_close(out[k], ref[k], atol=1e-5, rtol=1e-5)


def test_cross_attention_rope_sees_only_relative_offsets():
    torch.manual_seed(7)
    ca = CrossAttention(64, 2, qk_norm=True, rope=RotaryPositionEmbedding2D(100.0)).eval()
    x, mem = torch.randn(1, 6, 64), torch.randn(1, 6, 64)
    pos = torch.stack(torch.meshgrid(torch.arange(2), torch.arange(3), indexing="ij"), -1).reshape(1, 6, 2)
    with torch.no_grad():
        a = ca(x, mem, pos, pos)
        shifted_both = ca(x, mem, pos + torch.tensor([3, 5]), pos + torch.tensor([3, 5]))
        shifted_keys = ca(x, mem, pos, pos + torch.tensor([0, 1]))
    torch.testing.assert_close(shifted_both, a, atol=1e-5, rtol=1e-5)
    assert (shifted_keys - a).abs().max() > 1e-3
