"""Small rigid-geometry helpers shared by the synthetic scene generator and its ground truth.

All functions are pure and vectorised over leading batch dimensions.  Conventions follow
``docs/architecture.md``: OpenCV camera (x right, y down, z forward), world-to-camera extrinsics
``[R | t]`` with ``x_cam = R x_world + t``, pixel (u, v) = (column, row) with integer pixel centres
at integer coordinates.
"""

from __future__ import annotations

import numpy as np


def rotation_from_axis_angle(rotvec: np.ndarray) -> np.ndarray:
    """Rodrigues' formula.  rotvec (..., 3) axis * angle [rad] -> rotation matrices (..., 3, 3)."""
    rotvec = np.asarray(rotvec, dtype=np.float64)
    theta = np.linalg.norm(rotvec, axis=-1)[..., None, None]
    safe = np.where(theta > 1e-12, theta, 1.0)
    k = rotvec / safe[..., 0]
    kx, ky, kz = k[..., 0], k[..., 1], k[..., 2]
    zero = np.zeros_like(kx)
    kmat = np.stack(
        [np.stack([zero, -kz, ky], -1), np.stack([kz, zero, -kx], -1), np.stack([-ky, kx, zero], -1)],
        axis=-2,
    )
    eye = np.broadcast_to(np.eye(3), kmat.shape)
    rot = eye + np.sin(theta) * kmat + (1.0 - np.cos(theta)) * (kmat @ kmat)
    return np.where(theta > 1e-12, rot, eye)


def rigid(rot: np.ndarray, trans: np.ndarray) -> np.ndarray:
    """rot (..., 3, 3), trans (..., 3) -> homogeneous 4x4 transforms (..., 4, 4)."""
    rot = np.asarray(rot, dtype=np.float64)
    trans = np.asarray(trans, dtype=np.float64)
    shape = np.broadcast_shapes(rot.shape[:-2], trans.shape[:-1])
    out = np.zeros(shape + (4, 4))
    out[..., :3, :3] = rot
    out[..., :3, 3] = trans
    out[..., 3, 3] = 1.0
    return out


def invert_rigid(mat: np.ndarray) -> np.ndarray:
    """Inverse of rigid transforms given as (..., 4, 4) or (..., 3, 4); returns (..., 4, 4)."""
    mat = np.asarray(mat, dtype=np.float64)
    rot = mat[..., :3, :3]
    trans = mat[..., :3, 3]
    rot_t = np.swapaxes(rot, -1, -2)
    return rigid(rot_t, -np.einsum("...ij,...j->...i", rot_t, trans))


def to_homogeneous(mat: np.ndarray) -> np.ndarray:
    """(..., 3, 4) or (..., 4, 4) -> (..., 4, 4)."""
    mat = np.asarray(mat, dtype=np.float64)
    if mat.shape[-2:] == (4, 4):
        return mat
    return rigid(mat[..., :3, :3], mat[..., :3, 3])


def transform_points(mat: np.ndarray, points: np.ndarray) -> np.ndarray:
    """Apply (4, 4) or (3, 4) transforms to points (..., 3) -> (..., 3)."""
    mat = np.asarray(mat)
    return points @ mat[:3, :3].T + mat[:3, 3]


def look_at(eye: np.ndarray, target: np.ndarray, up: np.ndarray = (0.0, 0.0, 1.0)) -> np.ndarray:
    """World-to-camera extrinsics (..., 3, 4) of OpenCV cameras at ``eye`` (..., 3) looking at
    ``target`` (..., 3), with image-up closest to world ``up`` (image y points away from it)."""
    eye = np.asarray(eye, dtype=np.float64)
    target = np.asarray(target, dtype=np.float64)
    up = np.broadcast_to(np.asarray(up, dtype=np.float64), eye.shape)
    z = target - eye
    z = z / np.linalg.norm(z, axis=-1, keepdims=True)
    x = np.cross(z, up)
    x = x / np.linalg.norm(x, axis=-1, keepdims=True)
    y = np.cross(z, x)
    c2w_rot = np.stack([x, y, z], axis=-1)  # columns are the camera axes in the world
    w2c_rot = np.swapaxes(c2w_rot, -1, -2)
    trans = -np.einsum("...ij,...j->...i", w2c_rot, eye)
    return np.concatenate([w2c_rot, trans[..., None]], axis=-1)


def intrinsics_from_fov(fov_x_deg: float, height: int, width: int) -> np.ndarray:
    """Pinhole intrinsics (3, 3), square pixels, horizontal field of view ``fov_x_deg``, principal
    point (W/2, H/2): DA3's convention, in which its pose encoding decodes intrinsics and its depth
    is unprojected at integer pixel coordinates (``fourrc.model.geometry``).  With the centre
    ((W-1)/2, (H-1)/2) instead, even a perfect camera and depth prediction would miss the GT point
    maps by a depth-proportional half-pixel shear (~0.09 m at the eval's 84 x 112).  The GT is
    exact either way: it is rendered through this K."""
    fx = 0.5 * width / np.tan(0.5 * np.deg2rad(fov_x_deg))
    return np.array([[fx, 0.0, width / 2.0], [0.0, fx, height / 2.0], [0.0, 0.0, 1.0]])


def pixel_grid(height: int, width: int) -> np.ndarray:
    """Pixel centres (H, W, 2) as (u, v) = (column, row), float64."""
    v, u = np.mgrid[0:height, 0:width].astype(np.float64)
    return np.stack([u, v], axis=-1)


def project(points_cam: np.ndarray, intrinsics: np.ndarray) -> np.ndarray:
    """Camera-frame points (..., 3) -> pixel coordinates (..., 2); z <= 0 gives non-finite values."""
    z = points_cam[..., 2]
    with np.errstate(divide="ignore", invalid="ignore"):
        u = intrinsics[0, 0] * points_cam[..., 0] / z + intrinsics[0, 1] * points_cam[..., 1] / z + intrinsics[0, 2]
        v = intrinsics[1, 1] * points_cam[..., 1] / z + intrinsics[1, 2]
    return np.stack([u, v], axis=-1)


def unproject_depth(depth: np.ndarray, intrinsics: np.ndarray, extrinsics: np.ndarray) -> np.ndarray:
    """Planar z-depth (H, W), intrinsics (3, 3), world-to-camera extrinsics (3, 4) -> world points
    (H, W, 3) of the pixel centres."""
    h, w = depth.shape
    uv = pixel_grid(h, w)
    rays = np.concatenate([uv, np.ones((h, w, 1))], axis=-1) @ np.linalg.inv(intrinsics).T
    cam = rays * depth[..., None]
    c2w = invert_rigid(extrinsics)
    return transform_points(c2w, cam)
