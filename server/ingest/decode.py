"""Probe and decode uploaded videos with OpenCV, sampling frames by their real timestamps.

Container frame counts and frame rates are not trusted: a first pass reads every frame's
presentation timestamp (``grab`` only, no colour conversion), the frames to keep are chosen from
those timestamps, and a second pass retrieves just those, converting and resizing each as it is
decoded.  Memory holds only the kept frames (already resized by ``frame_transform``), one
decoded frame at a time and the timestamps (bounded by ``max_scan_frames``), never the whole
video.  Hostile files are bounded before any full-size frame is decoded: the container's frame
size is checked against ``max_pixels`` right after opening (and every decoded frame again), and
scanning stops at ``max_scan_frames`` frames or ``max_duration_s`` seconds.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import asdict, dataclass
from pathlib import Path

import cv2
import numpy as np

from fourrc.model.preprocess import DEFAULT_MAX_FRAMES
from fourrc.server.errors import Unprocessable


class UndecodableVideo(Unprocessable):
    code = "undecodable_video"


@dataclass(frozen=True)
class Sampling:
    """How frames are chosen from a video.

    - default (neither ``stride`` nor ``fps``): ``max_frames`` frames spread uniformly over
      [start, end] by timestamp;
    - ``stride=k``: every k-th decoded frame from ``start``, at most ``max_frames``;
    - ``fps=f``: the first frame at or after each multiple of 1/f seconds from ``start``, at
      most ``max_frames``.
    """

    max_frames: int = DEFAULT_MAX_FRAMES
    stride: int | None = None
    fps: float | None = None
    start: float = 0.0
    end: float | None = None

    def __post_init__(self):
        if self.max_frames < 1:
            raise Unprocessable("max_frames must be >= 1", code="invalid_sampling")
        if self.stride is not None and self.fps is not None:
            raise Unprocessable("give stride or fps, not both", code="invalid_sampling")
        if self.stride is not None and self.stride < 1:
            raise Unprocessable("stride must be >= 1", code="invalid_sampling")
        if self.fps is not None and not (self.fps > 0 and math.isfinite(self.fps)):
            raise Unprocessable("fps must be a positive number", code="invalid_sampling")
        if self.start < 0 or not math.isfinite(self.start):
            raise Unprocessable("start must be >= 0 seconds", code="invalid_sampling")
        if self.end is not None and not self.end > self.start:
            raise Unprocessable("end must be after start", code="invalid_sampling")

    def to_dict(self) -> dict:
        return asdict(self)


@dataclass
class Probe:
    width: int
    height: int
    frame_count: int  # frames that really decode
    duration_s: float  # last timestamp - first timestamp


@dataclass
class DecodedVideo:
    frames: np.ndarray  # (S, H, W, 3) uint8 RGB (after frame_transform)
    timestamps: np.ndarray  # (S,) float64 seconds from the start of the video
    source_indices: np.ndarray  # (S,) index of each kept frame among all decoded frames
    source_size: tuple[int, int]  # (H0, W0) of the decoded video
    decoded_frames: int  # how many frames the video really has


# FFmpeg "decodes" some non-video files as video: its tty demuxer renders any text file as
# ANSI art.  Those codecs are refused.
TEXT_CODECS = {b"ansi"}


def frame_too_large(height: int, width: int, max_pixels: int) -> Unprocessable:
    return Unprocessable(
        f"video frames of {width}x{height} pixels exceed the limit of {max_pixels} pixels per frame",
        code="frame_too_large",
    )


def _check_pixels(height: int, width: int, max_pixels: int | None) -> None:
    if max_pixels is not None and height * width > max_pixels:
        raise frame_too_large(height, width, max_pixels)


def _open(path: Path, max_pixels: int | None = None) -> cv2.VideoCapture:
    cap = cv2.VideoCapture(str(path), cv2.CAP_FFMPEG)
    if not cap.isOpened():
        raise UndecodableVideo("the upload is not a video OpenCV can decode (unknown or truncated container)")
    fourcc = (int(cap.get(cv2.CAP_PROP_FOURCC)) & 0xFFFFFFFF).to_bytes(4, "little")
    if fourcc in TEXT_CODECS:
        cap.release()
        raise UndecodableVideo("the upload is not a video (it decodes only as text)")
    # the stream's declared size, known before a frame is decoded: a hostile header claiming a
    # huge frame is refused before the decoder allocates it
    try:
        _check_pixels(int(cap.get(cv2.CAP_PROP_FRAME_HEIGHT)), int(cap.get(cv2.CAP_PROP_FRAME_WIDTH)), max_pixels)
    except Unprocessable:
        cap.release()
        raise
    return cap


def _too_long(seconds: float, max_duration_s: float) -> Unprocessable:
    return Unprocessable(
        f"the video is longer than the limit of {max_duration_s:g} s (at least {seconds:.1f} s)", code="video_too_long"
    )


def probe(
    path: Path, max_scan_frames: int | None = None, max_duration_s: float | None = None, max_pixels: int | None = None
) -> Probe:
    """Validate an upload before accepting it: the container opens, its frames are at most
    ``max_pixels``, the first frame decodes, and every frame's packet can be read (a file cut
    short decodes fewer frames than its container announces) up to ``max_scan_frames`` frames
    and ``max_duration_s`` seconds.  Reads timestamps only; frames are not converted or kept."""
    cap = _open(path, max_pixels)
    try:
        announced = cap.get(cv2.CAP_PROP_FRAME_COUNT)
        rate = cap.get(cv2.CAP_PROP_FPS)
        ok, frame = cap.read()
        if not ok or frame is None or frame.ndim != 3:
            raise UndecodableVideo("the upload has no decodable video frame")
        _check_pixels(frame.shape[0], frame.shape[1], max_pixels)
        first = cap.get(cv2.CAP_PROP_POS_MSEC) / 1000.0
        last, count = first, 1
        while cap.grab():
            count += 1
            last = cap.get(cv2.CAP_PROP_POS_MSEC) / 1000.0
            if max_scan_frames is not None and count > max_scan_frames:
                raise Unprocessable(f"the video has more than {max_scan_frames} frames", code="video_too_long")
            if max_duration_s is not None and last - first > max_duration_s:
                raise _too_long(last - first, max_duration_s)
    finally:
        cap.release()
    if _truncated(count, last - first, announced, rate):
        raise UndecodableVideo(
            f"the video is truncated: {count} of the {int(announced)} frames its container announces decode",
            code="truncated_video",
        )
    return Probe(
        width=int(frame.shape[1]), height=int(frame.shape[0]), frame_count=count, duration_s=max(last - first, 0.0)
    )


def _truncated(count: int, span_s: float, announced: float, rate: float) -> bool:
    """A file cut short decodes fewer frames *and* less time than its container announces.
    Both must fall short: for Matroska/WebM, OpenCV announces duration x a guessed rate as the
    frame count, which a complete variable-frame-rate file does not reach (its duration it does)."""
    if not (announced and announced > 0):
        return False  # no count announced (raw streams): nothing to compare with
    if count >= 0.9 * announced - 1:
        return False
    if rate and math.isfinite(rate) and rate > 0:
        return span_s + 1.0 / rate < 0.9 * announced / rate
    return True


def _repair_timestamps(ts: np.ndarray, fps: float) -> np.ndarray:
    """Strictly increasing timestamps from the container's: an entry not after every one before it
    (a repeated or missing time) is interpolated between its good neighbours, or continued at the
    container's rate after the last good one; only with fewer than two good entries (no real
    timestamps at all) is the whole clip spaced at that rate."""
    before = np.maximum.accumulate(np.concatenate([[-np.inf], ts[:-1]]))
    good = ts > before
    if good.sum() < 2:
        return ts[0] + np.arange(ts.size) / fps
    idx = np.arange(ts.size)
    out = ts.copy()
    last = int(np.flatnonzero(good)[-1])
    inner = ~good & (idx < last)
    out[inner] = np.interp(idx[inner], idx[good], ts[good])
    out[last + 1 :] = ts[last] + (idx[last + 1 :] - last) / fps
    return out


def _timestamps(path: Path, max_scan_frames: int | None = None, max_pixels: int | None = None) -> np.ndarray:
    cap = _open(path, max_pixels)
    stamps = []
    try:
        while cap.grab():
            stamps.append(cap.get(cv2.CAP_PROP_POS_MSEC) / 1000.0)
            if max_scan_frames is not None and len(stamps) > max_scan_frames:
                break  # the caller refuses it; stop decoding now
    finally:
        cap.release()
    ts = np.asarray(stamps, dtype=np.float64)
    if ts.size and not np.all(np.diff(ts) > 0):
        # Some containers report no or repeated timestamps: repair those entries only
        ts = _repair_timestamps(ts, _container_fps(path))
    return ts


def _container_fps(path: Path) -> float:
    cap = cv2.VideoCapture(str(path), cv2.CAP_FFMPEG)
    fps = cap.get(cv2.CAP_PROP_FPS)
    cap.release()
    return fps if fps and math.isfinite(fps) and fps > 0 else 30.0


def _nearest_distinct(t: np.ndarray, m: int) -> np.ndarray:
    """Positions of m distinct frames of ``t`` (n > m increasing times), in order: the nearest to
    each of m evenly spaced times over [t[0], t[-1]] (ties to the later frame), pushed apart where
    a variable frame rate puts two targets on one frame."""
    n = t.size
    target = np.linspace(t[0], t[-1], m)
    right = np.clip(np.searchsorted(t, target), 1, n - 1)
    left = right - 1
    pos = np.where(target - t[left] < t[right] - target - 1e-9, left, right)
    k = np.arange(m)
    slack = np.clip(pos - k, 0, n - m)  # room for the k frames before and the m-k-1 after
    return np.maximum.accumulate(slack) + k


def select_frames(timestamps: np.ndarray, sampling: Sampling) -> np.ndarray:
    """Indices (into ``timestamps``) of the frames to keep, in order.  Pure function."""
    t = np.asarray(timestamps, dtype=np.float64)
    end = np.inf if sampling.end is None else sampling.end
    window = np.flatnonzero((t >= sampling.start - 1e-9) & (t <= end + 1e-9))
    if window.size == 0:
        return window
    if sampling.stride is not None:
        picked = window[:: sampling.stride]
    elif sampling.fps is not None:
        slot = np.floor((t[window] - sampling.start) * sampling.fps + 1e-6).astype(np.int64)
        first_of_slot = np.concatenate([[True], slot[1:] != slot[:-1]])
        picked = window[first_of_slot]
    else:
        if window.size <= sampling.max_frames:
            return window
        picked = window[_nearest_distinct(t[window], sampling.max_frames)]
    return picked[: sampling.max_frames]


def decode(
    path: Path,
    sampling: Sampling,
    frame_transform: Callable[[np.ndarray], np.ndarray] | None = None,
    max_scan_frames: int | None = None,
    max_duration_s: float | None = None,
    max_pixels: int | None = None,
) -> DecodedVideo:
    """Decode the sampled frames of ``path`` as RGB uint8, each passed through ``frame_transform``."""
    stamps = _timestamps(path, max_scan_frames, max_pixels)
    if max_scan_frames is not None and stamps.size > max_scan_frames:
        raise Unprocessable(
            f"the video has more than {max_scan_frames} frames (the limit)",
            code="video_too_long",
        )
    if max_duration_s is not None and stamps.size and stamps[-1] - stamps[0] > max_duration_s:
        raise _too_long(stamps[-1] - stamps[0], max_duration_s)
    if stamps.size == 0:
        raise UndecodableVideo("the upload has no decodable video frame")
    keep = select_frames(stamps, sampling)
    if keep.size == 0:
        end = "the end" if sampling.end is None else f"end={sampling.end}s"
        raise Unprocessable(
            f"no frame between start={sampling.start}s and {end} (the video spans {stamps[0]:.3f}-{stamps[-1]:.3f}s)",
            code="empty_sampling",
        )
    wanted = set(keep.tolist())
    frames: list[np.ndarray] = []
    size = None
    cap = _open(path, max_pixels)
    try:
        index = 0
        last = int(keep[-1])
        while index <= last and cap.grab():
            if index in wanted:
                ok, bgr = cap.retrieve()
                if not ok:
                    break
                _check_pixels(bgr.shape[0], bgr.shape[1], max_pixels)  # the size may change mid-stream
                size = size or (int(bgr.shape[0]), int(bgr.shape[1]))
                rgb = cv2.cvtColor(bgr, cv2.COLOR_BGR2RGB)
                frames.append(frame_transform(rgb) if frame_transform else rgb)
            index += 1
    finally:
        cap.release()
    if len(frames) != keep.size:
        raise UndecodableVideo(f"decoding stopped after {len(frames)} of {keep.size} sampled frames")
    return DecodedVideo(
        frames=np.ascontiguousarray(np.stack(frames)),
        timestamps=stamps[keep],
        source_indices=keep.astype(np.int64),
        source_size=size,
        decoded_frames=int(stamps.size),
    )
