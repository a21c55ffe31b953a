"""A reconstruction in the formats other tools read: GLB, PLY, a COLMAP text model, nerfstudio's
``transforms.json``.

Pure functions of arrays (no network): ``Video.export`` feeds them from the API.  Inputs, in
fourrc's conventions (world = frame 0's camera, OpenCV axes, pixels of the processed frame):

- ``points`` (N, 3) float world points and ``colors`` (N, 3) uint8;
- ``extrinsics`` (S, 3, 4) world-to-camera, ``intrinsics`` (S, 3, 3), ``image_size`` (H, W).

GLB goes through trimesh (the optional extra ``fourrc[export]``); the others are text or binary
formats written here.
"""

from __future__ import annotations

import json
import os
from pathlib import Path

import numpy as np

FORMATS = ("glb", "ply", "colmap", "nerfstudio")
FOLDER_FORMATS = ("colmap", "nerfstudio")  # a folder with the frames as images/, not one file
# What an export asks of GET/POST /query per (source, target) pair: the point map (either kind),
# its confidence and the colours.
EXPORT_FIELDS = "points,points_target,depth_conf,motion_conf,colors"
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
    try:
        import trimesh
    except ImportError as exc:  # pragma: no cover - the export extra
        raise ImportError('GLB export needs trimesh: pip install "fourrc[export]"') from exc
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


def export_pairs(frame_count: int, target: int | None) -> list[tuple[int, int]]:
    """The (source, target) pairs a whole-video export asks for: every frame at ``target``'s time
    (each at its own time when None)."""
    return [(i, i if target is None else target) for i in range(frame_count)]


def write_export(
    fmt: str,
    path: str | os.PathLike,
    results: list,
    cameras,
    images: list[bytes],
    stride: int = 1,
    min_confidence: float | None = None,
) -> Path:
    """Write ``results`` (QueryResult per source frame, with colours), ``cameras`` (Cameras) and
    ``images`` (each frame's PNG) in format ``fmt``; see :meth:`fourrc.client.Video.export`."""
    from .types import PointMap

    if fmt not in FORMATS:
        raise ValueError(f"format must be one of {', '.join(FORMATS)}, got {fmt!r}")
    pts, conf, rgb = [], [], []
    for r in results:
        pm = r.point_map()
        p, c, col = pm.points[::stride, ::stride], pm.confidence, pm.colors[::stride, ::stride]
        keep = np.isfinite(p).all(axis=-1)
        if c is not None:
            c = c[::stride, ::stride]
            keep &= np.isfinite(c) & (c >= min_confidence if min_confidence is not None else True)
        pts.append(p[keep])
        rgb.append(col[keep])
        conf.append(c[keep] if c is not None else np.ones(int(keep.sum()), np.float32))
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
