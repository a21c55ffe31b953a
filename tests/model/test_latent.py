"""fourrc.model.latent: the FrameLatent byte format, its integrity checks, and VideoLatent
split / from_frames / select.  The module must not import torch."""

from __future__ import annotations

import struct
import subprocess
import sys
import zlib

import msgpack
import numpy as np
import pytest

from fourrc.model.latent import FORMAT_VERSION, MAGIC, FrameLatent, LatentFormatError, VideoLatent

H_, W_, DIM = 2, 3, 16


def _frame(seed: int = 0, time: bool = True, index: int = 7, dtype=np.float32) -> FrameLatent:
    rng = np.random.default_rng(seed)
    return FrameLatent(
        patch_tokens=(rng.standard_normal((4, H_, W_, DIM)) * 3).astype(dtype),
        camera_token=rng.standard_normal(DIM).astype(dtype),
        time_token=rng.standard_normal((4, DIM)).astype(dtype) if time else None,
        preset="tiny",
        index=index,
        timestamp=0.25 * index,
        patch_grid=(H_, W_),
        image_size=(14 * H_, 14 * W_),
        model_hash="sha256:abc123",
    )


def _same_meta(a: FrameLatent, b: FrameLatent) -> None:
    for k in ("preset", "index", "timestamp", "patch_grid", "image_size", "model_hash"):
        assert getattr(a, k) == getattr(b, k), k


@pytest.mark.parametrize("time", [True, False])
def test_float32_round_trip_is_exact(time):
    f = _frame(time=time)
    g = FrameLatent.from_bytes(f.to_bytes("float32"))
    assert g.patch_tokens.dtype == np.float32
    np.testing.assert_array_equal(g.patch_tokens, f.patch_tokens)
    np.testing.assert_array_equal(g.camera_token, f.camera_token)
    if time:
        np.testing.assert_array_equal(g.time_token, f.time_token)
    else:
        assert g.time_token is None
    _same_meta(f, g)


def test_float16_round_trip_is_fp16_rounding():
    f = _frame()
    g = FrameLatent.from_bytes(f.to_bytes("float16"))
    assert g.patch_tokens.dtype == np.float16
    np.testing.assert_array_equal(g.patch_tokens, f.patch_tokens.astype(np.float16))
    np.testing.assert_array_equal(g.time_token, f.time_token.astype(np.float16))
    rel = np.abs(g.patch_tokens.astype(np.float32) - f.patch_tokens) / np.maximum(np.abs(f.patch_tokens), 1e-3)
    assert rel.max() <= 2.0**-11 + 1e-7
    assert f.nbytes == (4 * H_ * W_ * DIM + 5 * DIM) * 4 and g.nbytes == f.nbytes // 2
    _same_meta(f, g)


def test_header_layout_and_fields():
    f = _frame()
    b = f.to_bytes("float16")
    magic, version, flags, hlen, hcrc = struct.unpack_from("<4sHHII", b, 0)
    assert (magic, version, flags) == (MAGIC, FORMAT_VERSION, 0) == (b"4RCF", 1, 0)
    header = b[16 : 16 + hlen]
    assert zlib.crc32(header) == hcrc
    hdr = msgpack.unpackb(header)
    start = -(-(16 + hlen) // 16) * 16
    payload = b[start:]
    assert hdr["dtype"] == "<f2"
    assert hdr["shapes"] == {"patch_tokens": [4, H_, W_, DIM], "camera_token": [DIM], "time_token": [4, DIM]}
    assert hdr["payload_nbytes"] == len(payload) == (4 * H_ * W_ * DIM + 5 * DIM) * 2
    assert hdr["payload_crc32"] == zlib.crc32(payload)
    assert (hdr["preset"], hdr["index"], hdr["timestamp"], hdr["model_hash"]) == ("tiny", 7, 1.75, "sha256:abc123")
    assert hdr["patch_grid"] == [H_, W_] and hdr["image_size"] == [28, 42]
    assert b[16 + hlen : start] == bytes(start - 16 - hlen)
    # raw little-endian arrays back to back: patch tokens, camera token, time token
    n_pt = 4 * H_ * W_ * DIM * 2
    np.testing.assert_array_equal(
        np.frombuffer(payload[:n_pt], "<f2").reshape(4, H_, W_, DIM), f.patch_tokens.astype("<f2")
    )
    np.testing.assert_array_equal(np.frombuffer(payload[n_pt : n_pt + 2 * DIM], "<f2"), f.camera_token.astype("<f2"))
    np.testing.assert_array_equal(
        np.frombuffer(payload[n_pt + 2 * DIM :], "<f2").reshape(4, DIM), f.time_token.astype("<f2")
    )


def test_decoding_is_zero_copy_and_accepts_buffers():
    b = _frame().to_bytes("float32")
    g = FrameLatent.from_bytes(b)
    assert np.shares_memory(g.patch_tokens, np.frombuffer(b, np.uint8))
    assert not g.patch_tokens.flags.writeable
    for buf in (bytearray(b), memoryview(b)):
        np.testing.assert_array_equal(FrameLatent.from_bytes(buf).patch_tokens, g.patch_tokens)


def test_every_single_byte_corruption_is_detected():
    b = _frame(time=False).to_bytes("float16")
    for i in range(len(b)):
        bad = bytearray(b)
        bad[i] ^= 0x5A
        with pytest.raises(LatentFormatError):
            FrameLatent.from_bytes(bytes(bad))


def test_truncation_and_trailing_bytes_are_detected():
    b = _frame().to_bytes("float16")
    for n in list(range(0, 64)) + [len(b) // 2, len(b) - 2, len(b) - 1]:
        with pytest.raises(LatentFormatError):
            FrameLatent.from_bytes(b[:n])
    with pytest.raises(LatentFormatError, match="trailing"):
        FrameLatent.from_bytes(b + b"\0")


def test_bad_magic_unknown_version_and_garbage():
    b = _frame().to_bytes("float16")
    with pytest.raises(LatentFormatError, match="magic"):
        FrameLatent.from_bytes(b"XXXX" + b[4:])
    v2 = bytearray(b)
    struct.pack_into("<H", v2, 4, 2)
    with pytest.raises(LatentFormatError, match="version 2"):
        FrameLatent.from_bytes(bytes(v2))
    with pytest.raises(LatentFormatError):
        FrameLatent.from_bytes(b"")
    with pytest.raises(LatentFormatError):
        FrameLatent.from_bytes(None)  # type: ignore[arg-type]
    # a well-formed prefix whose (correctly checksummed) header is not a valid record
    header = msgpack.packb({"dtype": "<f2"})
    rec = struct.pack("<4sHHII", MAGIC, 1, 0, len(header), zlib.crc32(header)) + header
    rec += bytes(-len(rec) % 16)
    with pytest.raises(LatentFormatError, match="malformed"):
        FrameLatent.from_bytes(rec)


def test_float16_overflow_refuses_to_encode():
    f = _frame()
    f.patch_tokens[0, 0, 0, 0] = 1e6
    with pytest.raises(ValueError, match="overflow"):
        f.to_bytes("float16")
    assert FrameLatent.from_bytes(f.to_bytes("float32")).patch_tokens[0, 0, 0, 0] == 1e6


def test_frame_validation():
    f = _frame()
    with pytest.raises(ValueError):
        FrameLatent(f.patch_tokens, f.camera_token[:-1], None, "tiny", 0, 0.0, (H_, W_), (28, 42))
    with pytest.raises(ValueError):
        FrameLatent(f.patch_tokens, f.camera_token, None, "tiny", 0, 0.0, (W_, H_), (42, 28))
    with pytest.raises(ValueError):
        FrameLatent(f.patch_tokens, f.camera_token.astype(np.float16), None, "tiny", 0, 0.0, (H_, W_), (28, 42))
    with pytest.raises(ValueError):
        f.to_bytes("bfloat16")


# ---------------------------------------------------------------------------------- VideoLatent


def _video(S: int = 3, time: bool = True):
    import torch

    g = torch.Generator().manual_seed(0)
    return VideoLatent(
        patch_tokens=torch.randn(S, 4, H_, W_, DIM, generator=g),
        camera_tokens=torch.randn(S, DIM, generator=g),
        time_tokens=torch.randn(S, 4, DIM, generator=g) if time else None,
        timestamps=torch.tensor([0.0, 0.2, 0.4, 0.6, 0.8][:S], dtype=torch.float64),
        indices=torch.tensor([0, 5, 10, 15, 20][:S]),
        reference_view=1,
        preset="tiny",
        image_size=(28, 42),
        model_hash="h",
    )


@pytest.mark.parametrize("time", [True, False])
def test_split_bytes_from_frames_round_trip(time):
    import torch

    v = _video(time=time)
    frames = v.split()
    assert len(frames) == 3 and all(isinstance(f, FrameLatent) for f in frames)
    assert [f.index for f in frames] == [0, 5, 10] and [f.timestamp for f in frames] == [0.0, 0.2, 0.4]
    assert frames[2].patch_grid == (H_, W_) and frames[2].image_size == (28, 42) and frames[2].model_hash == "h"
    back = VideoLatent.from_frames([FrameLatent.from_bytes(f.to_bytes("float32")) for f in frames], reference_view=1)
    assert back.patch_tokens.dtype == torch.float32 and back.patch_grid == (H_, W_) and len(back) == 3
    assert torch.equal(back.patch_tokens, v.patch_tokens) and torch.equal(back.camera_tokens, v.camera_tokens)
    assert (back.time_tokens is None) == (not time) and (not time or torch.equal(back.time_tokens, v.time_tokens))
    assert torch.equal(back.timestamps, v.timestamps) and torch.equal(back.indices, v.indices)
    assert (back.reference_view, back.preset, back.image_size, back.model_hash) == (1, "tiny", (28, 42), "h")
    # fp16 records come back as fp32 tensors holding the fp16-rounded values
    half = VideoLatent.from_frames([FrameLatent.from_bytes(f.to_bytes("float16")) for f in frames])
    assert half.patch_tokens.dtype == torch.float32 and half.reference_view == -1
    assert torch.equal(half.patch_tokens, v.patch_tokens.half().float())


def test_from_frames_rejects_mixed_frames():
    a, b = _frame(0), _frame(1, time=False)
    with pytest.raises(ValueError):
        VideoLatent.from_frames([a, b])
    with pytest.raises(ValueError):
        VideoLatent.from_frames([])


def test_select_follows_the_reference_view():
    import torch

    v = _video(S=5)
    s = v.select([3, 1])
    assert len(s) == 2 and torch.equal(s.patch_tokens, v.patch_tokens[[3, 1]])
    assert torch.equal(s.indices, torch.tensor([15, 5])) and s.reference_view == 1
    assert v.select([0, 2]).reference_view == -1
    assert torch.equal(v.select(torch.tensor([4])).time_tokens, v.time_tokens[4:5])
    with pytest.raises(IndexError):
        v.select([5])


def test_latent_module_does_not_import_torch():
    code = (
        "import sys; import fourrc.model.latent as L;"
        "import numpy as np;"
        "f = L.FrameLatent(np.zeros((4, 1, 1, 4), np.float32), np.zeros(4, np.float32), None, 't', 0, 0.0, (1, 1), (14, 14));"
        "L.FrameLatent.from_bytes(f.to_bytes());"
        "sys.exit(1 if 'torch' in sys.modules else 0)"
    )
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert proc.returncode == 0, proc.stdout + proc.stderr
