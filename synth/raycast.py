"""Ray casting against analytic primitives in their local frames, and the frame renderer.

Primitive kinds (local frame, metres):

- ``sphere``   size (r,)            centred at the origin.
- ``box``      size (a, b, c)       half-extents, centred at the origin.
- ``cylinder`` size (r, h)          radius r, axis local z, z in [-h, h], capped.
- ``floor``    size (hx, hy, hz)    the plane z = 0 seen from above (the ground).
- ``room``     size (hx, hy, hz)    walls and ceiling of the box [-hx, hx] x [-hy, hy] x [0, hz] seen
                                    from inside (the background; its floor face is the ``floor``).

Rays are ``x(t) = o + t d`` with an *unnormalised* direction whose camera-frame z component is 1,
so the ray parameter of a hit is its planar z-depth.  Rigid transforms keep the parameter, so a
primitive is intersected in its own frame with the transformed ray and no rescaling.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from fourrc.synth import geometry, texture

EPS_T = 1e-6
KINDS = ("sphere", "box", "cylinder", "floor", "room")


def intersect(kind: str, size: np.ndarray, o: np.ndarray, d: np.ndarray) -> np.ndarray:
    """First hit parameter of rays o + t d (both (N, 3), local frame) with t > EPS_T; inf on a miss.
    Returns (N,) float64."""
    size = np.asarray(size, dtype=np.float64)
    if kind == "sphere":
        r = size[0]
        a = np.einsum("ij,ij->i", d, d)
        b = np.einsum("ij,ij->i", o, d)
        c = np.einsum("ij,ij->i", o, o) - r * r
        disc = b * b - a * c
        sq = np.sqrt(np.maximum(disc, 0.0))
        t0 = (-b - sq) / a
        t1 = (-b + sq) / a
        t = np.where(t0 > EPS_T, t0, t1)
        return np.where((disc >= 0.0) & (t > EPS_T), t, np.inf)
    if kind == "box":
        with np.errstate(divide="ignore", invalid="ignore"):
            inv = 1.0 / d
            ta = (-size - o) * inv
            tb = (size - o) * inv
        tmin = np.nanmax(np.minimum(ta, tb), axis=1)
        tmax = np.nanmin(np.maximum(ta, tb), axis=1)
        t = np.where(tmin > EPS_T, tmin, tmax)
        return np.where((tmax >= tmin) & (t > EPS_T), t, np.inf)
    if kind == "cylinder":
        r, h = size[0], size[1]
        a = d[:, 0] ** 2 + d[:, 1] ** 2
        b = o[:, 0] * d[:, 0] + o[:, 1] * d[:, 1]
        c = o[:, 0] ** 2 + o[:, 1] ** 2 - r * r
        disc = b * b - a * c
        with np.errstate(divide="ignore", invalid="ignore"):
            ts = (-b - np.sqrt(np.maximum(disc, 0.0))) / a
            zs = o[:, 2] + ts * d[:, 2]
            side = np.where((disc >= 0.0) & (a > 0) & (ts > EPS_T) & (np.abs(zs) <= h), ts, np.inf)
            best = side
            for zc in (-h, h):
                tc = (zc - o[:, 2]) / d[:, 2]
                xc = o[:, 0] + tc * d[:, 0]
                yc = o[:, 1] + tc * d[:, 1]
                ok = (tc > EPS_T) & (xc * xc + yc * yc <= r * r)
                best = np.minimum(best, np.where(ok, tc, np.inf))
        return best
    if kind == "floor":
        with np.errstate(divide="ignore", invalid="ignore"):
            t = -o[:, 2] / d[:, 2]
        return np.where((d[:, 2] < 0) & (t > EPS_T), t, np.inf)
    if kind == "room":
        lo = np.array([-size[0], -size[1], 0.0])
        hi = np.array([size[0], size[1], size[2]])
        with np.errstate(divide="ignore", invalid="ignore"):
            inv = 1.0 / d
            ta = (lo - o) * inv
            tb = (hi - o) * inv
        far = np.maximum(ta, tb)
        far = np.where(np.isnan(far), np.inf, far)
        axis = np.argmin(far, axis=1)
        t = far[np.arange(len(far)), axis]
        floor_face = (axis == 2) & (d[:, 2] < 0)  # the floor face belongs to the `floor`
        return np.where(~floor_face & (t > EPS_T), t, np.inf)
    raise ValueError(f"unknown primitive kind {kind!r}")


def surface_normal(kind: str, size: np.ndarray, p: np.ndarray) -> np.ndarray:
    """Unit normals (N, 3) at surface points p (N, 3) of a primitive, local frame, pointing towards
    the side the primitive is seen from (outwards for objects, inwards for the room)."""
    size = np.asarray(size, dtype=np.float64)
    n = np.zeros_like(p)
    rows = np.arange(len(p))
    if kind == "sphere":
        return p / np.linalg.norm(p, axis=1, keepdims=True)
    if kind == "box":
        axis = np.argmax(np.abs(p) / size, axis=1)
        n[rows, axis] = np.sign(p[rows, axis])
        return n
    if kind == "cylinder":
        radial = np.sqrt(p[:, 0] ** 2 + p[:, 1] ** 2)
        cap = np.abs(p[:, 2]) / size[1] > radial / size[0]
        n[:, 0] = np.where(cap, 0.0, p[:, 0] / np.maximum(radial, 1e-12))
        n[:, 1] = np.where(cap, 0.0, p[:, 1] / np.maximum(radial, 1e-12))
        n[:, 2] = np.where(cap, np.sign(p[:, 2]), 0.0)
        return n
    if kind == "floor":
        n[:, 2] = 1.0
        return n
    if kind == "room":
        centre = np.array([0.0, 0.0, 0.5 * size[2]])
        half = np.array([size[0], size[1], 0.5 * size[2]])
        q = (p - centre) / half
        axis = np.argmax(np.abs(q), axis=1)
        n[rows, axis] = -np.sign(q[rows, axis])
        return n
    raise ValueError(f"unknown primitive kind {kind!r}")


def snap_to_surface(kind: str, size: np.ndarray, p: np.ndarray) -> np.ndarray:
    """Project near-surface points p (N, 3) exactly onto the primitive's surface (removes the
    rounding noise of o + t d, so that e.g. a floor point has z == 0 exactly and a solid texture
    does not flicker where a face lies on a texture-cell boundary)."""
    size = np.asarray(size, dtype=np.float64)
    p = p.copy()
    rows = np.arange(len(p))
    if kind == "sphere":
        return p * (size[0] / np.linalg.norm(p, axis=1, keepdims=True))
    if kind == "box":
        axis = np.argmax(np.abs(p) / size, axis=1)
        p[rows, axis] = np.sign(p[rows, axis]) * size[axis]
        return p
    if kind == "cylinder":
        radial = np.sqrt(p[:, 0] ** 2 + p[:, 1] ** 2)
        cap = np.abs(p[:, 2]) / size[1] > radial / size[0]
        p[:, 2] = np.where(cap, np.sign(p[:, 2]) * size[1], p[:, 2])
        k = np.where(cap, 1.0, size[0] / np.maximum(radial, 1e-12))
        p[:, 0] *= k
        p[:, 1] *= k
        return p
    if kind == "floor":
        p[:, 2] = 0.0
        return p
    if kind == "room":
        centre = np.array([0.0, 0.0, 0.5 * size[2]])
        half = np.array([size[0], size[1], 0.5 * size[2]])
        q = (p - centre) / half
        axis = np.argmax(np.abs(q), axis=1)
        p[rows, axis] = centre[axis] + np.sign(q[rows, axis]) * half[axis]
        return p
    raise ValueError(f"unknown primitive kind {kind!r}")


def bounding_radius(kind: str, size: np.ndarray) -> float:
    """Radius of a sphere about the local origin that contains the primitive (inf if unbounded)."""
    size = np.asarray(size, dtype=np.float64)
    if kind == "sphere":
        return float(size[0])
    if kind == "box":
        return float(np.linalg.norm(size))
    if kind == "cylinder":
        return float(np.hypot(size[0], size[1]))
    return float("inf")


def _tangent_range(a: float, c: float, rho: float) -> tuple[float, float] | None:
    """Range of slopes x/z of a disc (centre (a, c) in the xz-plane, radius rho) seen from the
    origin; None when the disc reaches z <= 0 (not entirely in front of the camera)."""
    if c <= rho * 1.001 + 1e-6:
        return None
    den = c * c - rho * rho
    root = rho * np.sqrt(max(a * a + c * c - rho * rho, 0.0))
    return (a * c - root) / den, (a * c + root) / den


def screen_box(
    centre_cam: np.ndarray, rho: float, intrinsics: np.ndarray, height: int, width: int
) -> tuple[int, int, int, int] | None:
    """Pixel rectangle (v0, v1, u0, u1), half-open, that contains the projection of the sphere of
    radius ``rho`` at camera-frame ``centre_cam`` (3,); the full image when the sphere is not
    entirely in front of the camera; None when it projects outside the image."""
    if not np.isfinite(rho):
        return 0, height, 0, width
    xr = _tangent_range(centre_cam[0], centre_cam[2], rho)
    yr = _tangent_range(centre_cam[1], centre_cam[2], rho)
    if xr is None or yr is None:
        return 0, height, 0, width
    fx, fy, cx, cy = intrinsics[0, 0], intrinsics[1, 1], intrinsics[0, 2], intrinsics[1, 2]
    u0 = int(np.floor(fx * xr[0] + cx)) - 1
    u1 = int(np.ceil(fx * xr[1] + cx)) + 2
    v0 = int(np.floor(fy * yr[0] + cy)) - 1
    v1 = int(np.ceil(fy * yr[1] + cy)) + 2
    u0, u1 = max(u0, 0), min(u1, width)
    v0, v1 = max(v0, 0), min(v1, height)
    if u0 >= u1 or v0 >= v1:
        return None
    return v0, v1, u0, u1


@dataclass(frozen=True)
class Primitive:
    """One renderable thing: a primitive kind with its size and procedural texture."""

    kind: str
    size: tuple[float, ...]
    texture: texture.Texture

    def to_dict(self) -> dict:
        return {"kind": self.kind, "size": list(self.size), "texture": self.texture.to_dict()}

    @staticmethod
    def from_dict(d: dict) -> Primitive:
        return Primitive(d["kind"], tuple(float(s) for s in d["size"]), texture.Texture.from_dict(d["texture"]))


def cast(
    primitives: list[Primitive],
    poses: np.ndarray,
    origin: np.ndarray,
    dirs: np.ndarray,
    boxes: list[tuple[int, int, int, int] | None] | None = None,
    grid_shape: tuple[int, int] | None = None,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Nearest hits of rays against all primitives.

    primitives: O primitives; poses (O, 4, 4) object-to-world; origin (3,) shared ray origin;
    dirs (N, 3) world directions (unnormalised; the hit parameter is in units of |d|).
    boxes/grid_shape: optional per-primitive pixel rectangles (see ``screen_box``) when the N rays
    are an H x W grid, so that each primitive is only intersected with the rays that can hit it.
    Returns t (N,) float64 (inf: no hit), ids (N,) int16 (-1: no hit), local hit points (N, 3)
    float64 in the hit primitive's frame.
    """
    n = dirs.shape[0]
    best_t = np.full(n, np.inf)
    ids = np.full(n, -1, dtype=np.int16)
    local = np.zeros((n, 3))
    inv = geometry.invert_rigid(poses)
    if boxes is not None:
        h, w = grid_shape
        flat_index = np.arange(n).reshape(h, w)
    for i, prim in enumerate(primitives):
        if boxes is not None:
            box = boxes[i]
            if box is None:
                continue
            v0, v1, u0, u1 = box
            sel = flat_index[v0:v1, u0:u1].reshape(-1) if (v1 - v0, u1 - u0) != (h, w) else slice(None)
        else:
            sel = slice(None)
        rot, trans = inv[i, :3, :3], inv[i, :3, 3]
        o_l = rot @ origin + trans
        d_l = dirs[sel] @ rot.T
        o_b = np.broadcast_to(o_l, d_l.shape)
        t = intersect(prim.kind, np.asarray(prim.size), o_b, d_l)
        closer = t < best_t[sel]
        if isinstance(sel, slice):
            idx = np.nonzero(closer)[0]
        else:
            idx = sel[closer]
        best_t[idx] = t[closer]
        ids[idx] = i
        local[idx] = snap_to_surface(prim.kind, prim.size, o_l + t[closer, None] * d_l[closer])
    return best_t, ids, local


def render_frame(
    primitives: list[Primitive],
    poses: np.ndarray,
    intrinsics: np.ndarray,
    extrinsics: np.ndarray,
    height: int,
    width: int,
    light_dir: np.ndarray,
    ambient: float = 0.35,
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Render one frame.

    poses (O, 4, 4) object-to-world at this time; intrinsics (3, 3); extrinsics (3, 4)
    world-to-camera; light_dir (3,) unit vector towards the light (world).
    Returns rgb (H, W, 3) uint8, z-depth (H, W) float32 (inf where nothing is hit), object ids
    (H, W) int16 (-1 where nothing is hit), local hit points (H, W, 3) float32.
    """
    rot = extrinsics[:3, :3]
    centre = -rot.T @ extrinsics[:3, 3]
    uv = geometry.pixel_grid(height, width).reshape(-1, 2)
    kinv = np.linalg.inv(intrinsics)
    cam_dirs = np.concatenate([uv, np.ones((len(uv), 1))], axis=1) @ kinv.T  # z = 1
    dirs = cam_dirs @ rot  # = (R^T d_cam) row-wise
    boxes = []
    for i, prim in enumerate(primitives):
        c_cam = rot @ poses[i, :3, 3] + extrinsics[:3, 3]
        boxes.append(screen_box(c_cam, bounding_radius(prim.kind, np.asarray(prim.size)), intrinsics, height, width))
    t, ids, local = cast(primitives, poses, centre, dirs, boxes=boxes, grid_shape=(height, width))

    color = np.zeros((len(t), 3))
    for i, prim in enumerate(primitives):
        m = np.nonzero(ids == i)[0]
        if m.size == 0:
            continue
        p = local[m]
        n_world = surface_normal(prim.kind, np.asarray(prim.size), p) @ poses[i, :3, :3].T
        shade = ambient + (1.0 - ambient) * np.clip(n_world @ light_dir, 0.0, None)
        color[m] = texture.albedo(prim.texture, p) * shade[:, None]
    rgb = np.clip(np.round(color * 255.0), 0, 255).astype(np.uint8).reshape(height, width, 3)
    depth = t.astype(np.float32).reshape(height, width)
    return rgb, depth, ids.reshape(height, width), local.astype(np.float32).reshape(height, width, 3)
