"""The :class:`Scene`: rendered frames plus exact, compact ground truth, and the queries on it.

Storage (``T`` frames, ``O`` primitives including ground and background, ``H x W`` pixels):

- ``rgb`` (T, H, W, 3) uint8, ``depth`` (T, H, W) float32 planar z-depth (camera z);
- ``object_id`` (T, H, W) int16: the primitive seen at each pixel (0 ground, 1 background,
  2.. movable objects, -1 nothing);
- ``local`` (T, H, W, 3) float32: the hit point in that primitive's LOCAL frame;
- ``poses`` (O, T, 4, 4) float64 object-to-world per time (identity for ground and background);
- ``intrinsics`` (T, 3, 3), ``extrinsics`` (T, 3, 4) world-to-camera, float64; ``times`` (T,) s.

Because appearance and geometry are rigidly attached to each primitive, the position at any time
of the surface point seen at any pixel is ``poses[id, tgt] @ local`` exactly: this replaces the
Kubric-MOVi style dense (T x T x H x W x 3) motion volume with O(T H W) numbers, and every dense or
sparse motion target is computed from it on demand.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field, replace
from pathlib import Path

import numpy as np

from fourrc.synth import geometry
from fourrc.synth.raycast import Primitive, cast, render_frame

VIDEO_NAME = "rgb.mp4"
ARRAYS_NAME = "scene.npz"
META_NAME = "meta.json"
# What OpenCV's mp4v writer accepts (measured: 0.001 fps and sides of 8192 fail to open).
MP4_FPS = (0.01, 65535.0)
MP4_MAX_SIDE = 8190
_ARRAY_FIELDS = ("rgb", "depth", "object_id", "local", "poses", "intrinsics", "extrinsics", "times")


def _apply_poses(poses: np.ndarray, pts: np.ndarray) -> np.ndarray:
    """poses (K, 4, 4), points (n, 3) -> (K, n, 3): every pose applied to every point, one GEMM."""
    k = len(poses)
    rot = poses[:, :3, :3].transpose(2, 0, 1).reshape(3, 3 * k)  # [R_0^T | R_1^T | ...]
    return (pts @ rot).reshape(len(pts), k, 3).transpose(1, 0, 2) + poses[:, None, :3, 3]


@dataclass(eq=False)  # arrays: compare fields explicitly
class Scene:
    rgb: np.ndarray
    depth: np.ndarray
    object_id: np.ndarray
    local: np.ndarray
    poses: np.ndarray
    intrinsics: np.ndarray
    extrinsics: np.ndarray
    times: np.ndarray
    primitives: list[Primitive]
    meta: dict = field(default_factory=dict)
    _slack: dict = field(default_factory=dict, repr=False, compare=False)

    # ------------------------------------------------------------------ shapes
    @property
    def num_frames(self) -> int:
        return self.rgb.shape[0]

    @property
    def height(self) -> int:
        return self.rgb.shape[1]

    @property
    def width(self) -> int:
        return self.rgb.shape[2]

    @property
    def num_objects(self) -> int:
        """O: primitives including ground (id 0) and background (id 1)."""
        return self.poses.shape[0]

    @property
    def fps(self) -> float:
        return float(self.meta.get("fps", 0.0))

    def cam_to_world(self) -> np.ndarray:
        """Camera-to-world poses (T, 4, 4)."""
        return geometry.invert_rigid(self.extrinsics)

    def camera_centres(self) -> np.ndarray:
        """Camera centres in the world (T, 3)."""
        return self.cam_to_world()[:, :3, 3]

    def _frame(self, t) -> int:
        """A frame index checked against 0..T-1 (numpy would wrap a negative one round to the end)."""
        if isinstance(t, (bool, np.bool_)) or not isinstance(t, (int, np.integer)):
            raise TypeError(f"a frame index must be an integer, not {type(t).__name__}")
        if not 0 <= t < self.num_frames:
            raise IndexError(f"frame {t} out of range: the scene has frames 0..{self.num_frames - 1}")
        return int(t)

    def _frames(self, targets) -> np.ndarray:
        """Frame indices (K,) int64 checked against 0..T-1; ``targets`` a scalar or a sequence."""
        arr = np.atleast_1d(np.asarray(targets))
        if arr.size and not np.issubdtype(arr.dtype, np.integer):
            raise TypeError(f"frame indices must be integers, not {arr.dtype}")
        arr = arr.astype(np.int64).reshape(-1)
        if arr.size and (arr.min() < 0 or arr.max() >= self.num_frames):
            raise IndexError(
                f"frames {arr[(arr < 0) | (arr >= self.num_frames)].tolist()} out of range: "
                f"the scene has frames 0..{self.num_frames - 1}"
            )
        return arr

    # ------------------------------------------------------------------ positions
    def positions_multi(self, src: int, targets, dtype=np.float32) -> np.ndarray:
        """World positions at each time ``targets`` (K,) of the surface points seen at every pixel
        of frame ``src``.  Returns (K, H, W, 3); NaN where frame src sees nothing."""
        src, targets = self._frame(src), self._frames(targets)
        ids = self.object_id[src].reshape(-1)
        pts = self.local[src].reshape(-1, 3).astype(np.float64)
        out = np.full((len(targets), ids.size, 3), np.nan)
        for o in np.unique(ids):
            if o < 0:
                continue
            m = ids == o
            out[:, m] = _apply_poses(self.poses[o][targets], pts[m])
        return out.reshape(len(targets), self.height, self.width, 3).astype(dtype, copy=False)

    def positions(self, src: int, tgt: int, dtype=np.float32) -> np.ndarray:
        """World position (H, W, 3) at time ``tgt`` of the surface point seen at each pixel of frame
        ``src`` (the ground truth of P_src^{t_src -> t_tgt}).  positions(t, t) is frame t's point
        map."""
        return self.positions_multi(src, [tgt], dtype=dtype)[0]

    def motion(self, src: int, tgt: int, dtype=np.float32) -> np.ndarray:
        """Displacement (H, W, 3) = positions(src, tgt) - positions(src, src) in world coordinates
        (the motion head's Delta P target)."""
        p = self.positions_multi(src, [src, tgt], dtype=np.float64)
        return (p[1] - p[0]).astype(dtype, copy=False)

    # ------------------------------------------------------------------ visibility
    def _frame_slack(self, t: int) -> tuple[np.ndarray, np.ndarray]:
        """Per-pixel tolerances of frame t: the largest change of depth (H, W) and of surface
        position (H, W) towards a 4-neighbour that sees the same primitive (0 if none)."""
        if t not in self._slack:
            d = self.depth[t].astype(np.float64)
            ids = self.object_id[t]
            p = self.local[t].astype(np.float64)
            dslack = np.zeros_like(d)
            pslack = np.zeros_like(d)
            for axis in (0, 1):
                for shift in (1, -1):
                    d2 = np.roll(d, shift, axis)
                    i2 = np.roll(ids, shift, axis)
                    p2 = np.roll(p, shift, axis)
                    same = i2 == ids
                    edge = [slice(None)] * 2
                    edge[axis] = 0 if shift == 1 else -1
                    same[tuple(edge)] = False  # no wrap-around
                    dslack = np.maximum(dslack, np.where(same, np.abs(d2 - d), 0.0))
                    pslack = np.maximum(pslack, np.where(same, np.linalg.norm(p2 - p, axis=-1), 0.0))
            self._slack[t] = (dslack, pslack)
        return self._slack[t]

    def _project(self, points: np.ndarray, tgt: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """World points (N, 3) -> camera z (N,), nearest pixel (N, 2) int (u, v), inside (N,)."""
        cam = geometry.transform_points(self.extrinsics[tgt], points)
        z = cam[:, 2]
        uv = geometry.project(cam, self.intrinsics[tgt])
        with np.errstate(invalid="ignore"):
            pix = np.floor(uv + 0.5)
            inside = (
                np.isfinite(pix).all(axis=1)
                & (z > 0)
                & (pix[:, 0] >= 0)
                & (pix[:, 0] < self.width)
                & (pix[:, 1] >= 0)
                & (pix[:, 1] < self.height)
            )
        pix = np.where(inside[:, None], pix, 0).astype(np.int64)
        return z, pix, inside

    def _visible_points(
        self, ids: np.ndarray, pts_local: np.ndarray, world: np.ndarray, tgt: int, method: str, depth_rtol: float
    ) -> np.ndarray:
        """Visibility in frame tgt of N points: primitive ids (N,), local points (N, 3), their
        world positions at time tgt (N, 3).  Returns (N,) bool."""
        valid = (ids >= 0) & np.isfinite(world).all(axis=1)
        world = np.where(valid[:, None], world, 0.0)
        z, pix, inside = self._project(world, tgt)
        inside &= valid
        if method == "raycast":
            c2w = geometry.invert_rigid(self.extrinsics[tgt])
            centre = c2w[:3, 3]
            dirs = world - centre
            t_hit, hit_ids, _ = cast(self.primitives, self.poses[:, tgt], centre, np.where(inside[:, None], dirs, 1.0))
            return inside & (hit_ids == ids) & (t_hit >= 1.0 - 1e-4)
        if method != "depth":
            raise ValueError(f"unknown visibility method {method!r}")
        u, v = pix[:, 0], pix[:, 1]
        dslack, pslack = self._frame_slack(tgt)
        d_t = self.depth[tgt][v, u].astype(np.float64)
        same_id = self.object_id[tgt][v, u] == ids
        depth_ok = np.abs(z - d_t) <= depth_rtol * d_t + dslack[v, u]
        surf_dist = np.linalg.norm(self.local[tgt][v, u].astype(np.float64) - pts_local, axis=1)
        surf_ok = surf_dist <= pslack[v, u] + depth_rtol * d_t
        return inside & same_id & depth_ok & surf_ok

    def visibility_multi(self, src: int, targets, method: str = "depth", depth_rtol: float = 0.01) -> np.ndarray:
        """(K, H, W) bool: is the surface point seen at each pixel of frame ``src`` visible in frame
        ``targets[k]``, i.e. inside that image and not occluded.

        ``method="depth"`` (default, Kubric-style): project the point with frame tgt's camera, take
        the nearest pixel, and require the same primitive there, a depth within
        ``depth_rtol * D + slack`` of frame tgt's depth D, and the same surface point within
        ``slack' + depth_rtol * D`` (local coordinates), where slack/slack' are the largest
        depth/surface change from that pixel to a same-primitive 4-neighbour, i.e. the error of
        rounding to the nearest pixel on surfaces seen at grazing angles.
        ``method="raycast"``: exact, casts the ray from frame tgt's camera centre to the point.
        """
        src, targets = self._frame(src), self._frames(targets)
        ids = self.object_id[src].reshape(-1)
        pts = self.local[src].reshape(-1, 3).astype(np.float64)
        world = self.positions_multi(src, targets, dtype=np.float64).reshape(len(targets), -1, 3)
        out = np.stack(
            [self._visible_points(ids, pts, world[k], int(t), method, depth_rtol) for k, t in enumerate(targets)]
        )
        return out.reshape(len(targets), self.height, self.width)

    def visibility(self, src: int, tgt: int, method: str = "depth", depth_rtol: float = 0.01) -> np.ndarray:
        """(H, W) bool visibility in frame ``tgt`` of the points seen in frame ``src`` (see
        :meth:`visibility_multi`)."""
        return self.visibility_multi(src, [tgt], method=method, depth_rtol=depth_rtol)[0]

    # ------------------------------------------------------------------ sparse tracks
    def _pixel_index(self, pixels: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        pixels = np.asarray(pixels, dtype=np.float64).reshape(-1, 2)
        pix = np.floor(pixels + 0.5).astype(np.int64)
        if (
            (pix[:, 0] < 0).any()
            or (pix[:, 0] >= self.width).any()
            or (pix[:, 1] < 0).any()
            or (pix[:, 1] >= self.height).any()
        ):
            raise ValueError("query pixels must lie inside the image")
        return pix[:, 0], pix[:, 1]

    def tracks(self, src: int, pixels: np.ndarray, targets=None, dtype=np.float32) -> np.ndarray:
        """World positions (K', N, 3) at times ``targets`` (K',; default all frames) of the points
        seen at ``pixels`` (N, 2) = (u, v) of frame ``src`` (rounded to the nearest pixel)."""
        targets = np.arange(self.num_frames) if targets is None else self._frames(targets)
        src = self._frame(src)
        u, v = self._pixel_index(pixels)
        ids = self.object_id[src][v, u]
        pts = self.local[src][v, u].astype(np.float64)
        out = np.full((len(targets), len(u), 3), np.nan)
        for o in np.unique(ids):
            if o < 0:
                continue
            m = ids == o
            out[:, m] = _apply_poses(self.poses[o][targets], pts[m])
        return out.astype(dtype, copy=False)

    def track_visibility(
        self, src: int, pixels: np.ndarray, targets=None, method: str = "depth", depth_rtol: float = 0.01
    ) -> np.ndarray:
        """(K', N) bool visibility of the tracks of :meth:`tracks` in each target frame."""
        targets = np.arange(self.num_frames) if targets is None else self._frames(targets)
        src = self._frame(src)
        u, v = self._pixel_index(pixels)
        ids = self.object_id[src][v, u]
        pts = self.local[src][v, u].astype(np.float64)
        world = self.tracks(src, pixels, targets, dtype=np.float64)
        return np.stack(
            [self._visible_points(ids, pts, world[k], int(t), method, depth_rtol) for k, t in enumerate(targets)]
        )

    # ------------------------------------------------------------------ frames of reference
    def in_camera_frame(self, ref: int = 0) -> Scene:
        """The same scene with the world re-expressed in camera ``ref``'s frame (the model's world
        frame): poses <- E_ref poses, extrinsics <- E_t E_ref^-1.  Pixels, depth, ids and local
        coordinates are unchanged; positions() then returns camera-ref coordinates."""
        ref = self._frame(ref)
        e_ref = geometry.to_homogeneous(self.extrinsics[ref])
        e_inv = geometry.invert_rigid(e_ref)
        poses = np.einsum("ij,otjk->otik", e_ref, self.poses)
        extr = (geometry.to_homogeneous(self.extrinsics) @ e_inv)[:, :3, :]
        meta = dict(self.meta, world=f"camera:{ref}")
        return replace(self, poses=poses, extrinsics=extr, meta=meta, _slack={})

    # ------------------------------------------------------------------ re-rendering
    def render(self, t: int) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """Re-render frame t from the stored primitives and poses: (rgb, depth, ids, local)."""
        t = self._frame(t)
        light = np.asarray(self.meta["light_dir"], dtype=np.float64)
        if self.meta.get("world", "synth") != "synth":
            raise ValueError("render() needs the synth world frame (the light is fixed there)")
        return render_frame(
            self.primitives,
            self.poses[:, t],
            self.intrinsics[t],
            self.extrinsics[t],
            self.height,
            self.width,
            light,
            ambient=float(self.meta["options"]["ambient"]),
        )

    # ------------------------------------------------------------------ disk
    def save(self, directory) -> Path:
        """Write ``scene.npz`` (all arrays, compressed), ``meta.json`` and ``rgb.mp4`` (mp4v).

        The mp4 must hold every pixel of the GT: its encoder drops the last row or column of an
        odd-sized frame, and opens only at 0.01..65535 fps and sides up to 8190, so such a scene is
        refused (ValueError) before anything is written.  The ground truth is written first: an
        mp4 that fails anyway (OSError) loses no GT."""
        import cv2

        fps = self.fps or 12.0
        if self.height % 2 or self.width % 2:
            raise ValueError(f"the mp4 needs even frame sizes; got {self.height}x{self.width}")
        if not (MP4_FPS[0] <= fps <= MP4_FPS[1] and max(self.height, self.width) <= MP4_MAX_SIDE):
            raise ValueError(
                f"the mp4 needs {MP4_FPS[0]} <= fps <= {MP4_FPS[1]} and sides <= {MP4_MAX_SIDE}; "
                f"got {fps:g} fps, {self.height}x{self.width}"
            )
        out = Path(directory)
        out.mkdir(parents=True, exist_ok=True)
        np.savez_compressed(out / ARRAYS_NAME, **{k: getattr(self, k) for k in _ARRAY_FIELDS})
        meta = dict(
            self.meta,
            primitives=[p.to_dict() for p in self.primitives],
            shape={"frames": self.num_frames, "height": self.height, "width": self.width},
        )
        (out / META_NAME).write_text(json.dumps(meta, indent=1))
        writer = cv2.VideoWriter(str(out / VIDEO_NAME), cv2.VideoWriter_fourcc(*"mp4v"), fps, (self.width, self.height))
        if not writer.isOpened():
            raise OSError(f"OpenCV could not open an mp4v writer for {out / VIDEO_NAME} (the GT is written)")
        for frame in self.rgb:
            writer.write(np.ascontiguousarray(frame[..., ::-1]))
        writer.release()
        return out


def load(directory) -> Scene:
    """Read a scene written by :meth:`Scene.save` (arrays from ``scene.npz``, exact)."""
    d = Path(directory)
    meta = json.loads((d / META_NAME).read_text())
    prims = [Primitive.from_dict(p) for p in meta.pop("primitives")]
    meta.pop("shape", None)
    with np.load(d / ARRAYS_NAME) as z:
        arrays = {k: z[k] for k in _ARRAY_FIELDS}
    return Scene(primitives=prims, meta=meta, **arrays)


def read_video(path) -> np.ndarray:
    """Decode an mp4 with OpenCV -> (T, H, W, 3) uint8 RGB."""
    import cv2

    cap = cv2.VideoCapture(str(path))
    frames = []
    while True:
        ok, frame = cap.read()
        if not ok:
            break
        frames.append(frame[..., ::-1])
    cap.release()
    if not frames:
        raise RuntimeError(f"no frames decoded from {path}")
    return np.stack(frames)
