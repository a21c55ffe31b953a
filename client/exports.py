"""A reconstruction in the formats other tools read: GLB, PLY, a COLMAP text model, nerfstudio's
``transforms.json``, a Rerun recording (``.rrd``).

Pure functions of arrays (no network): ``Video.export`` feeds them from the API.  Inputs, in
fourrc's conventions (world = frame 0's camera, OpenCV axes, pixels of the processed frame):

- ``points`` (N, 3) float world points and ``colors`` (N, 3) uint8;
- ``extrinsics`` (S, 3, 4) world-to-camera, ``intrinsics`` (S, 3, 3), ``image_size`` (H, W).

GLB goes through trimesh (the optional extra ``fourrc[export]``), RRD through rerun-sdk (the extra
``fourrc[rerun]``); the others are text or binary formats written here.  :func:`plan_export` says
what an export asks of the API, so the SDK's ``Video.export`` and the server's
``GET /videos/{id}/export`` fetch the same answers and hand them to the same :func:`write_export`.
"""

from __future__ import annotations

import json
import os
from dataclasses import dataclass
from pathlib import Path

import numpy as np

FORMATS = ("glb", "ply", "colmap", "nerfstudio", "rrd")
FOLDER_FORMATS = ("colmap", "nerfstudio")  # a folder with the frames as images/, not one file
# What an export asks of GET/POST /query per (source, target) pair: the point map (either kind),
# its confidence and the colours.
EXPORT_FIELDS = "points,points_target,depth_conf,motion_conf,colors"
# An .rrd holds each frame at its own time: its points, depth and image (= its colours).
RRD_FIELDS = "points,depth,depth_conf,colors"
# The .rrd's tracks: a rows x cols grid of frame 0's pixels (pixel_grid), through every frame.
RRD_TRACK_GRID = (12, 16)
# OpenCV camera axes (x right, y down, z forward) -> OpenGL's (x right, y up, z backward).
OPENCV_TO_OPENGL = np.diag([1.0, -1.0, -1.0, 1.0])


def camera_to_world(extrinsics: np.ndarray) -> np.ndarray:
    """(S, 3, 4) world-to-camera -> (S, 4, 4) camera-to-world."""
    R, t = extrinsics[:, :3, :3], extrinsics[:, :3, 3]
    out = np.tile(np.eye(4), (len(extrinsics), 1, 1))
    out[:, :3, :3] = R.transpose(0, 2, 1)
    out[:, :3, 3] = -np.einsum("sji,sj->si", R, t)
    return out


def frustum_lines(
    extrinsics: np.ndarray, intrinsics: np.ndarray, image_size: tuple[int, int], depth: float
) -> np.ndarray:
    """(S·8, 2, 3) world segments of each camera's frustum: centre to the 4 image corners at
    ``depth`` along the optical axis, and the rectangle joining them."""
    H, W = image_size
    corners = np.array([[0, 0, 1], [W, 0, 1], [W, H, 1], [0, H, 1]], float)  # pixel corners, homogeneous
    c2w = camera_to_world(extrinsics)
    segs = []
    for k in range(len(extrinsics)):
        rays = corners @ np.linalg.inv(intrinsics[k]).T * depth  # (4, 3) camera coordinates
        world = rays @ c2w[k, :3, :3].T + c2w[k, :3, 3]
        centre = c2w[k, :3, 3]
        segs += [(centre, world[i]) for i in range(4)] + [(world[i], world[(i + 1) % 4]) for i in range(4)]
    return np.asarray(segs, float).reshape(-1, 2, 3)


def write_glb(
    path: str | os.PathLike,
    points: np.ndarray,
    colors: np.ndarray,
    extrinsics: np.ndarray,
    intrinsics: np.ndarray,
    image_size: tuple[int, int],
    frustum_depth: float | None = None,
) -> Path:
    """Coloured points (a glTF POINTS primitive) and the cameras' frustums (LINES) in one GLB.
    ``frustum_depth`` defaults to 5 % of the points' extent.  glTF is y-up: the scene is written
    in OpenGL axes (y and z of frame 0's camera flipped), as viewers expect."""
    trimesh = _trimesh()
    flip = OPENCV_TO_OPENGL[:3, :3]
    pts = np.asarray(points, float).reshape(-1, 3)
    rgb = np.asarray(colors, np.uint8).reshape(-1, 3)
    if frustum_depth is None:
        extent = np.ptp(pts, axis=0).max() if len(pts) else 1.0
        frustum_depth = 0.05 * float(extent or 1.0)
    rgba = np.concatenate([rgb, np.full((len(rgb), 1), 255, np.uint8)], axis=1)
    scene = trimesh.Scene()
    scene.add_geometry(trimesh.PointCloud(pts @ flip.T, colors=rgba), geom_name="points")
    segs = frustum_lines(np.asarray(extrinsics, float), np.asarray(intrinsics, float), image_size, frustum_depth)
    if len(segs):
        scene.add_geometry(trimesh.load_path(segs @ flip.T), geom_name="cameras")
    path = Path(path)
    path.write_bytes(scene.export(file_type="glb"))
    return path


def write_colmap(
    directory: str | os.PathLike,
    points: np.ndarray,
    colors: np.ndarray,
    extrinsics: np.ndarray,
    intrinsics: np.ndarray,
    image_size: tuple[int, int],
    image_names: list[str] | None = None,
) -> Path:
    """A COLMAP text model (``cameras.txt``, ``images.txt``, ``points3D.txt``): one PINHOLE camera
    per frame, each image's world-to-camera pose as (qw, qx, qy, qz, tx, ty, tz), the points with
    their colours and no 2D observations (fourrc's points are dense per-pixel maps, not tracks)."""
    directory = Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    H, W = image_size
    S = len(extrinsics)
    names = image_names or [f"frame_{k:05d}.png" for k in range(S)]
    cams = ["# camera_id model width height fx fy cx cy"]
    imgs = ["# image_id qw qx qy qz tx ty tz camera_id name", "# (a second line per image: its 2D points, none here)"]
    for k in range(S):
        K = intrinsics[k]
        cams.append(
            f"{k + 1} PINHOLE {W} {H} " + " ".join(repr(float(v)) for v in (K[0, 0], K[1, 1], K[0, 2], K[1, 2]))
        )
        q = _quaternion(np.asarray(extrinsics[k][:3, :3], float))
        t = np.asarray(extrinsics[k][:3, 3], float)
        imgs.append(f"{k + 1} " + " ".join(repr(float(v)) for v in (*q, *t)) + f" {k + 1} {names[k]}")
        imgs.append("")
    pts = np.asarray(points, float).reshape(-1, 3)
    rgb = np.asarray(colors, np.uint8).reshape(-1, 3)
    rows = np.concatenate([np.arange(1, len(pts) + 1)[:, None], pts, rgb, np.zeros((len(pts), 1))], axis=1)
    (directory / "cameras.txt").write_text("\n".join(cams) + "\n")
    (directory / "images.txt").write_text("\n".join(imgs) + "\n")
    with open(directory / "points3D.txt", "w") as f:
        f.write("# point_id x y z r g b error (no tracks)\n")
        np.savetxt(f, rows, fmt=["%d", "%.9g", "%.9g", "%.9g", "%d", "%d", "%d", "%.1f"])
    return directory


def write_nerfstudio(
    path: str | os.PathLike,
    extrinsics: np.ndarray,
    intrinsics: np.ndarray,
    image_size: tuple[int, int],
    image_paths: list[str],
) -> Path:
    """nerfstudio's ``transforms.json``: per frame its image path, camera-to-world in OpenGL axes
    (nerfstudio's convention) and pinhole intrinsics (``camera_model`` OPENCV, no distortion)."""
    H, W = image_size
    c2w = camera_to_world(np.asarray(extrinsics, float)) @ OPENCV_TO_OPENGL
    frames = []
    for k, name in enumerate(image_paths):
        K = intrinsics[k]
        frames.append(
            {
                "file_path": name,
                "transform_matrix": c2w[k].tolist(),
                "fl_x": float(K[0, 0]),
                "fl_y": float(K[1, 1]),
                "cx": float(K[0, 2]),
                "cy": float(K[1, 2]),
                "w": int(W),
                "h": int(H),
            }
        )
    doc = {"camera_model": "OPENCV", "w": int(W), "h": int(H), "frames": frames}
    path = Path(path)
    path.write_text(json.dumps(doc, indent=2) + "\n")
    return path


def _quaternion(R: np.ndarray) -> np.ndarray:
    """Rotation matrix (3, 3) -> unit quaternion (w, x, y, z) with w >= 0."""
    m = R
    t = np.trace(m)
    if t > 0:
        s = 2.0 * np.sqrt(t + 1.0)
        q = [0.25 * s, (m[2, 1] - m[1, 2]) / s, (m[0, 2] - m[2, 0]) / s, (m[1, 0] - m[0, 1]) / s]
    elif m[0, 0] > m[1, 1] and m[0, 0] > m[2, 2]:
        s = 2.0 * np.sqrt(1.0 + m[0, 0] - m[1, 1] - m[2, 2])
        q = [(m[2, 1] - m[1, 2]) / s, 0.25 * s, (m[0, 1] + m[1, 0]) / s, (m[0, 2] + m[2, 0]) / s]
    elif m[1, 1] > m[2, 2]:
        s = 2.0 * np.sqrt(1.0 + m[1, 1] - m[0, 0] - m[2, 2])
        q = [(m[0, 2] - m[2, 0]) / s, (m[0, 1] + m[1, 0]) / s, 0.25 * s, (m[1, 2] + m[2, 1]) / s]
    else:
        s = 2.0 * np.sqrt(1.0 + m[2, 2] - m[0, 0] - m[1, 1])
        q = [(m[1, 0] - m[0, 1]) / s, (m[0, 2] + m[2, 0]) / s, (m[1, 2] + m[2, 1]) / s, 0.25 * s]
    q = np.asarray(q) / np.linalg.norm(q)
    return q if q[0] >= 0 else -q


class InvalidExport(ValueError):
    """The export asked for cannot be made (an unknown format, a target with ``rrd``)."""


class ExportUnavailable(ImportError):
    """The format's optional library is not installed here."""


@dataclass(frozen=True)
class ExportPlan:
    """What an export of format ``fmt`` asks of the API: the (source, target) ``pairs`` with
    ``fields``, the frames' PNGs (``images``) and the tracks of pixels ``track_xy`` of frame 0."""

    fmt: str
    pairs: list[tuple[int, int]]
    fields: str
    images: bool
    track_xy: np.ndarray | None


def check_export(fmt: str, target: int | None) -> None:
    """Whether an export can be made here, before any query: :class:`InvalidExport` for an unknown
    format or a ``target`` with ``rrd`` (its frames are each at their own time), and
    :class:`ExportUnavailable` when the format's library is missing."""
    if fmt not in FORMATS:
        raise InvalidExport(f"format must be one of {', '.join(FORMATS)}, got {fmt!r}")
    if fmt == "rrd":
        if target is not None:
            raise InvalidExport("format rrd logs every frame at its own time on a timeline: it takes no target")
        _rerun()
    elif fmt == "glb":
        _trimesh()


def plan_export(fmt: str, frame_count: int, image_size: tuple[int, int], target: int | None) -> ExportPlan:
    """The plan of an export (:func:`check_export` first)."""
    check_export(fmt, target)
    if fmt == "rrd":
        from .types import pixel_grid

        grid = pixel_grid(image_size, *RRD_TRACK_GRID)
        return ExportPlan(fmt, export_pairs(frame_count, None), RRD_FIELDS, False, grid)
    return ExportPlan(fmt, export_pairs(frame_count, target), EXPORT_FIELDS, fmt in FOLDER_FORMATS, None)


def _trimesh():
    try:
        import trimesh
    except ImportError as exc:
        raise ExportUnavailable('GLB export needs trimesh: pip install "fourrc[export]"') from exc
    return trimesh


def _rerun():
    try:
        import rerun
    except ImportError as exc:
        raise ExportUnavailable('RRD export needs rerun-sdk: pip install "fourrc[rerun]"') from exc
    return rerun


def export_pairs(frame_count: int, target: int | None) -> list[tuple[int, int]]:
    """The (source, target) pairs a whole-video export asks for: every frame at ``target``'s time
    (each at its own time when None)."""
    return [(i, i if target is None else target) for i in range(frame_count)]


def frame_points(result, stride: int = 1, min_confidence: float | None = None):
    """One result's point map as (points (N, 3), colours (N, 3) uint8, confidence (N,)): every
    ``stride``-th pixel, finite, at ``min_confidence`` or above."""
    pm = result.point_map()
    p, c, col = pm.points[::stride, ::stride], pm.confidence, pm.colors[::stride, ::stride]
    keep = np.isfinite(p).all(axis=-1)
    if c is not None:
        c = c[::stride, ::stride]
        keep &= np.isfinite(c) & (c >= min_confidence if min_confidence is not None else True)
    conf = c[keep] if c is not None else np.ones(int(keep.sum()), np.float32)
    return p[keep], col[keep], conf


def write_rrd(
    path: str | os.PathLike,
    results: list,
    cameras,
    tracks=None,
    stride: int = 1,
    min_confidence: float | None = None,
) -> Path:
    """A Rerun recording (application ``fourrc``, recording id the video id) on two timelines,
    ``time`` (seconds) and ``frame`` (index).  At each frame's time:

    - ``world/camera``: the camera-to-world pose (``Transform3D``) and its pinhole (K, resolution,
      OpenCV axes RDF), with the frame as ``world/camera/image`` and its depth as
      ``world/camera/depth`` (planar z, ``meter=1``, the model's relative scale);
    - ``world/points``: that frame's points at its own time, coloured;
    - ``world/tracks``: the tracks so far, one growing line strip per tracked pixel.

    Static: ``world`` in RDF axes (world = frame 0's camera) and ``world/camera_path``, the line
    through the camera centres.  ``results``: each frame's answer at its own time (points, depth,
    colours), in frame order; ``tracks``: a :class:`Tracks` of frame 0's pixels, or None.

    The recording is built as chunks and written by ``ChunkStore.write_rrd``: a
    ``RecordingStream`` lives as long as the process, with its threads (rerun-io/rerun#2116), which
    a server writing one per export would pile up."""
    rr = _rerun()
    from rerun.chunk import Chunk, ChunkStore

    def row(entity: str, archetypes: list, k: int | None = None):
        """One row of ``entity`` holding ``archetypes``: at frame k's time, or static (None)."""
        columns = [b.partition([len(b.as_arrow_array())]) for a in archetypes for b in a.as_component_batches()]
        index = (
            []
            if k is None
            else [rr.TimeColumn("frame", sequence=[k]), rr.TimeColumn("time", duration=[float(times[k])])]
        )
        return Chunk.from_columns(entity, index, columns)

    c2w = camera_to_world(np.asarray(cameras.extrinsics, float))
    H, W = cameras.image_size
    times = np.asarray(cameras.timestamps, float)
    chunks = [
        row("/world", [rr.ViewCoordinates.RDF]),
        row("/world/camera_path", [rr.LineStrips3D([c2w[:, :3, 3].astype(np.float32)])]),
    ]
    if tracks is not None:
        order = np.argsort(tracks.target_times, kind="stable")
        frame_row = {int(t): r for r, t in enumerate(np.asarray(tracks.targets)[order])}
        paths = np.asarray(tracks.tracks, np.float32)[order]  # (T, K, 3) in time order
    for k, result in enumerate(results):
        pose = rr.Transform3D(
            translation=c2w[k, :3, 3], mat3x3=c2w[k, :3, :3], relation=rr.TransformRelation.ParentFromChild
        )
        pinhole = rr.Pinhole(
            image_from_camera=np.asarray(cameras.intrinsics[k], float),
            resolution=[W, H],
            camera_xyz=rr.ViewCoordinates.RDF,
        )
        pts, rgb, _ = frame_points(result, stride, min_confidence)
        chunks += [
            row("/world/camera", [pose, pinhole], k),
            row("/world/camera/image", [rr.Image(np.ascontiguousarray(result.colors, np.uint8))], k),
            row("/world/camera/depth", [rr.DepthImage(np.asarray(result.depth, np.float32), meter=1.0)], k),
            row("/world/points", [rr.Points3D(pts.astype(np.float32), colors=rgb)], k),
        ]
        if tracks is not None and k in frame_row:
            sofar = paths[: frame_row[k] + 1].transpose(1, 0, 2)  # (K, t, 3)
            strips = [s[np.isfinite(s).all(axis=-1)] for s in sofar]
            chunks.append(row("/world/tracks", [rr.LineStrips3D(strips, colors=tracks.colors)], k))
    path = Path(path)
    ChunkStore.from_chunks(chunks).write_rrd(path, application_id="fourrc", recording_id=cameras.video_id or "fourrc")
    return path


def write_export(
    fmt: str,
    path: str | os.PathLike,
    results: list,
    cameras,
    images: list[bytes],
    stride: int = 1,
    min_confidence: float | None = None,
    tracks=None,
) -> Path:
    """Write ``results`` (QueryResult per source frame, with colours), ``cameras`` (Cameras),
    ``images`` (each frame's PNG: the folder formats) and ``tracks`` (Tracks: ``rrd``) in format
    ``fmt``, as :func:`plan_export` asked for them; see :meth:`fourrc.client.Video.export`."""
    from .types import PointMap

    if fmt not in FORMATS:
        raise InvalidExport(f"format must be one of {', '.join(FORMATS)}, got {fmt!r}")
    if fmt == "rrd":
        return write_rrd(path, results, cameras, tracks, stride, min_confidence)
    pts, rgb, conf = zip(*(frame_points(r, stride, min_confidence) for r in results))
    points, colors = np.concatenate(pts), np.concatenate(rgb)
    size = tuple(cameras.image_size)
    path = Path(path)
    if fmt == "ply":
        return PointMap(
            video_id=cameras.video_id,
            source=-1,
            target=results[0].target,
            target_time=results[0].target_time,
            points=points,
            confidence=np.concatenate(conf),
            colors=colors,
        ).to_ply(path)
    if fmt == "glb":
        return write_glb(path, points, colors, cameras.extrinsics, cameras.intrinsics, size)
    names = [f"images/frame_{k:05d}.png" for k in range(len(images))]
    path.mkdir(parents=True, exist_ok=True)
    (path / "images").mkdir(exist_ok=True)
    for name, png in zip(names, images):
        (path / name).write_bytes(png)
    if fmt == "colmap":
        return write_colmap(
            path, points, colors, cameras.extrinsics, cameras.intrinsics, size, [n.split("/", 1)[1] for n in names]
        )
    write_nerfstudio(path / "transforms.json", cameras.extrinsics, cameras.intrinsics, size, names)
    return path
