"""Alignment estimators recover known transforms; RANSAC is robust, seeded and faithful."""

from __future__ import annotations

import numpy as np
import pytest

from fourrc.eval.align import Sim3, median_norm_scale, sim3_closed_form, sim3_ransac, umeyama


def _random_sim3(rng, scale=2.5):
    q, _ = np.linalg.qr(rng.normal(size=(3, 3)))
    if np.linalg.det(q) < 0:
        q[:, 0] *= -1
    return Sim3(scale, q, rng.normal(size=3) * 3)


@pytest.mark.parametrize("fit", [umeyama, sim3_closed_form])
def test_closed_forms_recover_a_known_sim3(fit):
    rng = np.random.default_rng(0)
    truth = _random_sim3(rng)
    src = rng.normal(size=(200, 3))
    est = fit(src, truth.apply(src))
    assert est.scale == pytest.approx(2.5, rel=1e-12)
    np.testing.assert_allclose(est.rotation, truth.rotation, atol=1e-12)
    np.testing.assert_allclose(est.translation, truth.translation, atol=1e-11)
    assert np.linalg.det(est.rotation) == pytest.approx(1.0)


def test_umeyama_without_scale_is_rigid_and_least_squares():
    rng = np.random.default_rng(1)
    truth = _random_sim3(rng, scale=1.0)
    src = rng.normal(size=(100, 3))
    dst = truth.apply(src) + rng.normal(size=(100, 3)) * 0.01
    est = umeyama(src, dst, with_scale=False)
    assert est.scale == 1.0
    np.testing.assert_allclose(est.rotation, truth.rotation, atol=5e-3)
    # least squares: the fitted residual is not above the truth's
    res = lambda m: np.sum((m.apply(src) - dst) ** 2)  # noqa: E731
    assert res(est) <= res(truth) + 1e-12


def test_reflection_is_never_returned_and_the_st4rtrack_scale_quirk_is_kept():
    rng = np.random.default_rng(2)
    src = rng.normal(size=(50, 3)) * [3.0, 2.0, 0.5]
    dst = src * [1.0, 1.0, -1.0]  # a mirror image: the best orthogonal map is a reflection
    for fit in (umeyama, sim3_closed_form):
        assert np.linalg.det(fit(src, dst).rotation) == pytest.approx(1.0)
    # St4RTrack's closed form divides the *unsigned* singular-value sum; Umeyama uses tr(DS)
    sv = np.linalg.svd((src - src.mean(0)).T @ (dst - dst.mean(0)), compute_uv=False)
    expected = sv.sum() / (np.sum((src - src.mean(0)) ** 2) + 1e-12)
    assert sim3_closed_form(src, dst).scale == pytest.approx(expected, rel=1e-12)
    assert umeyama(src, dst).scale < sim3_closed_form(src, dst).scale


def _naive_ransac(a, b, seed, iterations, thr):
    """Straightforward transcription of the spec (sequential loop) to check the vectorised one."""
    rng = np.random.default_rng(seed)
    best = -1
    for _ in range(iterations):
        idx = rng.choice(len(a), size=3, replace=False)
        m = sim3_closed_form(a[idx], b[idx])
        mask = np.linalg.norm(m.scale * (m.rotation @ a.T).T + m.translation - b, axis=1) < thr
        if mask.sum() > best:
            best, best_mask = int(mask.sum()), mask
    return sim3_closed_form(a[best_mask], b[best_mask]), best


def test_ransac_is_robust_to_outliers_and_matches_the_sequential_definition():
    rng = np.random.default_rng(3)
    truth = _random_sim3(rng, scale=0.7)
    src = rng.normal(size=(1500, 3))
    dst = truth.apply(src)
    out = rng.choice(1500, size=600, replace=False)  # 40% gross outliers
    dst[out] += rng.normal(size=(600, 3)) * 2.0 + 1.0
    fit = sim3_ransac(src, dst, seed=0, iterations=200)
    assert fit.refit and not fit.fallback and fit.seed == 0
    assert fit.num_inliers == 900 and fit.num_fit_points == 1500
    assert fit.sim3.scale == pytest.approx(0.7, rel=1e-10)
    np.testing.assert_allclose(fit.sim3.rotation, truth.rotation, atol=1e-10)
    # the closed form on everything is pulled away by the outliers
    assert abs(sim3_closed_form(src, dst).scale - 0.7) > 0.01
    ref, ref_count = _naive_ransac(src, dst, 0, 200, 0.05)
    assert ref_count == fit.num_inliers
    np.testing.assert_allclose(fit.sim3.matrix(), ref.matrix(), atol=1e-12)
    d = fit.to_dict()
    assert d["seed"] == 0 and d["iterations"] == 200 and d["inlier_threshold"] == 0.05


def test_ransac_is_deterministic_per_seed_and_subsamples_large_inputs():
    rng = np.random.default_rng(4)
    truth = _random_sim3(rng, scale=1.3)
    src = rng.normal(size=(20000, 3))
    dst = truth.apply(src) + rng.normal(size=src.shape) * 0.01
    a = sim3_ransac(src, dst, seed=7, iterations=20)
    b = sim3_ransac(src, dst, seed=7, iterations=20)
    c = sim3_ransac(src, dst, seed=8, iterations=20)
    assert a.num_fit_points == 16384
    np.testing.assert_array_equal(a.sim3.matrix(), b.sim3.matrix())
    assert not np.array_equal(a.sim3.matrix(), c.sim3.matrix())
    assert a.sim3.scale == pytest.approx(1.3, rel=1e-3)
    with pytest.raises(ValueError):
        sim3_ransac(src[:2], dst[:2])


def test_median_norm_scale():
    gt = np.array([[1.0, 0, 0], [0, 2.0, 0], [0, 0, 3.0]])
    assert median_norm_scale(gt / 4.0, gt) == pytest.approx(4.0)
    pred = np.array([[0.5, 0, 0], [0, 0.5, 0], [0, 0, 100.0]])  # medians: 2 vs 0.5
    assert median_norm_scale(pred, gt) == pytest.approx(4.0)
