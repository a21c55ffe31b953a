"""Typed results: dataclasses holding numpy arrays (decoded from msgpack, zero-copy, read-only;
``.copy()`` an array to modify it).

Conventions (the server's): OpenCV camera axes (x right, y down, z forward), extrinsics
world-to-camera 3x4 with world = frame 0's camera (the paper's), intrinsics and pixel coordinates
(x, y) = (column, row) in the *processed* frame (``Video.image_size``), depth planar and of
relative scale, time in seconds from the start of the video.
"""

from __future__ import annotations

import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from ._ply import colors_uint8, write_ply

__all__ = [
    "ModelInfo",
    "VideoStatus",
    "Readiness",
    "QueryResult",
    "Geometry",
    "Motion",
    "PointMap",
    "Tracks",
    "Cameras",
    "pixel_grid",
    "GEOMETRY_FIELDS",
    "MOTION_FIELDS",
    "ALL_FIELDS",
]

GEOMETRY_FIELDS = ("depth", "depth_conf", "rays", "ray_conf", "extrinsics", "intrinsics", "points")
MOTION_FIELDS = ("motion", "motion_conf", "points_target")
IMAGE_FIELDS = ("colors",)  # the source frame's RGB as the encoder saw it (uint8)
ALL_FIELDS = GEOMETRY_FIELDS + MOTION_FIELDS + IMAGE_FIELDS


def _array(value: Any, dtype: Any = np.float32) -> np.ndarray | None:
    """An array from msgpack (already an ndarray) or JSON nested lists (None = non-finite)."""
    if value is None or isinstance(value, np.ndarray):
        return value
    return np.array(value, dtype=np.float64).astype(dtype)


def _tuple(value: Any) -> tuple[int, ...] | None:
    return None if value is None else tuple(int(v) for v in value)


@dataclass
class ModelInfo:
    """The model a server answers with (``GET /model``); ``trained`` is False for the untrained
    stand-in, whose answers have the right shapes but no meaning.  ``format``: the checkpoint
    layout ("4rc" for the released weights); ``preprocessing``: how its videos' frames are
    processed (``name``, ``resize``, ``normalization``, ``resolution``, ``max_frames``);
    ``scales``: the output scales a query may ask for (``scale=``)."""

    hash: str
    preset: str
    trained: bool
    motion: bool
    format: str | None = None
    preprocessing: dict | None = None
    scales: tuple[float, ...] = (1.0,)

    @classmethod
    def from_dict(cls, d: dict | None) -> ModelInfo | None:
        if d is None:
            return None
        return cls(
            hash=d["hash"],
            preset=d["preset"],
            trained=bool(d["trained"]),
            motion=bool(d["motion"]),
            format=d.get("format"),
            preprocessing=d.get("preprocessing"),
            scales=tuple(float(x) for x in d.get("scales") or (1.0,)),
        )


@dataclass
class VideoStatus:
    """The status document of a video (``GET /videos/{id}``).

    ``status`` is ``queued``, ``encoding``, ``ready``, ``failed`` or ``expired`` (was ready; its
    cached latents are gone, upload it again; only listings show it); ``stage`` is finer
    (``decoding``, ``encoding``, ``storing``, ...); ``progress`` is in [0, 1].  ``image_size`` is
    the processed frame size (H, W): the pixel coordinates of every output.
    """

    id: str
    status: str
    stage: str
    progress: float
    error: str | None
    attempts: int
    frame_count: int | None
    timestamps: list[float] | None
    image_size: tuple[int, int] | None
    patch_grid: tuple[int, int] | None
    source_size: tuple[int, int] | None
    sampling: dict
    resolution: int
    model: ModelInfo | None
    upload_bytes: int
    created_at: float
    updated_at: float
    expires_at: float | None
    encode_seconds: float | None
    error_code: str | None = None  # machine-readable reason of a failed encode
    raw: dict = field(default_factory=dict, repr=False, compare=False)

    @staticmethod
    def _fields_from(d: dict) -> dict:
        return dict(
            id=d["id"],
            status=d["status"],
            stage=d.get("stage", d["status"]),
            progress=float(d.get("progress", 0.0)),
            error=d.get("error"),
            attempts=int(d.get("attempts", 0)),
            frame_count=d.get("frame_count"),
            timestamps=d.get("timestamps"),
            image_size=_tuple(d.get("image_size")),
            patch_grid=_tuple(d.get("patch_grid")),
            source_size=_tuple(d.get("source_size")),
            sampling=d.get("sampling") or {},
            resolution=int(d.get("resolution") or 0),
            model=ModelInfo.from_dict(d.get("model")),
            upload_bytes=int(d.get("upload_bytes", 0)),
            created_at=float(d.get("created_at", 0.0)),
            updated_at=float(d.get("updated_at", 0.0)),
            expires_at=d.get("expires_at"),
            encode_seconds=d.get("encode_seconds"),
            error_code=d.get("error_code"),
            raw=d,
        )

    @classmethod
    def from_dict(cls, d: dict) -> VideoStatus:
        return cls(**cls._fields_from(d))

    def _update(self, d: dict) -> None:
        for k, v in self._fields_from(d).items():
            setattr(self, k, v)

    @property
    def is_ready(self) -> bool:
        return self.status == "ready"

    @property
    def is_failed(self) -> bool:
        return self.status == "failed"

    @property
    def is_expired(self) -> bool:
        return self.status == "expired"

    @property
    def is_terminal(self) -> bool:
        """True once the encode is over (ready, failed or expired)."""
        return self.status in ("ready", "failed", "expired")


@dataclass
class Limits:
    """The server's limits (``GET /limits``): check them before sending large uploads or batches.
    ``values`` holds every limit the server reports, by name."""

    values: dict

    def __getattr__(self, name: str) -> Any:
        try:
            return self.values[name]
        except KeyError:
            raise AttributeError(name) from None

    @classmethod
    def from_dict(cls, d: dict) -> Limits:
        return cls(values=dict(d))


@dataclass
class Readiness:
    """``GET /readyz``: ``ready`` and, per component, ``"ok"`` or the reason it is not ready."""

    ready: bool
    checks: dict[str, str]
    model: ModelInfo | None
    mode: str

    @classmethod
    def from_dict(cls, d: dict) -> Readiness:
        return cls(
            ready=bool(d["ready"]),
            checks=dict(d.get("checks") or {}),
            model=ModelInfo.from_dict(d.get("model")),
            mode=d.get("mode", ""),
        )


@dataclass
class PointMap:
    """A dense world point map P_i(τ) of source frame ``source`` at the time of ``target``:
    ``points`` (H, W, 3) float32, ``confidence`` (H, W) and ``colors`` (H, W, 3) uint8, the source
    frame's pixels (None when not asked for)."""

    video_id: str
    source: int
    target: int
    target_time: float
    points: np.ndarray
    confidence: np.ndarray | None = None
    colors: np.ndarray | None = None

    @property
    def valid(self) -> np.ndarray:
        """(H, W) bool: the points with finite coordinates."""
        return np.isfinite(self.points).all(axis=-1)

    def to_ply(
        self, path: str | os.PathLike, colors: np.ndarray | None = None, min_confidence: float | None = None
    ) -> Path:
        """Write the point cloud as a binary little-endian PLY: ``x y z`` float32, ``confidence``
        float32 when known, ``red green blue`` uchar from ``colors`` ((H, W, 3) uint8, or floats
        in [0, 1]; default: the point map's own ``colors``, the source frame's pixels).  Non-finite points (and, with ``min_confidence``, points below it) are
        skipped.  Returns the path.

        Example::

            pm = video.points(0)
            pm.to_ply("frame0.ply", min_confidence=1.5)
        """
        pts = np.asarray(self.points, np.float32).reshape(-1, 3)
        keep = np.isfinite(pts).all(axis=1)
        conf = None if self.confidence is None else np.asarray(self.confidence, np.float32).reshape(-1)
        if conf is not None:
            if conf.shape[0] != pts.shape[0]:
                raise ValueError(f"confidence {self.confidence.shape} does not match points {self.points.shape}")
            keep &= np.isfinite(conf)
            if min_confidence is not None:
                keep &= conf >= min_confidence
        descr = [("x", "<f4"), ("y", "<f4"), ("z", "<f4")]
        if conf is not None:
            descr.append(("confidence", "<f4"))
        rgb = None
        colors = self.colors if colors is None else colors
        if colors is not None:
            rgb = colors_uint8(colors).reshape(-1, 3)
            if rgb.shape[0] != pts.shape[0]:
                raise ValueError(f"colors {np.shape(colors)} do not match points {self.points.shape}")
            descr += [("red", "u1"), ("green", "u1"), ("blue", "u1")]
        vertex = np.empty(int(keep.sum()), dtype=descr)
        vertex["x"], vertex["y"], vertex["z"] = pts[keep].T
        if conf is not None:
            vertex["confidence"] = conf[keep]
        if rgb is not None:
            vertex["red"], vertex["green"], vertex["blue"] = rgb[keep].T
        return write_ply(
            path,
            vertex,
            comments=(
                f"fourrc point map video {self.video_id} source {self.source} "
                f"target {self.target} time {self.target_time:.6f}",
            ),
        )


@dataclass
class QueryResult:
    """One answered (source, target) pair of ``/query``.

    ``target`` is the frame used (a ``target_time`` is snapped to the nearest frame; the time asked
    for is ``requested_time``).  Each output field is an array, or None when not selected:
    geometry of the source frame (``depth`` (H, W), ``depth_conf`` (H, W), ``rays`` (8h, 8w, 6),
    ``ray_conf`` (8h, 8w), ``extrinsics`` (3, 4), ``intrinsics`` (3, 3), ``points`` (H, W, 3)) and
    motion to the target time (``motion`` (H, W, 3) = ΔP, ``motion_conf`` (H, W),
    ``points_target`` (H, W, 3) = points + motion), all in world coordinates; ``colors``
    (H, W, 3) uint8, the source frame's pixels (the colour of each point).  At ``scale`` 1/k
    every map, rays included, is (H // k, W // k) and ``intrinsics`` are in its pixels.
    """

    video_id: str
    source: int
    target: int
    target_time: float
    requested_time: float | None = None
    depth: np.ndarray | None = None
    depth_conf: np.ndarray | None = None
    rays: np.ndarray | None = None
    ray_conf: np.ndarray | None = None
    extrinsics: np.ndarray | None = None
    intrinsics: np.ndarray | None = None
    points: np.ndarray | None = None
    motion: np.ndarray | None = None
    motion_conf: np.ndarray | None = None
    points_target: np.ndarray | None = None
    colors: np.ndarray | None = None

    @classmethod
    def from_dict(cls, d: dict, video_id: str | None = None) -> QueryResult:
        fields = d.get("fields") or {}
        arrays = {
            name: _array(fields.get(name), np.uint8 if name in IMAGE_FIELDS else np.float32) for name in ALL_FIELDS
        }
        return cls(
            video_id=d.get("video_id") or video_id or "",
            source=int(d["source"]),
            target=int(d["target"]),
            target_time=float(d["target_time"]),
            requested_time=d.get("requested_time"),
            **arrays,
        )

    @property
    def fields(self) -> dict[str, np.ndarray]:
        """The output arrays present, by name."""
        return {n: getattr(self, n) for n in ALL_FIELDS if getattr(self, n) is not None}

    @property
    def moving(self) -> bool:
        """True when the target differs from the source (the motion head ran)."""
        return self.source != self.target

    def point_map(self) -> PointMap:
        """P_i(τ): ``points_target`` when present (else ``points`` for target == source), with
        ``motion_conf`` (or ``depth_conf``) as confidence."""
        if self.points_target is not None:
            pts, conf = self.points_target, self.motion_conf
        elif self.points is not None and not self.moving:
            pts, conf = self.points, self.depth_conf
        elif self.points is not None and self.motion is not None:
            pts, conf = self.points + self.motion, self.motion_conf
        else:
            raise ValueError("this result has no point map: query with fields 'points' (or 'points_target')")
        if conf is None and not self.moving:
            conf = self.depth_conf
        return PointMap(
            video_id=self.video_id,
            source=self.source,
            target=self.target,
            target_time=self.target_time,
            points=pts,
            confidence=conf,
            colors=self.colors,
        )


@dataclass
class Geometry(QueryResult):
    """Geometry of one frame (``Video.geometry``): depth, confidences, camera, point map."""

    @property
    def frame(self) -> int:
        return self.source

    def to_ply(
        self, path: str | os.PathLike, colors: np.ndarray | None = None, min_confidence: float | None = None
    ) -> Path:
        """The frame's point cloud as PLY (see :meth:`PointMap.to_ply`)."""
        return self.point_map().to_ply(path, colors=colors, min_confidence=min_confidence)


@dataclass
class Motion(QueryResult):
    """Motion of source frame pixels to the target time (``Video.motion``): ``motion`` ΔP,
    ``motion_conf`` and ``points_target`` = P_i(τ)."""


@dataclass
class Tracks:
    """3D trajectories (world) of K pixels of frame ``source`` at T target frames.

    ``points`` (K, 2) the tracked pixels (processed-frame coordinates), ``tracks`` (T, K, 3),
    ``confidence`` (T, K), ``targets`` (T,) frame indices, ``target_times`` (T,) seconds,
    ``colors`` (K, 3) uint8 of the source-frame pixel nearest each point.
    """

    video_id: str
    source: int
    targets: np.ndarray
    target_times: np.ndarray
    points: np.ndarray
    tracks: np.ndarray
    confidence: np.ndarray
    colors: np.ndarray | None = None

    @classmethod
    def from_dict(cls, d: dict, video_id: str | None = None) -> Tracks:
        return cls(
            video_id=d.get("video_id") or video_id or "",
            source=int(d["source"]),
            targets=np.asarray(d["targets"], np.int64),
            target_times=np.asarray(d["target_times"], np.float64),
            points=_array(d["points"]),
            tracks=_array(d["tracks"]),
            confidence=_array(d["confidence"]),
            colors=_array(d.get("colors"), np.uint8),
        )

    def to_ply(self, path: str | os.PathLike) -> Path:
        """Write the trajectories as a binary little-endian PLY: one vertex per (t, k) sample with
        ``x y z confidence`` float32, ``t`` (the target frame index) and ``k`` (the point index)
        int32, and ``red green blue`` uchar (the point's colour) when known; plus one ``edge`` (``vertex1 vertex2`` int32) between consecutive samples (in
        time) of each track.  Non-finite samples are skipped, and so are their edges.

        Example::

            tr = video.tracks(0, [(10, 20), (30, 40)])
            tr.to_ply("tracks.ply")
        """
        tracks = np.asarray(self.tracks, np.float32)
        T, K = tracks.shape[:2]
        order = np.argsort(self.target_times, kind="stable")  # edges follow time
        tracks = tracks[order]
        conf = np.asarray(self.confidence, np.float32)[order]
        frames = np.asarray(self.targets, np.int64)[order]
        ok = np.isfinite(tracks).all(axis=-1) & np.isfinite(conf)  # (T, K)
        flat_ok = ok.reshape(-1)
        new_index = np.cumsum(flat_ok) - 1  # index among the kept vertices
        descr = [("x", "<f4"), ("y", "<f4"), ("z", "<f4"), ("confidence", "<f4"), ("t", "<i4"), ("k", "<i4")]
        if self.colors is not None:
            descr += [("red", "u1"), ("green", "u1"), ("blue", "u1")]
        vertex = np.empty(int(flat_ok.sum()), dtype=descr)
        if self.colors is not None:  # each sample takes its point's colour
            rgb = np.tile(colors_uint8(self.colors).reshape(K, 3), (T, 1))[flat_ok]
            vertex["red"], vertex["green"], vertex["blue"] = rgb.T
        xyz = tracks.reshape(-1, 3)[flat_ok]
        vertex["x"], vertex["y"], vertex["z"] = xyz.T
        vertex["confidence"] = conf.reshape(-1)[flat_ok]
        vertex["t"] = np.repeat(frames, K)[flat_ok]
        vertex["k"] = np.tile(np.arange(K), T)[flat_ok]
        ids = np.arange(T * K).reshape(T, K)
        both = ok[:-1] & ok[1:]  # (T-1, K): consecutive samples both kept
        edge = np.empty(int(both.sum()), dtype=[("vertex1", "<i4"), ("vertex2", "<i4")])
        edge["vertex1"] = new_index[ids[:-1][both]]
        edge["vertex2"] = new_index[ids[1:][both]]
        return write_ply(path, vertex, edge, comments=(f"fourrc tracks video {self.video_id} source {self.source}",))


@dataclass
class Cameras:
    """Every frame's camera: ``extrinsics`` (S, 3, 4) world-to-camera, ``intrinsics`` (S, 3, 3),
    ``timestamps`` (S,); world = frame 0's camera (``extrinsics[0]`` is [I | 0]; ``reference_view``
    is the encoder's internal reference, for information)."""

    video_id: str
    extrinsics: np.ndarray
    intrinsics: np.ndarray
    timestamps: np.ndarray
    reference_view: int
    image_size: tuple[int, int]

    @classmethod
    def from_dict(cls, d: dict, video_id: str | None = None) -> Cameras:
        return cls(
            video_id=d.get("video_id") or video_id or "",
            extrinsics=_array(d["extrinsics"]),
            intrinsics=_array(d["intrinsics"]),
            timestamps=_array(d["timestamps"], np.float64),
            reference_view=int(d["reference_view"]),
            image_size=_tuple(d["image_size"]),
        )

    def camera_to_world(self) -> np.ndarray:
        """(S, 4, 4) camera-to-world poses (inverse of the extrinsics)."""
        S = self.extrinsics.shape[0]
        R = self.extrinsics[:, :, :3].astype(np.float64)
        t = self.extrinsics[:, :, 3].astype(np.float64)
        out = np.tile(np.eye(4), (S, 1, 1))
        out[:, :3, :3] = R.transpose(0, 2, 1)
        out[:, :3, 3] = -np.einsum("sji,sj->si", R, t)
        return out

    @property
    def centers(self) -> np.ndarray:
        """(S, 3) camera centres in world coordinates."""
        return self.camera_to_world()[:, :3, 3]


def pixel_grid(image_size: tuple[int, int] | list[int], rows: int, cols: int | None = None) -> np.ndarray:
    """(rows * cols, 2) float32 pixel coordinates (x, y) of a regular grid over an (H, W) frame,
    cell centres, row-major; e.g. ``video.tracks(0, pixel_grid(video.image_size, 8))``."""
    H, W = int(image_size[0]), int(image_size[1])
    cols = rows if cols is None else cols
    if rows < 1 or cols < 1:
        raise ValueError("rows and cols must be >= 1")
    ys = (np.arange(rows) + 0.5) * (H / rows) - 0.5
    xs = (np.arange(cols) + 0.5) * (W / cols) - 0.5
    gx, gy = np.meshgrid(np.clip(xs, 0, W - 1), np.clip(ys, 0, H - 1))
    return np.stack([gx.ravel(), gy.ravel()], axis=1).astype(np.float32)
