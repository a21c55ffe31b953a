"""The any-view encoder: DA3's schedule, positional embedding, RoPE, reference-view selection,
camera tokens, and the 4RC time token.  Tiny preset, tiny images."""

from __future__ import annotations

import pytest
import torch
import torch.nn.functional as F

from fourrc.model.encoder import AnyViewEncoder
from fourrc.model.heads.camera_encoder import CameraEncoder, normalize_extrinsics
from fourrc.model.layers import PositionGetter, RotaryPositionEmbedding2D
from fourrc.model.reference_view import gather_views, inverse_index, reorder_index, select_reference_view
from fourrc.model.time_embedding import TimeEmbedding, normalize_timestamps

H, W = 28, 42  # 2 x 3 patches: non-square on purpose


def _randomise(module: torch.nn.Module, seed: int = 0) -> torch.nn.Module:
    """Random values also for the tensors initialised to constants (pos-embed, LN, LayerScale)."""
    g = torch.Generator().manual_seed(seed)
    with torch.no_grad():
        for name, p in module.named_parameters():
            if name.endswith(("pos_embed", "cls_token", "camera_token")):
                p.copy_(0.5 * torch.randn(p.shape, generator=g))
            elif p.ndim == 1 and "norm" in name and name.endswith("weight"):
                p.copy_(1 + 0.2 * torch.randn(p.shape, generator=g))
            elif p.ndim == 1 and name.endswith(("bias", "gamma")):
                p.add_(0.1 * torch.randn(p.shape, generator=g))
    return module.eval()


@pytest.fixture(scope="module")
def enc() -> AnyViewEncoder:
    torch.manual_seed(0)
    return _randomise(AnyViewEncoder("tiny", time_token=True))


@pytest.fixture(scope="module")
def enc_da3(enc) -> AnyViewEncoder:
    """The same weights without the time token: DA3's encoder."""
    torch.manual_seed(0)
    m = AnyViewEncoder("tiny", time_token=False).eval()
    missing = m.load_state_dict({k: v for k, v in enc.state_dict().items() if not k.startswith("time_embed.")})
    assert not missing.missing_keys and not missing.unexpected_keys
    return m


def _images(S: int, seed: int = 0, B: int = 1) -> torch.Tensor:
    return torch.randn(B, S, 3, H, W, generator=torch.Generator().manual_seed(seed))


def _run(m, x, ts=None, **kw):
    with torch.inference_mode():
        if ts is None:
            ts = torch.arange(x.shape[1], dtype=torch.float64)[None].expand(x.shape[0], -1)
        return m(x, ts if m.has_time_token else None, **kw)


# ---------------------------------------------------------------------------------- shapes


def test_output_shapes_and_determinism(enc):
    x = _images(3, B=2)
    o = _run(enc, x)
    assert tuple(o.patch_tokens.shape) == (2, 3, 4, 2, 3, 384)
    assert tuple(o.camera_token.shape) == (2, 3, 384) and tuple(o.time_token.shape) == (2, 3, 4, 384)
    assert o.reference_view.shape == (2,) and o.patch_tokens.is_contiguous()
    o2 = _run(enc, x)
    assert torch.equal(o.patch_tokens, o2.patch_tokens) and torch.equal(o.time_token, o2.time_token)
    # a batch is independent samples: sample 1 alone gives the same result
    o1 = _run(enc, x[1:])
    torch.testing.assert_close(o1.patch_tokens[0], o.patch_tokens[1], atol=1e-5, rtol=1e-5)


def test_feature_layout_local_half_unnormalised_global_half_normalised(enc_da3):
    o = _run(enc_da3, _images(2))
    f = o.patch_tokens[0, :, 3]  # last out layer, (S, h, w, 2C)
    C = 192
    glob = (f[..., C:] - enc_da3.norm.bias) / enc_da3.norm.weight  # undo the affine part of the final LN
    torch.testing.assert_close(glob.mean(-1), torch.zeros_like(glob.mean(-1)), atol=1e-4, rtol=0)
    torch.testing.assert_close(glob.var(-1, unbiased=False), torch.ones_like(glob.mean(-1)), atol=1e-3, rtol=0)
    assert (f[..., :C].var(-1) - 1).abs().max() > 0.1  # the local half is not normalised


def test_rejects_bad_sizes_and_missing_timestamps(enc):
    with pytest.raises(ValueError, match="multiple"):
        _run(enc, torch.randn(1, 2, 3, 30, 42))
    with pytest.raises(ValueError, match="timestamps"):
        with torch.inference_mode():
            enc(_images(2), None)


# ---------------------------------------------------------------------------------- pos-embed


def test_pos_embed_interpolation_is_skipped_exactly_at_518(enc):
    assert enc.interpolate_pos_encoding(37, 37) is enc.pos_embed
    # the skip matters: DINOv2's offset interpolation would not be the identity at 37 x 37
    M = 37
    pe = enc.pos_embed[:, 1:].reshape(1, M, M, -1).permute(0, 3, 1, 2)
    resized = F.interpolate(pe, scale_factor=(37.1 / 37, 37.1 / 37), mode="bicubic", antialias=False)
    assert not torch.allclose(resized, pe)
    # non-square grids: rows follow the image height, columns the width
    with torch.no_grad():
        saved = enc.pos_embed.clone()
        rows = torch.linspace(-1, 1, M)[:, None, None].expand(M, M, enc.embed_dim)
        enc.pos_embed[:, 1:] = rows.reshape(1, M * M, -1)
        try:
            pe = enc.interpolate_pos_encoding(4, 7)[0, 1:].reshape(4, 7, -1)
        finally:
            enc.pos_embed.copy_(saved)
    assert pe.shape == (4, 7, enc.embed_dim)
    assert torch.allclose(pe, pe[:, :1].expand_as(pe), atol=1e-6)  # constant along columns
    assert (pe[1:, 0, 0] > pe[:-1, 0, 0]).all()  # increasing down the rows


# ---------------------------------------------------------------------------------- RoPE


def test_rope_first_half_follows_y_second_half_x_and_is_relative():
    rope = RotaryPositionEmbedding2D(100.0)
    q = torch.randn(1, 2, 5, 64)
    pos_y = torch.tensor([[[3, 0]] * 5])
    out = rope(q, pos_y)
    assert torch.equal(out[..., 32:], q[..., 32:]) and not torch.allclose(out[..., :32], q[..., :32])
    pos_x = torch.tensor([[[0, 3]] * 5])
    out = rope(q, pos_x)
    assert torch.equal(out[..., :32], q[..., :32]) and not torch.allclose(out[..., 32:], q[..., 32:])
    # rotate-half with inv_freq 100^(-2k/32): channel 0 and 16 rotate at frequency 1 by y
    t = torch.zeros(1, 1, 1, 64)
    t[..., 0] = 1.0
    r = rope(t, torch.tensor([[[1, 0]]]))
    assert r[0, 0, 0, 0] == pytest.approx(torch.cos(torch.tensor(1.0)).item(), abs=1e-6)
    assert r[0, 0, 0, 16] == pytest.approx(torch.sin(torch.tensor(1.0)).item(), abs=1e-6)
    # q·k depends only on the position difference
    k = torch.randn(1, 2, 5, 64)
    pa, pb = torch.randint(0, 9, (1, 5, 2)), torch.randint(0, 9, (1, 5, 2))
    d1 = (rope(q, pa) * rope(k, pb)).sum(-1)
    d2 = (rope(q, pa + 4) * rope(k, pb + 4)).sum(-1)
    torch.testing.assert_close(d1, d2, atol=1e-4, rtol=1e-4)


def test_rope_positions_local_and_global(enc):
    loc, glob = enc.positions(2, 3, 1, "cpu")
    assert loc[0, 0].tolist() == [0, 0] and glob[0, 0].tolist() == [0, 0]
    assert loc[0, 1].tolist() == [0, 0] and glob[0, 1].tolist() == [0, 0]  # the time token, after the camera's
    assert loc[0, 2:8].tolist() == (PositionGetter()(1, 2, 3) + 1)[0].tolist()
    assert glob[0, 2:8].tolist() == [[1, 1]] * 6


# ---------------------------------------------------------------------------------- schedule / DA3


def test_blocks_before_alt_start_are_unchanged_by_the_time_token(enc, enc_da3):
    captured = {}

    def hook(name):
        def f(_m, _inp, out):
            captured[name] = out.clone()

        return f

    i = enc.alt_start - 1  # the last frame-wise DINOv2 block
    h1 = enc.blocks[i].register_forward_hook(hook("time"))
    h2 = enc_da3.blocks[i].register_forward_hook(hook("da3"))
    try:
        x = _images(2)
        _run(enc, x)
        _run(enc_da3, x)
    finally:
        h1.remove()
        h2.remove()
    assert torch.equal(captured["time"], captured["da3"])
    # ... and from alt_start on the time token takes part in attention
    assert not torch.allclose(_run(enc, x).patch_tokens, _run(enc_da3, x).patch_tokens)


def test_global_blocks_attend_across_views_and_local_blocks_do_not(enc_da3):
    x = _images(2)
    base = _run(enc_da3, x).patch_tokens
    x2 = x.clone()
    x2[:, 1] = torch.randn_like(x2[:, 1])
    changed = _run(enc_da3, x2).patch_tokens
    # view 0's features change through global attention when only view 1 changes ...
    assert not torch.allclose(base[:, 0], changed[:, 0])
    # ... while up to block alt_start (even, frame-wise) view 0's tokens do not depend on view 1
    captured = []
    hk = enc_da3.blocks[enc_da3.alt_start].register_forward_hook(lambda m, i, o: captured.append(o.clone()))
    try:
        _run(enc_da3, x)
        _run(enc_da3, x2)
    finally:
        hk.remove()
    n = captured[0].shape[0] // 2  # (B*S, N, C): view 0 is row 0
    assert torch.equal(captured[0][:n], captured[1][:n])


def test_camera_tokens_overwrite_slot_0_with_reference_and_source_tokens(enc_da3):
    x = _images(2)
    base = _run(enc_da3, x)
    with torch.no_grad():
        saved = enc_da3.camera_token.clone()
        enc_da3.camera_token[:, 1] = enc_da3.camera_token[:, 0]
        try:
            same = _run(enc_da3, x)
        finally:
            enc_da3.camera_token.copy_(saved)
    assert not torch.allclose(base.patch_tokens, same.patch_tokens)
    # with equal reference/source tokens and S < 3 the encoder is equivariant to swapping views
    # (global attention uses one position for all patches, so it is order-free)
    with torch.no_grad():
        enc_da3.camera_token[:, 1] = enc_da3.camera_token[:, 0]
        try:
            swapped = _run(enc_da3, x[:, [1, 0]])
        finally:
            enc_da3.camera_token.copy_(saved)
    torch.testing.assert_close(swapped.patch_tokens, same.patch_tokens[:, [1, 0]], atol=1e-5, rtol=1e-5)


# ---------------------------------------------------------------------------------- reference view


def test_reorder_and_restore_are_inverse_permutations():
    ref = torch.tensor([2, 0, 4])
    order = reorder_index(ref, 5)
    assert order.tolist() == [[2, 0, 1, 3, 4], [0, 1, 2, 3, 4], [4, 0, 1, 2, 3]]
    x = torch.arange(15).reshape(3, 5)
    assert torch.equal(gather_views(gather_views(x, order), inverse_index(order)), x)


def test_selection_strategies():
    torch.manual_seed(0)
    cls = torch.randn(2, 5, 16)
    assert select_reference_view(cls, "first").tolist() == [0, 0]
    assert select_reference_view(cls, "middle").tolist() == [2, 2]
    for s in ("saddle_balanced", "saddle_sim_range"):
        r = select_reference_view(cls, s)
        # permutation-invariant choice: permuting the views moves the choice with them
        perm = torch.tensor([3, 0, 4, 1, 2])
        rp = select_reference_view(cls[:, perm], s)
        assert perm[rp].tolist() == r.tolist()
    with pytest.raises(ValueError):
        select_reference_view(cls, "best")


def test_reference_selection_restores_order_and_is_permutation_equivariant(enc_da3):
    x = _images(4, seed=3)
    o = _run(enc_da3, x)
    ref = int(o.reference_view[0])
    # forcing that view first ("first" strategy on the reordered input) gives the same features
    order = [ref] + [i for i in range(4) if i != ref]
    o_first = _run(enc_da3, x[:, order], ref_view_strategy="first")
    torch.testing.assert_close(o_first.patch_tokens, o.patch_tokens[:, order], atol=1e-5, rtol=1e-5)
    torch.testing.assert_close(o_first.camera_token, o.camera_token[:, order], atol=1e-5, rtol=1e-5)
    # any permutation of the input permutes the outputs (the reference follows its view)
    perm = [2, 3, 1, 0]
    o_perm = _run(enc_da3, x[:, perm])
    assert perm[int(o_perm.reference_view[0])] == ref
    torch.testing.assert_close(o_perm.patch_tokens, o.patch_tokens[:, perm], atol=1e-5, rtol=1e-5)


def test_reference_view_is_recorded_and_needs_three_views(enc):
    x = _images(3, seed=1)
    assert int(_run(enc, x, ref_view_strategy="middle").reference_view[0]) == 1
    assert int(_run(enc, x, ref_view_strategy="first").reference_view[0]) == 0
    assert int(_run(enc, x[:, :2], ref_view_strategy="middle").reference_view[0]) == 0  # S < 3: no selection
    # the time tokens follow their views through the reordering
    o_mid = _run(enc, x, torch.tensor([[0.0, 1.0, 5.0]]), ref_view_strategy="middle")
    o_first = _run(enc, x[:, [1, 0, 2]], torch.tensor([[1.0, 0.0, 5.0]]), ref_view_strategy="first")
    torch.testing.assert_close(o_first.time_token, o_mid.time_token[:, [1, 0, 2]], atol=1e-5, rtol=1e-5)


# ---------------------------------------------------------------------------------- camera encoder


def test_pose_conditioning_replaces_camera_tokens_and_disables_selection(enc_da3):
    torch.manual_seed(1)
    cam = CameraEncoder("tiny").eval()
    S = 3
    ext = torch.eye(4).repeat(1, S, 1, 1)
    ext[0, :, :3, 3] = torch.randn(S, 3)
    K = torch.tensor([[50.0, 0, W / 2], [0, 50.0, H / 2], [0, 0, 1]]).repeat(1, S, 1, 1)
    with torch.inference_mode():
        tokens = cam(ext, K, (H, W))
    assert tuple(tokens.shape) == (1, S, 192) and tokens.dtype == torch.float32
    x = _images(S)
    o = _run(enc_da3, x, cam_tokens=tokens, ref_view_strategy="middle")
    assert int(o.reference_view[0]) == 0  # no selection with given poses
    assert not torch.allclose(o.patch_tokens, _run(enc_da3, x).patch_tokens)
    # the trunk mixes the views' poses: moving camera 2 changes camera 0's token
    ext2 = ext.clone()
    ext2[0, 2, :3, 3] += 1.0
    with torch.inference_mode():
        tokens2 = cam(ext2, K, (H, W))
    assert not torch.allclose(tokens2[0, 0], tokens[0, 0])
    n = normalize_extrinsics(ext2)
    torch.testing.assert_close(n[0, 0], torch.eye(4))


# ---------------------------------------------------------------------------------- time token


def test_timestamp_normalisation():
    ts = torch.tensor([[3.0, 3.5, 5.0], [2.0, 2.0, 2.0]], dtype=torch.float64)
    u = normalize_timestamps(ts)
    torch.testing.assert_close(u, torch.tensor([[0.0, 0.25, 1.0], [0.0, 0.0, 0.0]]))
    emb = TimeEmbedding(32)
    assert emb.features(ts).shape == (2, 3, 128)
    assert emb(ts).dtype == torch.float32


def test_time_token_is_fps_and_offset_invariant_and_changes_with_time(enc, enc_da3):
    x = _images(3, seed=2)
    ts = torch.tensor([[0.0, 0.1, 0.4]], dtype=torch.float64)
    o = _run(enc, x, ts)
    # same relative times (other frame rate, later start) -> the same features
    o_scaled = _run(enc, x, 2.5 * ts + 100.0)
    torch.testing.assert_close(o_scaled.patch_tokens, o.patch_tokens, atol=1e-5, rtol=1e-5)
    torch.testing.assert_close(o_scaled.time_token, o.time_token, atol=1e-5, rtol=1e-5)
    # other relative times -> other time tokens and features
    o_other = _run(enc, x, torch.tensor([[0.0, 0.3, 0.4]], dtype=torch.float64))
    assert not torch.allclose(o_other.time_token, o.time_token, atol=1e-4)
    assert not torch.allclose(o_other.patch_tokens, o.patch_tokens, atol=1e-4)
    # the time token is not among the patch features and not the camera token
    assert not torch.allclose(o.time_token[:, :, -1], o.camera_token)
    # a DA3 (time-token-free) encoder ignores time altogether
    assert _run(enc_da3, x).time_token is None


def _rope_per_half(q: torch.Tensor, pos: torch.Tensor, freq: float = 100.0) -> torch.Tensor:
    """DA3's formula written out: each half rotated by its axis, rotate-half ``(a, b) -> (-b, a)``."""

    def rope_1d(x, p):
        d = x.shape[-1]
        inv_freq = 1.0 / (freq ** (torch.arange(0, d, 2).float() / d))
        angles = p.to(torch.float32)[..., None] * inv_freq
        angles = torch.cat((angles, angles), dim=-1).to(x.dtype)[:, None]
        half = d // 2
        rotated = torch.cat((-x[..., half:], x[..., :half]), dim=-1)
        return x * angles.cos() + rotated * angles.sin()

    d = q.shape[-1] // 2
    return torch.cat((rope_1d(q[..., :d], pos[..., 0]), rope_1d(q[..., d:], pos[..., 1])), dim=-1)


@pytest.mark.parametrize("dtype", [torch.float32, torch.float16, torch.bfloat16])
@pytest.mark.parametrize("head_dim", [16, 64, 96])
def test_rope_one_pass_rotation_is_bit_identical_to_the_per_half_formula(dtype, head_dim):
    rope = RotaryPositionEmbedding2D(100.0)
    gen = torch.Generator().manual_seed(head_dim)
    q = torch.randn(2, 3, 40, head_dim, generator=gen).to(dtype)
    pos = torch.randint(0, 37, (2, 40, 2), generator=gen)
    assert torch.equal(rope(q, pos), _rope_per_half(q, pos))
    assert torch.equal(rope(q, pos[:1]), _rope_per_half(q, pos[:1]))  # positions broadcast over the batch
    table = rope.table(pos, head_dim, dtype)  # one table serves queries and keys alike
    k = torch.randn(2, 3, 40, head_dim, generator=gen).to(dtype)
    assert torch.equal(rope.rotate(k, table), _rope_per_half(k, pos))
