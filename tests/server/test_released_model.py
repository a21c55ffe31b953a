"""The server on a released-layout 4RC checkpoint (the official code's ``small``), end to end.

The official code (``tests/reference.py``) encodes the same processed frames the server does; the
server's answers (fp16 latents, ONNX Runtime heads) must equal the official forward and ``fourrc
predict``'s (``FourRC.forward``) within 1e-3 of each field's largest value, embedded and with Redis.
Two checkpoints on one Redis never mix: a video of the other model answers 409 model_mismatch,
and a worker of the other model fails the job with that code instead of encoding it.
"""

from __future__ import annotations

import httpx
import numpy as np
import pytest
from live_server import LiveServer, LiveWorker
from reference import compare_module, oracle
from support import assert_error, msgpack_arrays, wait_status, write_synthetic_video

from fourrc.model.preprocess import resize_frame
from fourrc.server.ingest.decode import Sampling, decode

RESOLUTION = 112  # 96 x 128 video -> 84 x 112 processed frames (patch grid 6 x 8)
FRAMES = 4
SOURCE = 2
TOL = 1e-3
MSGPACK = {"Accept": "application/msgpack"}


def rel(a, b) -> float:
    a, b = np.asarray(a, np.float64), np.asarray(b, np.float64)
    return float(np.abs(a - b).max() / max(np.abs(b).max(), 1e-12))


@pytest.fixture(scope="module")
def released(tmp_path_factory):
    """(video, checkpoint, official outputs in frame 0's camera, fourrc predict's outputs)."""
    ref, py = oracle()
    tmp = tmp_path_factory.mktemp("released-server")
    video = write_synthetic_video(tmp / "scene.mp4", frames=FRAMES)
    # the frames exactly as the server's worker decodes and resizes them
    decoded = decode(video, Sampling(max_frames=FRAMES), lambda rgb: resize_frame(rgb, RESOLUTION, "crop"))
    frames = decoded.frames
    assert frames.shape == (FRAMES, 84, 112, 3)
    images = (frames.transpose(0, 3, 1, 2) / 255.0).astype(np.float32)
    cmp = compare_module()
    ckpt, raw = cmp.run_reference(ref, py, "small", images, SOURCE, seed=11, workdir=tmp / "ref")
    official = cmp.official_in_frame0(raw)
    official["points_target"] = official["points"][SOURCE][None] + official["motion"]
    ours = cmp.run_fourrc(ckpt, images, SOURCE)
    return video, ckpt, official, ours


@pytest.fixture(scope="module")
def onnx_cache(tmp_path_factory):
    return tmp_path_factory.mktemp("released-onnx")


def _check_answers(http: httpx.Client, vid: str, official: dict, ours: dict) -> None:
    for k in range(FRAMES):
        r = http.get(
            "/query",
            params={"video_id": vid, "source": k, "fields": "depth,points,extrinsics,intrinsics,depth_conf"},
            headers=MSGPACK,
        )
        f = msgpack_arrays(r)["fields"]
        for name in ("depth", "depth_conf", "points", "extrinsics", "intrinsics"):
            assert rel(f[name], official[name][k]) <= TOL, (k, name, rel(f[name], official[name][k]))
            assert rel(f[name], ours[name][k]) <= TOL, (k, name)
    for target in range(FRAMES):
        if target == SOURCE:
            continue
        r = http.get(
            "/query",
            params={"video_id": vid, "source": SOURCE, "target": target, "fields": "motion,motion_conf,points_target"},
            headers=MSGPACK,
        )
        f = msgpack_arrays(r)["fields"]
        for name in ("motion", "motion_conf"):
            assert rel(f[name], official[name][target]) <= TOL, (target, name, rel(f[name], official[name][target]))
            assert rel(f[name], ours[name][target]) <= TOL, (target, name)
        assert rel(f["points_target"], official["points_target"][target]) <= TOL
    # tracks at integer pixels (x, y) are the official track_world there (P_q itself at t_q)
    pixels = [(10, 20), (100, 70), (55, 3)]
    tracks = msgpack_arrays(
        http.post(f"/videos/{vid}/tracks", json={"source": SOURCE, "points": pixels}, headers=MSGPACK)
    )["tracks"]
    expected = official["points_target"].copy()
    expected[SOURCE] = official["points"][SOURCE]
    want = np.stack([expected[:, y, x] for x, y in pixels], axis=1)  # (T, K, 3)
    assert tracks.shape == (FRAMES, len(pixels), 3) and rel(tracks, want) <= TOL
    cams = msgpack_arrays(http.get(f"/videos/{vid}/cameras", headers=MSGPACK))
    assert rel(cams["extrinsics"], official["extrinsics"]) <= TOL
    assert rel(cams["intrinsics"], official["intrinsics"]) <= TOL


def _upload(http: httpx.Client, video) -> str:
    r = http.post(
        "/videos",
        params={"max_frames": FRAMES, "resolution": RESOLUTION},
        content=video.read_bytes(),
        headers={"Content-Type": "video/mp4"},
    )
    assert r.status_code == 202, r.text
    return r.json()["id"]


def test_embedded_server_answers_as_the_official_code(released, onnx_cache, tmp_path):
    video, ckpt, official, ours = released
    with (
        LiveServer(tmp_path, env={"FOURRC_CHECKPOINT": str(ckpt)}, onnx_cache_dir=onnx_cache) as server,
        httpx.Client(base_url=server.url, timeout=120) as http,
    ):
        model = http.get("/model").json()
        assert (model["format"], model["preset"], model["motion"]) == ("4rc", "4rc-small", True)
        assert model["preprocessing"] == {
            "name": "4rc",
            "resize": "crop",
            "normalization": "unit",
            "resolution": 512,
            "max_frames": 30,
        }
        vid = _upload(http, video)
        doc = wait_status(http, vid, ("ready",), 600)
        assert doc["image_size"] == [84, 112] and doc["preprocessing"]["resolution"] == RESOLUTION
        assert doc["preprocessing"]["name"] == "4rc"
        _check_answers(http, vid, official, ours)


@pytest.mark.redis
def test_two_checkpoints_on_one_redis(released, onnx_cache, tmp_path, redis_url):
    """Released small (replica + worker) beside the default model (replica, no worker of its own)
    on one Redis and key prefix: answers equal the official code's; nothing crosses models."""
    import uuid

    video, ckpt, official, ours = released
    common = {
        "FOURRC_REDIS_URL": redis_url,
        "FOURRC_KEY_PREFIX": f"fourrc-test-{uuid.uuid4().hex[:8]}",
        "FOURRC_UPLOAD_DIR": str(tmp_path / "uploads"),
        "FOURRC_JOB_CLAIM_IDLE_MS": "2000",
        "FOURRC_JOB_HEARTBEAT_MS": "300",
    }
    released_env = {**common, "FOURRC_CHECKPOINT": str(ckpt)}
    api = LiveServer(tmp_path / "api-4rc", env=released_env, onnx_cache_dir=onnx_cache)
    other = LiveServer(tmp_path / "api-default", env=dict(common))  # the shipped default model
    worker = LiveWorker(tmp_path, env=released_env, name="w-4rc")
    try:
        api.start(), other.start(), worker.start()
        worker.wait_started()
        api.wait_ready(), other.wait_ready()
        with (
            httpx.Client(base_url=api.url, timeout=120) as http,
            httpx.Client(base_url=other.url, timeout=120) as http2,
        ):
            vid = _upload(http, video)
            wait_status(http, vid, ("ready",), 600)
            _check_answers(http, vid, official, ours)
            # the default model's replica never decodes the released model's latents
            r = http2.get("/query", params={"video_id": vid, "source": 0})
            body = assert_error(r, 409, "model_mismatch")
            assert body["video_model"] == http.get("/model").json()["hash"]
            # and the released model's worker never encodes a job queued for the default model
            vid2 = _upload(http2, video)
            doc = wait_status(http2, vid2, ("failed",), 300)
            assert doc["error_code"] == "model_mismatch" and doc["preprocessing"] is not None
    finally:
        for p in (worker, api, other):
            p.stop()
        import redis

        r = redis.Redis.from_url(redis_url)
        keys = list(r.scan_iter(match=f"{common['FOURRC_KEY_PREFIX']}:*"))
        if keys:
            r.delete(*keys)
