"""Output resolution (``scale``) over real HTTP: one uvicorn server with the shipped model, a
synthetic video and the real sample clip, each uploaded once.

At scale 1/k every dense map of an answer is (H // k, W // k); geometry comes from the scaled
geometry head, motion is the full-resolution ΔP resampled (align corners) to the same grid, and
the intrinsics are in pixels of the returned maps.
"""

from __future__ import annotations

import httpx
import numpy as np
import pytest
import torch
import torch.nn.functional as F
from live_server import LiveServer
from support import TEST_DATA, assert_error, msgpack_arrays, wait_status, write_synthetic_video

pytestmark = pytest.mark.slow

RESOLUTION = 112  # processed frames 84 x 112 (patch grid 6 x 8): the shipped model's default
FRAMES = 6
MSGPACK = {"Accept": "application/msgpack"}
# Median relative difference between the scaled depth and the full-resolution depth sampled at
# the grid's pixels, shipped model at 112 px.  Measured on ORT (synthetic scenes 11 and 12, 8
# frames of bikes.mp4) and over HTTP (this file's videos): 0.91-1.03 % at 1/2, 3.3-4.4 % at 1/4
# (docs/performance.md); the bounds leave about 2x of room.
# The scaled maps are the network's own coarser answer (its last convs see a coarser grid), not a
# resampled copy, so they are close, not equal.
DEPTH_BOUND = {2: 0.02, 4: 0.08}


def get(http: httpx.Client, path: str, **params) -> dict:
    r = http.get(path, params=params, headers=MSGPACK)
    return msgpack_arrays(r)


def upload(http: httpx.Client, path, **params) -> str:
    r = http.post("/videos", params=params, content=path.read_bytes(), headers={"Content-Type": "video/mp4"})
    assert r.status_code in (200, 202), r.text
    vid = r.json()["id"]
    wait_status(http, vid, ("ready",), 300)
    return vid


def resample(maps: np.ndarray, size: tuple[int, int]) -> np.ndarray:
    """(H, W[, C]) -> (Ho, Wo[, C]) with PyTorch's align-corners bilinear (the DPT's resampling):
    an oracle independent of the server's numpy resampler."""
    t = torch.from_numpy(np.array(maps))  # a copy: the decoded arrays are read-only
    t = t[None, None] if t.ndim == 2 else t.permute(2, 0, 1)[None]
    out = F.interpolate(t.double(), size=size, mode="bilinear", align_corners=True)[0]
    return (out[0] if maps.ndim == 2 else out.permute(1, 2, 0)).numpy()


def unproject(depth: np.ndarray, K: np.ndarray, w2c: np.ndarray) -> np.ndarray:
    """World points of a (Ho, Wo) depth map: X_cam = depth · K⁻¹ [u, v, 1]ᵀ at integer pixels,
    X_world = Rᵀ (X_cam − t)."""
    Ho, Wo = depth.shape
    v, u = np.mgrid[0:Ho, 0:Wo].astype(np.float64)
    pix = np.stack([u, v, np.ones_like(u)], -1)
    cam = (pix @ np.linalg.inv(K.astype(np.float64)).T) * depth[..., None]
    R, t = w2c[:, :3].astype(np.float64), w2c[:, 3].astype(np.float64)
    return (cam - t) @ R


@pytest.fixture(scope="module")
def server(tmp_path_factory):
    with LiveServer(tmp_path_factory.mktemp("scale-server")) as s:
        yield s


@pytest.fixture(scope="module")
def http(server):
    with httpx.Client(base_url=server.url, timeout=120) as c:
        yield c


@pytest.fixture(scope="module")
def synthetic(http, tmp_path_factory) -> str:
    video = write_synthetic_video(tmp_path_factory.mktemp("video") / "scene.mp4", frames=FRAMES)
    return upload(http, video, max_frames=FRAMES, resolution=RESOLUTION)


@pytest.fixture(scope="module")
def bikes(http) -> str:
    return upload(http, TEST_DATA / "bikes.mp4", max_frames=4, resolution=RESOLUTION)


def test_model_lists_the_scales(http):
    assert http.get("/model").json()["scales"] == [1.0, 0.5, 0.25]


@pytest.mark.parametrize("scale,divisor", [(0.5, 2), (0.25, 4)])
def test_every_field_of_a_scaled_answer_is_on_the_scaled_grid(http, synthetic, scale, divisor):
    size = (84 // divisor, 112 // divisor)
    f = get(http, "/query", video_id=synthetic, source=2, target=4, fields="all", scale=scale)["fields"]
    shapes = {k: v.shape for k, v in f.items()}
    assert shapes == {
        "depth": size,
        "depth_conf": size,
        "rays": (*size, 6),
        "ray_conf": size,
        "extrinsics": (3, 4),
        "intrinsics": (3, 3),
        "points": (*size, 3),
        "motion": (*size, 3),
        "motion_conf": size,
        "points_target": (*size, 3),
        "colors": (*size, 3),
    }
    assert f["colors"].dtype == np.uint8 and all(v.dtype == np.float32 for k, v in f.items() if k != "colors")
    assert all(np.isfinite(v).all() for v in f.values()) and (f["depth"] > 0).all()
    # the same through the video's path and in a batch (the scale of the body applies to every pair)
    path = get(http, f"/videos/{synthetic}/query", source=2, target=4, fields="all", scale=scale)["fields"]
    assert all(np.array_equal(path[k], f[k]) for k in f)
    body = {"video_id": synthetic, "pairs": [{"source": 2, "target": 4}, {"source": 3}], "fields": ["all"]}
    batch = msgpack_arrays(http.post("/query", json={**body, "scale": scale}, headers=MSGPACK))["results"]
    assert all(np.allclose(batch[0]["fields"][k], f[k], atol=1e-5) for k in f)
    still = batch[1]["fields"]  # target == source: zero motion on the same grid, the head not run
    assert still["motion"].shape == (*size, 3) and not still["motion"].any()
    assert np.array_equal(still["motion_conf"], still["depth_conf"]) and still["depth"].shape == size


def test_scaled_motion_is_the_full_resolution_motion_resampled(http, synthetic):
    full = get(http, "/query", video_id=synthetic, source=1, target=5, fields="all")["fields"]
    half = get(http, "/query", video_id=synthetic, source=1, target=5, fields="all", scale="0.5")["fields"]
    size = half["depth"].shape
    assert size == (42, 56)
    assert np.abs(full["motion"]).max() > 0  # there is motion to resample
    np.testing.assert_allclose(half["motion"], resample(full["motion"], size), rtol=1e-4, atol=1e-6)
    np.testing.assert_allclose(half["motion_conf"], resample(full["motion_conf"], size), rtol=1e-4, atol=1e-6)
    np.testing.assert_allclose(half["points_target"], half["points"] + half["motion"], rtol=1e-5, atol=1e-6)
    # the cameras of the image; the intrinsics moved to the grid: fx, skew, cx / ax, fy, cy / ay
    np.testing.assert_allclose(half["extrinsics"], full["extrinsics"], atol=1e-5)
    ax, ay = (112 - 1) / (56 - 1), (84 - 1) / (42 - 1)
    np.testing.assert_allclose(half["intrinsics"], np.diag([1 / ax, 1 / ay, 1]) @ full["intrinsics"], rtol=1e-5)
    # colours: the pixel the encoder saw nearest each grid point
    rows = np.rint(np.arange(42) * ay).astype(int)
    cols = np.rint(np.arange(56) * ax).astype(int)
    assert np.array_equal(half["colors"], full["colors"][rows[:, None], cols[None, :]])
    # scale 1 is the default
    one = get(http, "/query", video_id=synthetic, source=1, target=5, fields="all", scale="1")["fields"]
    assert all(np.array_equal(one[k], full[k]) for k in full)


def test_points_at_quarter_scale_are_the_unprojected_depth(http, synthetic):
    f = get(http, "/query", video_id=synthetic, source=3, fields="depth,camera,points", scale=0.25)["fields"]
    assert f["depth"].shape == (21, 28)
    want = unproject(f["depth"].astype(np.float64), f["intrinsics"], f["extrinsics"])
    scene = np.median(np.linalg.norm(want, axis=-1))
    assert np.abs(f["points"] - want).max() < 1e-4 * scene, np.abs(f["points"] - want).max()
    # with the full frame's intrinsics the same depth unprojects elsewhere: the test can tell
    full_K = get(http, "/query", video_id=synthetic, source=3, fields="camera")["fields"]["intrinsics"]
    wrong = unproject(f["depth"].astype(np.float64), full_K, f["extrinsics"])
    assert np.median(np.linalg.norm(f["points"] - wrong, axis=-1)) > 0.05 * scene


@pytest.mark.parametrize("video", ["synthetic", "bikes"])
@pytest.mark.parametrize("divisor", [2, 4])
def test_scaled_depth_is_close_to_the_full_resolution_depth_at_the_same_pixels(http, request, video, divisor):
    vid = request.getfixturevalue(video)
    errors = []
    for source in (0, 2, 3):
        full = get(http, "/query", video_id=vid, source=source, fields="depth")["fields"]["depth"]
        scaled = get(http, "/query", video_id=vid, source=source, fields="depth", scale=1 / divisor)["fields"]["depth"]
        assert scaled.shape == (full.shape[0] // divisor, full.shape[1] // divisor)
        ref = resample(full, scaled.shape)
        errors.append((np.abs(scaled - ref) / ref).ravel())
    median = float(np.median(np.concatenate(errors)))
    assert 0 < median <= DEPTH_BOUND[divisor], median


def test_an_unserved_scale_is_the_documented_422(http, synthetic):
    for bad in ("0.3", "2", "0", "-0.5", "half", "nan", "inf", "true", ""):
        assert_error(
            http.get("/query", params={"video_id": synthetic, "source": 0, "scale": bad}), 422, "invalid_scale"
        )
    assert_error(http.get(f"/videos/{synthetic}/query", params={"source": 0, "scale": "0.125"}), 422, "invalid_scale")
    for bad in (0.3, 2, "0.5", True, None, [0.5], {"k": 2}):
        r = http.post("/query", json={"video_id": synthetic, "pairs": [{"source": 0}], "scale": bad})
        if bad is None:  # JSON null: the default
            assert r.status_code == 200, r.text
        else:
            assert_error(r, 422, "invalid_scale")
    # an unknown video is still a 404 only for a valid scale: the scale is checked first, without a lookup
    assert_error(http.get("/query", params={"video_id": "nope", "source": 0, "scale": "0.3"}), 422, "invalid_scale")
