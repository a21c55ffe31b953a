"""Limits (issue 7, item 2) against two real API replicas on a real Redis, with no encode worker
(so accepted uploads stay queued and the concurrent-encode limit is deterministic).

Each limit is a documented setting, is listed by GET /limits, and answers with its documented
413/422/429 JSON; the query token bucket lives in Redis, so both replicas draw from it."""

from __future__ import annotations

import json
import os
import subprocess
import sys
import textwrap
from concurrent.futures import ThreadPoolExecutor

import pytest
from hardening_support import Deployment, assert_error, client, make_key, upload, videos
from support import ROOT, write_synthetic_video

from fourrc.server.limits import MemoryTokenBucket, RedisTokenBucket

pytestmark = pytest.mark.redis

LIMITS = {
    "FOURRC_MAX_UPLOAD_BYTES": "200000",
    "FOURRC_MAX_DURATION_S": "0.3",
    "FOURRC_MAX_SOURCE_PIXELS": "20000",
    "FOURRC_MAX_REQUEST_BYTES": "20000",
    "FOURRC_MAX_ENCODES_PER_TENANT": "2",
    "FOURRC_QUERY_RATE_PER_S": "0.05",
    "FOURRC_QUERY_BURST": "6",
    "FOURRC_MAX_TRACK_POINTS": "10",
    "FOURRC_MAX_BATCH_PAIRS": "4",
    "FOURRC_MAX_FRAMES": "8",
}


@pytest.fixture(scope="module")
def limited(tmp_path_factory, redis_url):
    tmp = tmp_path_factory.mktemp("limits")
    keys = {t: make_key(t) for t in ("acme", "globex", "rl")}
    env = {**LIMITS, "FOURRC_API_KEYS": ",".join(line for _, line in keys.values())}
    d = Deployment(tmp, redis_url, apis=2, env=env)
    try:
        d.start()
        yield d, {t: k for t, (k, _) in keys.items()}
    finally:
        d.stop()


def test_limits_are_published(limited):
    d, keys = limited
    with client(d.url, keys["acme"]) as a:
        doc = a.get("/limits").json()
    assert doc["max_upload_bytes"] == 200000 and doc["max_duration_s"] == 0.3 and doc["max_source_pixels"] == 20000
    assert doc["max_encodes_per_tenant"] == 2 and doc["query_rate_per_s"] == 0.05 and doc["query_burst"] == 6
    assert doc["max_track_points"] == 10 and doc["max_batch_pairs"] == 4 and doc["max_frames"] == 8
    assert doc["max_request_bytes"] == 20000 and doc["auth_required"] is True
    assert doc["min_frame_side"] == 42  # 3 patches: smaller frames are 422 resolution_too_small


def test_bad_uploads_get_their_documented_errors(limited, tmp_path, short_video):
    d, keys = limited
    long_video = write_synthetic_video(tmp_path / "long.mp4", seed=2, frames=6)  # 0.42 s > 0.3 s
    big_frames = write_synthetic_video(tmp_path / "big.mp4", seed=2, frames=2, height=168, width=224)
    with client(d.url, keys["acme"]) as a:
        assert_error(a.post("/videos", content=b"\0" * 210_000), 413, "too_large")

        def chunks():  # no Content-Length: enforced while streaming
            for _ in range(30):
                yield b"\0" * 10_000

        assert_error(a.post("/videos", content=chunks()), 413, "too_large")
        assert_error(upload(a, long_video), 422, "video_too_long")
        body = assert_error(upload(a, big_frames), 422, "frame_too_large")
        assert "224x168" in body["message"]
        assert_error(upload(a, short_video, max_frames=9), 422, "too_many_frames")
        assert_error(upload(a, short_video, resolution=1000), 422, "resolution_too_large")
        assert a.get("/videos").json()["total"] == 0  # nothing of these was accepted
    assert not list(d.upload_dir.glob("*"))  # and nothing of them stays on disk


def test_json_bodies_and_query_sizes_are_bounded(limited):
    d, keys = limited
    vid = "0" * 32
    with client(d.url, keys["acme"]) as a:
        huge = {"video_id": vid, "pairs": [{"source": 0, "target": 1}] * 2000}
        assert_error(a.post("/query", json=huge), 413, "too_large")
        raw = json.dumps(huge).encode()

        def chunks():
            for i in range(0, len(raw), 4096):
                yield raw[i : i + 4096]

        assert_error(a.post("/query", content=chunks(), headers={"Content-Type": "application/json"}), 413, "too_large")
        assert_error(a.post("/query", json={"video_id": vid, "pairs": [{"source": 0}] * 5}), 422, "too_many_pairs")
        assert_error(
            a.post(f"/videos/{vid}/tracks", json={"source": 0, "points": [[1, 1]] * 11}), 422, "too_many_points"
        )
        assert a.get("/healthz").status_code == 200


def test_concurrent_encodes_per_tenant(limited, tmp_path):
    """At most 2 videos queued or encoding per tenant, checked atomically (4 parallel uploads:
    exactly 2 accepted), per tenant (another tenant is not affected), freed when one is deleted."""
    d, keys = limited
    clips = videos(tmp_path, 6)
    with client(d.apis[0].url, keys["globex"]) as g0, client(d.apis[1].url, keys["globex"]) as g1:
        with ThreadPoolExecutor(4) as pool:
            answers = list(pool.map(lambda k: upload((g0, g1)[k % 2], clips[k]), range(4)))
        accepted = [r for r in answers if r.status_code == 202]
        refused = [r for r in answers if r.status_code != 202]
        assert len(accepted) == 2, [r.text for r in answers]
        for r in refused:
            assert_error(r, 429, "too_many_encodes")
            assert int(r.headers["retry-after"]) >= 1
        # at the limit, a replay of an accepted upload (a client that lost the answer) is no new
        # encode: it gets 200 with the queued video, not 429
        first = next(k for k, r in enumerate(answers) if r.status_code == 202)
        replay = upload(g1, clips[first])
        assert replay.status_code == 200 and replay.json()["id"] == answers[first].json()["id"], replay.text
        listed = g1.get("/videos").json()
        assert sorted(v["id"] for v in listed["videos"]) == sorted(r.json()["id"] for r in accepted)
        assert all(v["status"] == "queued" for v in listed["videos"])  # no worker: they wait
        with client(d.url, keys["acme"]) as a:  # another tenant has its own allowance
            assert upload(a, clips[4]).status_code == 202
        assert_error(upload(g0, clips[5]), 429, "too_many_encodes")
        assert g0.delete(f"/videos/{accepted[0].json()['id']}").status_code == 204
        assert upload(g1, clips[5]).status_code == 202


def test_query_rate_is_one_bucket_per_tenant_shared_by_replicas(limited):
    d, keys = limited
    unknown = {"video_id": "0" * 32, "source": 0}
    with client(d.apis[0].url, keys["rl"]) as r0, client(d.apis[1].url, keys["rl"]) as r1:
        for k in range(6):  # the burst, spread over both replicas
            assert (r0, r1)[k % 2].get("/query", params=unknown).status_code == 404
        for http in (r0, r1):  # drained for both: the bucket is in Redis
            r = http.get("/query", params=unknown)
            assert_error(r, 429, "rate_limited")
            assert int(r.headers["retry-after"]) >= 1
    with client(d.apis[1].url, keys["acme"]) as a:  # other tenants draw from their own buckets
        assert a.get("/query", params=unknown).status_code == 404


@pytest.mark.anyio
@pytest.mark.parametrize("kind", ["memory", "redis"])
async def test_token_bucket(kind, redis_url, key_prefix):
    now = [100.0]
    bucket = (
        MemoryTokenBucket(2.0, 3, clock=lambda: now[0])
        if kind == "memory"
        else RedisTokenBucket.from_url(redis_url, 2.0, 3, prefix=key_prefix)
    )
    try:
        assert [await bucket.take("t") for _ in range(3)] == [0.0, 0.0, 0.0]
        wait = await bucket.take("t")
        assert 0 < wait <= 0.5  # one token comes every 0.5 s
        assert await bucket.take("other") == 0.0  # buckets are independent
        if kind == "memory":
            now[0] += 0.5
            assert await bucket.take("t") == 0.0 and await bucket.take("t") > 0
    finally:
        await bucket.close()


def test_decoding_a_long_large_video_holds_a_bounded_amount_of_memory(tmp_path):
    """400 frames of 640 x 480 (370 MB decoded) sampled to 8 small frames: the decoder's peak
    memory grows by far less than the video (frames are sampled and resized as they decode)."""
    script = textwrap.dedent("""
        import resource, sys
        from pathlib import Path
        import cv2, numpy as np
        from fourrc.server.ingest.decode import Sampling, decode, probe
        from fourrc.model.preprocess import resize_frame
        path = Path(sys.argv[1])
        w = cv2.VideoWriter(str(path), cv2.VideoWriter_fourcc(*"mp4v"), 25.0, (640, 480))
        rng = np.random.default_rng(0)
        base = rng.integers(0, 255, (480, 640, 3), np.uint8)
        for i in range(400):
            w.write(np.roll(base, i * 3, axis=1))
        w.release()
        probe(path, 100_000, 600.0, 3840 * 2160)
        before = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
        video = decode(path, Sampling(max_frames=8), lambda f: resize_frame(f, 112), 100_000, 600.0, 3840 * 2160)
        after = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
        assert video.frames.shape == (8, 84, 112, 3), video.frames.shape
        assert video.decoded_frames == 400
        print((after - before) // 1024)
    """)
    out = subprocess.run(
        [sys.executable, "-c", script, str(tmp_path / "big.mp4")],
        cwd=ROOT,
        capture_output=True,
        text=True,
        env={**os.environ, "OMP_NUM_THREADS": "1"},
    )
    assert out.returncode == 0, out.stderr
    grown_mib = int(out.stdout.split()[-1])
    print(f"decode grew the peak RSS by {grown_mib} MiB")
    assert grown_mib < 100, f"decode grew the peak RSS by {grown_mib} MiB"
