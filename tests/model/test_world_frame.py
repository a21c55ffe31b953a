"""The world-frame change of served outputs (``fourrc.model.world_frame``): frame 0's camera
becomes the world, every camera sees every point where it saw it before, and numpy and torch give
the same numbers."""

from __future__ import annotations

import numpy as np
import torch

from fourrc.model.world_frame import rebase_extrinsics, rebase_outputs, rebase_points, rebase_rays, rebase_vectors


def _random_w2c(rng, n):
    q, _ = np.linalg.qr(rng.normal(size=(n, 3, 3)))
    q *= np.sign(np.linalg.det(q))[:, None, None]  # proper rotations
    return np.concatenate([q, rng.normal(size=(n, 3, 1))], axis=2)


def test_frame_zero_becomes_the_world_and_cameras_see_the_same_points():
    rng = np.random.default_rng(0)
    E = _random_w2c(rng, 5)
    X = rng.normal(size=(7, 3))
    E2, X2 = rebase_extrinsics(E, E[0]), rebase_points(X, E[0])
    np.testing.assert_allclose(E2[0], np.hstack([np.eye(3), np.zeros((3, 1))]), atol=1e-12)
    before = np.einsum("kij,nj->kni", E[:, :, :3], X) + E[:, None, :, 3]
    after = np.einsum("kij,nj->kni", E2[:, :, :3], X2) + E2[:, None, :, 3]
    np.testing.assert_allclose(after, before, atol=1e-12)
    # displacements rotate with the points: (X + d)' = X' + d'
    d = rng.normal(size=(7, 3))
    np.testing.assert_allclose(rebase_points(X + d, E[0]), X2 + rebase_vectors(d, E[0]), atol=1e-12)
    # a ray map is direction then origin; the camera centre C_k (an origin) lands on C_k'
    C = -np.einsum("kji,kj->ki", E[:, :, :3], E[:, :, 3])
    rays = np.concatenate([rng.normal(size=(5, 3)), C], axis=1)
    C2 = -np.einsum("kji,kj->ki", E2[:, :, :3], E2[:, :, 3])
    np.testing.assert_allclose(rebase_rays(rays, E[0])[:, 3:], C2, atol=1e-12)
    np.testing.assert_allclose(rebase_rays(rays, E[0])[:, :3], rebase_vectors(rays[:, :3], E[0]), atol=1e-12)


def test_numpy_and_torch_agree_and_keep_their_dtype():
    rng = np.random.default_rng(1)
    E = _random_w2c(rng, 3).astype(np.float32)
    X = rng.normal(size=(2, 4, 3)).astype(np.float32)
    first64 = E[0].astype(np.float64)  # a float64 camera must not turn float32 maps into float64
    got_np = rebase_extrinsics(E, first64), rebase_points(X, first64)
    assert got_np[0].dtype == np.float32 and got_np[1].dtype == np.float32
    Et, Xt = torch.from_numpy(E), torch.from_numpy(X)
    got_t = rebase_extrinsics(Et, Et[0].double()), rebase_points(Xt, Et[0].double())
    assert got_t[0].dtype == torch.float32
    for a, b in zip(got_np, got_t):
        np.testing.assert_allclose(b.numpy(), a, atol=1e-6)
    assert not np.shares_memory(got_np[0], E)  # inputs are left alone


def test_rebase_outputs_moves_the_frame_dependent_outputs_only():
    rng = np.random.default_rng(2)
    E = _random_w2c(rng, 2)
    out = {
        "extrinsics": E,
        "points": rng.normal(size=(2, 3, 4, 3)),
        "rays": rng.normal(size=(2, 2, 2, 6)),
        "motion": rng.normal(size=(2, 3, 4, 3)),
        "depth": rng.uniform(1, 2, size=(2, 3, 4)),
    }
    got = rebase_outputs(out, E[0])
    np.testing.assert_allclose(got["extrinsics"], rebase_extrinsics(E, E[0]))
    np.testing.assert_allclose(got["points"], rebase_points(out["points"], E[0]))
    np.testing.assert_allclose(got["rays"], rebase_rays(out["rays"], E[0]))
    np.testing.assert_allclose(got["motion"], rebase_vectors(out["motion"], E[0]))
    assert got["depth"] is out["depth"] and set(got) == set(out)
