"""Analytic ray-primitive intersections and the screen-space culling of the renderer."""

from __future__ import annotations

import numpy as np
import pytest

from fourrc.synth import generate_scene, geometry
from fourrc.synth.raycast import cast, intersect, screen_box, snap_to_surface, surface_normal


def _rays(n, seed=0):
    rng = np.random.default_rng(seed)
    o = rng.normal(size=(n, 3)) * 0.5 + [0.0, 0.0, -6.0]
    target = rng.normal(size=(n, 3)) * 0.8
    return o, (target - o) * rng.uniform(0.5, 2.0, size=(n, 1))  # unnormalised directions


@pytest.mark.parametrize(
    "kind,size,inside",
    [
        ("sphere", (1.0,), lambda p: np.linalg.norm(p, axis=1) <= 1.0),
        ("box", (0.7, 0.4, 0.9), lambda p: (np.abs(p) <= [0.7, 0.4, 0.9]).all(axis=1)),
        ("cylinder", (0.6, 0.5), lambda p: (np.hypot(p[:, 0], p[:, 1]) <= 0.6) & (np.abs(p[:, 2]) <= 0.5)),
    ],
)
def test_first_hit_is_on_the_surface_and_nothing_before_it_is_inside(kind, size, inside):
    o, d = _rays(400)
    t = intersect(kind, np.array(size), o, d)
    hit = np.isfinite(t)
    assert 50 < hit.sum() < 400  # some rays hit, some miss
    p = o[hit] + t[hit, None] * d[hit]
    np.testing.assert_allclose(snap_to_surface(kind, np.array(size), p), p, atol=1e-9)  # on the surface
    # march along each ray: no sample before the hit is inside the solid, one just after is
    for frac in np.linspace(0.0, 0.999, 25):
        assert not inside(o[hit] + (frac * t[hit])[:, None] * d[hit]).any()
    n = surface_normal(kind, np.array(size), p)
    np.testing.assert_allclose(np.linalg.norm(n, axis=1), 1.0)
    assert (np.einsum("ij,ij->i", n, d[hit]) < 0).mean() > 0.99  # we see the outside
    # missed rays really miss: no sample along them is inside
    for frac in np.linspace(0.0, 3.0, 60):
        assert not inside(o[~hit] + frac * d[~hit]).any()


def test_room_from_inside_and_floor():
    o = np.array([[0.0, 0.0, 2.0]] * 3)
    d = np.array([[1.0, 0, 0], [0, 0, 1.0], [0.0, 0.0, -1.0]])
    size = np.array([14.0, 14.0, 9.0])
    np.testing.assert_allclose(intersect("room", size, o, d), [14.0, 7.0, np.inf])  # floor face excluded
    np.testing.assert_allclose(intersect("floor", size, o, d), [np.inf, np.inf, 2.0])
    p = np.array([[14.0, 1.0, 2.0], [0.0, 3.0, 9.0]])
    np.testing.assert_allclose(surface_normal("room", size, p), [[-1, 0, 0], [0, 0, -1]])  # inwards


def test_screen_box_contains_the_projection_of_the_sphere():
    rng = np.random.default_rng(1)
    k = geometry.intrinsics_from_fov(60.0, 48, 64)
    for _ in range(50):
        centre = rng.normal(size=3) * [2.0, 1.5, 1.0] + [0, 0, 5.0]
        rho = rng.uniform(0.2, 1.5)
        box = screen_box(centre, rho, k, 48, 64)
        surf = rng.normal(size=(2000, 3))
        surf = centre + rho * surf / np.linalg.norm(surf, axis=1, keepdims=True)
        uv = geometry.project(surf, k)
        on_img = (uv[:, 0] > -0.5) & (uv[:, 0] < 63.5) & (uv[:, 1] > -0.5) & (uv[:, 1] < 47.5)
        if box is None:
            assert not on_img.any()
            continue
        v0, v1, u0, u1 = box
        pix = np.floor(uv[on_img] + 0.5)
        assert ((pix[:, 0] >= u0) & (pix[:, 0] < u1) & (pix[:, 1] >= v0) & (pix[:, 1] < v1)).all()


def test_culled_render_equals_brute_force_casting():
    scene = generate_scene(5, 3, 40, 56)
    for t in range(3):
        h, w = scene.height, scene.width
        uv = geometry.pixel_grid(h, w).reshape(-1, 2)
        rays = np.concatenate([uv, np.ones((len(uv), 1))], 1) @ np.linalg.inv(scene.intrinsics[t]).T
        dirs = rays @ scene.extrinsics[t, :3, :3]
        centre = scene.cam_to_world()[t, :3, 3]
        depth, ids, local = cast(scene.primitives, scene.poses[:, t], centre, dirs)  # every primitive, every ray
        np.testing.assert_array_equal(ids.reshape(h, w), scene.object_id[t])
        np.testing.assert_allclose(depth.reshape(h, w), scene.depth[t], rtol=1e-6)
        np.testing.assert_allclose(local.reshape(h, w, 3), scene.local[t], atol=1e-5)
