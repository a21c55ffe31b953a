"""The 4D latent F (paper §3.2) as data: per-frame records and the batched form.

This module imports **no torch** at module level (the API server and the latent store read latents
with numpy only); the few methods that build tensors import torch lazily.

- :class:`FrameLatent` (numpy): one frame's ``patch_tokens`` (4, h, w, 2C), ``camera_token`` (2C,),
  ``time_token`` (4, 2C), one per out layer, or None (DA3 checkpoints have no time token), plus
  metadata.  Serialised by
  :meth:`FrameLatent.to_bytes` / :meth:`FrameLatent.from_bytes` in the format below.
- :class:`VideoLatent` (torch): what ``FourRC.encode`` returns, S frames batched.

Byte format, version 1 (all integers little-endian)
---------------------------------------------------

::

    offset  size  field
    0       4     magic b"4RCF"
    4       2     format version, uint16 (= 1)
    6       2     flags, uint16 (= 0; any other value is rejected)
    8       4     header length L, uint32
    12      4     CRC32 (zlib) of the L header bytes, uint32
    16      L     header: a msgpack map (below)
    16+L    pad   zero bytes up to the next multiple of 16 (payload alignment for frombuffer views)
    P       N     payload: the arrays back to back, C order, each of the header's dtype:
                  patch_tokens (4, h, w, 2C), camera_token (2C,), then time_token (4, 2C) if present

with ``P = ceil((16 + L) / 16) · 16`` and the total length exactly ``P + N``.  Header map keys:

- ``dtype``: numpy dtype string with byte order, ``"<f2"`` or ``"<f4"``;
- ``shapes``: ``{"patch_tokens": [4, h, w, 2C], "camera_token": [2C], "time_token": [4, 2C] | None}``;
- ``payload_nbytes``: N;  ``payload_crc32``: CRC32 (zlib) of the N payload bytes;
- metadata: ``preset`` (str), ``index`` (int, frame number in the video), ``timestamp`` (float,
  seconds from the start of the video), ``patch_grid`` [h, w], ``image_size`` [H, W] (= 14h, 14w),
  ``model_hash`` (str, checkpoint identity, "" if unknown).

:meth:`FrameLatent.from_bytes` checks the magic, version, flags, both CRCs, the padding, the exact
length and the consistency of shapes and metadata, and raises :class:`LatentFormatError` on any
mismatch, so a corrupt or truncated record never decodes to wrong numbers.  Decoding is zero-copy:
the arrays are read-only ``np.frombuffer`` views into the given buffer (keep it alive).
"""

from __future__ import annotations

import struct
import zlib
from collections.abc import Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import msgpack
import numpy as np

if TYPE_CHECKING:  # pragma: no cover
    import torch

__all__ = ["FORMAT_VERSION", "MAGIC", "LatentFormatError", "FrameLatent", "VideoLatent"]

MAGIC = b"4RCF"
FORMAT_VERSION = 1
_PREFIX = struct.Struct("<4sHHII")  # magic, version, flags, header length, header CRC32
_ALIGN = 16
_DTYPES = {"float16": "<f2", "float32": "<f4", "<f2": "<f2", "<f4": "<f4"}
_ARRAYS = ("patch_tokens", "camera_token", "time_token")
_PATCH_SIZE = 14


class LatentFormatError(ValueError):
    """A latent record is not valid format-1 bytes: wrong magic, unknown version, truncated,
    corrupt (CRC mismatch) or inconsistent."""


def _align(n: int) -> int:
    return (n + _ALIGN - 1) // _ALIGN * _ALIGN


def _byte_view(a: np.ndarray) -> memoryview:
    """The bytes of a C-contiguous array, without a copy."""
    return memoryview(a.reshape(-1).view(np.uint8))


def _check_grid(pair: Any, name: str) -> tuple[int, int]:
    try:
        a, b = (int(v) for v in pair)
    except (TypeError, ValueError) as e:
        raise ValueError(f"{name} must be a pair of ints, got {pair!r}") from e
    return a, b


@dataclass
class FrameLatent:
    """One frame of the 4D latent (numpy).

    - ``patch_tokens`` (4, h, w, 2C): the 4 out-layer features [local ‖ global-normalised];
    - ``camera_token`` (2C,): token 0 of the last out layer (un-normalised);
    - ``time_token`` (4, 2C) or None: the encoded time token of each out layer (None for DA3
      checkpoints); the released motion head reads all four (their global halves);
    - ``preset``, ``index`` (frame number in the video), ``timestamp`` (s), ``patch_grid`` (h, w),
      ``image_size`` (H, W) = (14h, 14w), ``model_hash`` (checkpoint identity, "" if unknown).

    Arrays are float16 or float32 (all the same dtype); they may be read-only views (from_bytes).
    """

    patch_tokens: np.ndarray
    camera_token: np.ndarray
    time_token: np.ndarray | None
    preset: str
    index: int
    timestamp: float
    patch_grid: tuple[int, int]
    image_size: tuple[int, int]
    model_hash: str = ""

    def __post_init__(self) -> None:
        self.patch_grid = _check_grid(self.patch_grid, "patch_grid")
        self.image_size = _check_grid(self.image_size, "image_size")
        self.index = int(self.index)
        self.timestamp = float(self.timestamp)
        self.preset = str(self.preset)
        self.model_hash = str(self.model_hash)
        pt, ct, tt = self.patch_tokens, self.camera_token, self.time_token
        if not all(isinstance(a, np.ndarray) for a in (pt, ct)) or (tt is not None and not isinstance(tt, np.ndarray)):
            raise TypeError("FrameLatent arrays must be numpy arrays")
        h, w = self.patch_grid
        if pt.ndim != 4 or pt.shape[:3] != (4, h, w):
            raise ValueError(f"patch_tokens must be (4, {h}, {w}, 2C), got {pt.shape}")
        dim = pt.shape[3]
        if ct.shape != (dim,):
            raise ValueError(f"camera_token must be ({dim},), got {ct.shape}")
        if tt is not None and tt.shape != (4, dim):
            raise ValueError(f"time_token must be (4, {dim}), got {tt.shape}")
        dtypes = {a.dtype for a in (pt, ct, tt) if a is not None}
        if len(dtypes) != 1 or next(iter(dtypes)).kind != "f":
            raise ValueError(f"FrameLatent arrays must share one float dtype, got {sorted(map(str, dtypes))}")

    # ------------------------------------------------------------------ properties

    @property
    def feature_dim(self) -> int:
        """2C."""
        return int(self.patch_tokens.shape[-1])

    @property
    def dtype(self) -> np.dtype:
        return self.patch_tokens.dtype

    @property
    def nbytes(self) -> int:
        """Bytes held by the arrays (patch + camera + time tokens), at their current dtype."""
        return int(sum(a.nbytes for a in self._arrays()))

    def _arrays(self) -> list[np.ndarray]:
        return [a for a in (self.patch_tokens, self.camera_token, self.time_token) if a is not None]

    # ------------------------------------------------------------------ bytes

    def to_bytes(self, dtype: str = "float16") -> bytes:
        """Serialise (format version 1, see the module docstring).  ``dtype`` "float16" | "float32"
        (or "<f2" | "<f4").  Raises ValueError if a finite value overflows float16."""
        if dtype not in _DTYPES:
            raise ValueError(f"dtype must be float16 or float32, got {dtype!r}")
        dt = np.dtype(_DTYPES[dtype])
        arrays = []
        for a in self._arrays():
            with np.errstate(over="ignore"):  # overflow is reported below, as an error
                c = np.ascontiguousarray(a, dtype=dt)
            if dt.itemsize == 2 and not np.isfinite(c).all() and np.isfinite(a).all():
                raise ValueError("latent values overflow float16; serialise with dtype='float32'")
            arrays.append(c)
        payload_nbytes = sum(a.nbytes for a in arrays)
        crc = 0
        for a in arrays:
            crc = zlib.crc32(_byte_view(a), crc)
        header = msgpack.packb(
            {
                "dtype": dt.str,
                "shapes": {
                    "patch_tokens": list(self.patch_tokens.shape),
                    "camera_token": list(self.camera_token.shape),
                    "time_token": None if self.time_token is None else list(self.time_token.shape),
                },
                "payload_nbytes": payload_nbytes,
                "payload_crc32": crc,
                "preset": self.preset,
                "index": self.index,
                "timestamp": self.timestamp,
                "patch_grid": list(self.patch_grid),
                "image_size": list(self.image_size),
                "model_hash": self.model_hash,
            },
            use_bin_type=True,
        )
        prefix = _PREFIX.pack(MAGIC, FORMAT_VERSION, 0, len(header), zlib.crc32(header))
        pad = bytes(_align(_PREFIX.size + len(header)) - _PREFIX.size - len(header))
        # One copy: join reads the arrays through memoryviews (no tobytes()).
        return b"".join([prefix, header, pad, *(_byte_view(a) for a in arrays)])

    @classmethod
    def from_bytes(cls, data: bytes | bytearray | memoryview) -> FrameLatent:
        """Parse and verify a record; the arrays are read-only views into ``data``."""
        # A memoryview throughout: slices of it (header, CRC input, arrays) copy nothing.
        try:
            buf = memoryview(data).cast("B")
        except TypeError as e:
            raise LatentFormatError(f"not a contiguous bytes-like object: {type(data).__name__}") from e
        n = len(buf)
        if n < _PREFIX.size:
            raise LatentFormatError(f"record too short ({n} bytes)")
        magic, version, flags, hlen, hcrc = _PREFIX.unpack_from(buf, 0)
        if magic != MAGIC:
            raise LatentFormatError(f"bad magic {bytes(magic)!r} (expected {MAGIC!r})")
        if version != FORMAT_VERSION:
            raise LatentFormatError(f"unknown latent format version {version} (this reader knows {FORMAT_VERSION})")
        if flags != 0:
            raise LatentFormatError(f"unknown flags {flags:#x}")
        hstart = _PREFIX.size
        pstart = _align(hstart + hlen)
        if n < pstart:
            raise LatentFormatError(f"truncated record: {n} bytes, header needs {pstart}")
        header_bytes = buf[hstart : hstart + hlen]
        if zlib.crc32(header_bytes) != hcrc:
            raise LatentFormatError("header CRC32 mismatch (corrupt record)")
        if any(buf[hstart + hlen : pstart]):
            raise LatentFormatError("non-zero header padding (corrupt record)")
        try:
            hdr = msgpack.unpackb(header_bytes, raw=False)
            dt = np.dtype(hdr["dtype"])
            shapes = hdr["shapes"]
            payload_nbytes = int(hdr["payload_nbytes"])
            payload_crc = int(hdr["payload_crc32"])
            meta = {
                "preset": str(hdr["preset"]),
                "index": int(hdr["index"]),
                "timestamp": float(hdr["timestamp"]),
                "patch_grid": tuple(int(v) for v in hdr["patch_grid"]),
                "image_size": tuple(int(v) for v in hdr["image_size"]),
                "model_hash": str(hdr["model_hash"]),
            }
            shape_list = [None if shapes[k] is None else tuple(int(v) for v in shapes[k]) for k in _ARRAYS]
        except LatentFormatError:
            raise
        except Exception as e:  # malformed msgpack, missing keys, wrong types
            raise LatentFormatError(f"malformed header: {e}") from e
        if dt.str not in ("<f2", "<f4"):
            raise LatentFormatError(f"unsupported dtype {dt.str}")
        if shape_list[0] is None or shape_list[1] is None:
            raise LatentFormatError("patch_tokens and camera_token are required")
        sizes = [0 if s is None else int(np.prod(s)) * dt.itemsize for s in shape_list]
        if sum(sizes) != payload_nbytes:
            raise LatentFormatError(f"payload size {payload_nbytes} does not match the shapes ({sum(sizes)})")
        if n != pstart + payload_nbytes:
            kind = "truncated" if n < pstart + payload_nbytes else "trailing bytes in"
            raise LatentFormatError(f"{kind} record: {n} bytes, expected {pstart + payload_nbytes}")
        if zlib.crc32(buf[pstart:]) != payload_crc:
            raise LatentFormatError("payload CRC32 mismatch (corrupt record)")
        arrays: list[np.ndarray | None] = []
        off = pstart
        for shape, size in zip(shape_list, sizes):
            if shape is None:
                arrays.append(None)
                continue
            a = np.frombuffer(buf, dtype=dt, count=size // dt.itemsize, offset=off).reshape(shape)
            arrays.append(a)
            off += size
        try:
            return cls(arrays[0], arrays[1], arrays[2], **meta)
        except (TypeError, ValueError) as e:
            raise LatentFormatError(f"inconsistent record: {e}") from e


@dataclass
class VideoLatent:
    """The latent of S frames, batched (torch; what ``FourRC.encode`` returns).

    - ``patch_tokens`` (S, 4, h, w, 2C), ``camera_tokens`` (S, 2C), ``time_tokens`` (S, 4, 2C) | None;
    - ``timestamps`` (S,) seconds, ``indices`` (S,) frame numbers in the video;
    - ``reference_view``: position (0..S-1) of the view whose camera is the world frame, -1 if it
      is not among these frames (after :meth:`select`) or unknown;
    - ``preset``, ``image_size`` (H, W), ``model_hash``.
    """

    patch_tokens: torch.Tensor
    camera_tokens: torch.Tensor
    time_tokens: torch.Tensor | None
    timestamps: torch.Tensor
    indices: torch.Tensor
    reference_view: int
    preset: str
    image_size: tuple[int, int]
    model_hash: str = ""

    def __post_init__(self) -> None:
        self.image_size = _check_grid(self.image_size, "image_size")
        self.reference_view = int(self.reference_view)
        S = self.patch_tokens.shape[0]
        if self.patch_tokens.dim() != 5 or self.patch_tokens.shape[1] != 4:
            raise ValueError(f"patch_tokens must be (S, 4, h, w, 2C), got {tuple(self.patch_tokens.shape)}")
        dim = self.patch_tokens.shape[-1]
        if tuple(self.camera_tokens.shape) != (S, dim):
            raise ValueError(f"camera_tokens must be ({S}, {dim}), got {tuple(self.camera_tokens.shape)}")
        if self.time_tokens is not None and tuple(self.time_tokens.shape) != (S, 4, dim):
            raise ValueError(f"time_tokens must be ({S}, 4, {dim}), got {tuple(self.time_tokens.shape)}")
        if tuple(self.timestamps.shape) != (S,) or tuple(self.indices.shape) != (S,):
            raise ValueError("timestamps and indices must be (S,)")

    def __len__(self) -> int:
        return int(self.patch_tokens.shape[0])

    @property
    def num_frames(self) -> int:
        return len(self)

    @property
    def patch_grid(self) -> tuple[int, int]:
        return int(self.patch_tokens.shape[2]), int(self.patch_tokens.shape[3])

    @property
    def feature_dim(self) -> int:
        return int(self.patch_tokens.shape[-1])

    def to(self, device) -> VideoLatent:
        """A copy with the token tensors on ``device`` (timestamps / indices too)."""
        return VideoLatent(
            self.patch_tokens.to(device),
            self.camera_tokens.to(device),
            None if self.time_tokens is None else self.time_tokens.to(device),
            self.timestamps.to(device),
            self.indices.to(device),
            self.reference_view,
            self.preset,
            self.image_size,
            self.model_hash,
        )

    def split(self) -> list[FrameLatent]:
        """Per-frame numpy records (float32, on the CPU; the arrays are views of one host copy)."""
        pt = self.patch_tokens.detach().float().cpu().contiguous().numpy()
        ct = self.camera_tokens.detach().float().cpu().contiguous().numpy()
        tt = None if self.time_tokens is None else self.time_tokens.detach().float().cpu().contiguous().numpy()
        ts = self.timestamps.detach().cpu().double().numpy()
        ix = self.indices.detach().cpu().long().numpy()
        grid = self.patch_grid
        return [
            FrameLatent(
                patch_tokens=pt[s],
                camera_token=ct[s],
                time_token=None if tt is None else tt[s],
                preset=self.preset,
                index=int(ix[s]),
                timestamp=float(ts[s]),
                patch_grid=grid,
                image_size=self.image_size,
                model_hash=self.model_hash,
            )
            for s in range(len(self))
        ]

    @classmethod
    def from_frames(cls, frames: Sequence[FrameLatent], device=None, reference_view: int = -1) -> VideoLatent:
        """Stack per-frame records back into float32 tensors on ``device``.

        The frames must agree on preset, patch grid, image size, feature width, model hash and on
        having a time token.  Per-frame records do not carry the reference view: pass its position
        within ``frames`` if known (the store keeps it in the video's metadata), else -1.
        """
        import torch

        frames = list(frames)
        if not frames:
            raise ValueError("from_frames needs at least one frame")
        f0 = frames[0]
        has_time = f0.time_token is not None
        for f in frames[1:]:
            if (f.preset, f.patch_grid, f.image_size, f.feature_dim, f.model_hash) != (
                f0.preset,
                f0.patch_grid,
                f0.image_size,
                f0.feature_dim,
                f0.model_hash,
            ):
                raise ValueError("frames disagree on preset / patch grid / image size / width / model hash")
            if (f.time_token is not None) != has_time:
                raise ValueError("frames disagree on having a time token")

        def stack(arrs):
            # np.stack copies (and upcasts) once; torch.from_numpy shares that copy.
            return torch.from_numpy(np.stack([np.asarray(a, dtype=np.float32) for a in arrs])).to(device)

        return cls(
            patch_tokens=stack([f.patch_tokens for f in frames]),
            camera_tokens=stack([f.camera_token for f in frames]),
            time_tokens=stack([f.time_token for f in frames]) if has_time else None,
            timestamps=torch.tensor([f.timestamp for f in frames], dtype=torch.float64, device=device),
            indices=torch.tensor([f.index for f in frames], dtype=torch.long, device=device),
            reference_view=reference_view,
            preset=f0.preset,
            image_size=f0.image_size,
            model_hash=f0.model_hash,
        )

    def select(self, positions) -> VideoLatent:
        """The frames at ``positions`` (positions 0..S-1 along this latent, in the given order; not
        the video frame numbers of ``indices``).  ``reference_view`` follows its frame (-1 if that
        frame is not selected)."""
        import torch

        pos = torch.as_tensor(positions, dtype=torch.long).reshape(-1)
        if pos.numel() and (pos.min() < -len(self) or pos.max() >= len(self)):
            raise IndexError(f"positions out of range for {len(self)} frames")
        pos = pos % max(len(self), 1)
        hits = (pos == self.reference_view).nonzero().flatten() if self.reference_view >= 0 else pos[:0]
        dev = self.patch_tokens.device
        p = pos.to(dev)
        return VideoLatent(
            patch_tokens=self.patch_tokens[p],
            camera_tokens=self.camera_tokens[p],
            time_tokens=None if self.time_tokens is None else self.time_tokens[p],
            timestamps=self.timestamps[pos.to(self.timestamps.device)],
            indices=self.indices[pos.to(self.indices.device)],
            reference_view=int(hits[0]) if hits.numel() else -1,
            preset=self.preset,
            image_size=self.image_size,
            model_hash=self.model_hash,
        )
