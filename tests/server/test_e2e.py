"""The server end to end over real HTTP (uvicorn subprocesses, httpx), on the embedded store and
on a real Redis with separate worker processes.

Each mode uploads a short synthetic video once, waits until it is encoded, then runs every kind
of query and checks shapes, dtypes, consistency between endpoints, and that the encoder ran
exactly once however many queries followed.
"""

from __future__ import annotations

import json
import time

import httpx
import numpy as np
import pytest
from live_server import Deployment, LiveServer
from support import assert_error, metric_value, msgpack_arrays, wait_status, write_synthetic_video

RESOLUTION = 112  # processed frames 84 x 112 (patch grid 6 x 8) from 96 x 128 video
FRAMES = 6
MSGPACK = {"Accept": "application/msgpack"}
MOTION_PAIRS_PER_CALL = 2  # the embedded server's motion pixel budget (1 ORT thread), in 84 x 112 pairs


def get_mp(http: httpx.Client, url: str, **kw):
    r = http.get(url, headers=MSGPACK, **kw)
    assert r.headers["content-type"].startswith("application/msgpack"), r.text
    return msgpack_arrays(r)


def post_mp(http: httpx.Client, url: str, json: dict):
    return msgpack_arrays(http.post(url, json=json, headers=MSGPACK))


def wait_ready(http: httpx.Client, video_id: str, timeout: float = 300) -> dict:
    return wait_status(http, video_id, ("ready",), timeout)


def wait_encoding(http: httpx.Client, video_id: str, timeout: float = 120) -> None:
    deadline = time.monotonic() + timeout
    while http.get(f"/videos/{video_id}").json()["status"] != "encoding":
        assert time.monotonic() < deadline
        time.sleep(0.05)


def upload(http: httpx.Client, path, **params) -> httpx.Response:
    with open(path, "rb") as f:
        return http.post("/videos", params=params, content=f.read(), headers={"Content-Type": "video/mp4"})


@pytest.fixture(scope="session")
def synthetic_video(tmp_path_factory):
    return write_synthetic_video(tmp_path_factory.mktemp("video") / "scene.mp4", frames=FRAMES)


@pytest.fixture(scope="session")
def embedded_server(tmp_path_factory):
    env = {
        "FOURRC_MAX_UPLOAD_BYTES": "200000",
        "FOURRC_ORT_THREADS": "1",
        "FOURRC_BATCH_MOTION_PIXELS_PER_THREAD": str(MOTION_PAIRS_PER_CALL * 84 * 112),
    }
    with LiveServer(tmp_path_factory.mktemp("embedded"), env=env) as server:
        yield server


@pytest.fixture(scope="session")
def redis_deployment(tmp_path_factory, redis_url):
    """Two API replicas and one worker on the shared Redis."""
    d = Deployment(tmp_path_factory.mktemp("redis-mode"), redis_url, apis=2)
    try:
        for api in d.apis:
            api.start()
        d.worker("w1").wait_started()
        for api in d.apis:
            api.wait_ready()
        yield d
    finally:
        d.stop()


@pytest.fixture(scope="session", params=["embedded", "redis"])
def deployment(request):
    """(upload URL, query URL): the same process in embedded mode, two replicas with Redis."""
    if request.param == "embedded":
        server = request.getfixturevalue("embedded_server")
        return server.url, server.url
    d = request.getfixturevalue("redis_deployment")
    return d.apis[0].url, d.apis[1].url


def test_encode_once_then_query_everything(deployment, synthetic_video):
    upload_url, query_url = deployment
    with httpx.Client(base_url=upload_url, timeout=120) as up, httpx.Client(base_url=query_url, timeout=120) as q:
        runs_before = metric_value(q.get("/metrics").text, "fourrc_encoder_runs_total")
        r = upload(up, synthetic_video, max_frames=FRAMES, resolution=RESOLUTION)
        assert r.status_code == 202, r.text
        vid = r.json()["id"]
        assert r.headers["location"] == f"/videos/{vid}"
        status = wait_ready(q, vid)  # status read through the other replica
        assert status["frame_count"] == FRAMES and status["image_size"] == [84, 112]
        assert status["patch_grid"] == [6, 8] and status["source_size"] == [96, 128]
        assert np.allclose(status["timestamps"], np.arange(FRAMES) / 12.0, atol=1e-3)
        assert status["expires_at"] > time.time()
        H, W = status["image_size"]

        geo = get_mp(q, "/query", params={"video_id": vid, "source": 2, "fields": "all"})
        f = geo["fields"]
        assert geo["source"] == 2 and geo["target"] == 2
        assert f["depth"].shape == (H, W) and f["depth"].dtype == np.float32 and (f["depth"] > 0).all()
        assert f["depth_conf"].shape == (H, W) and (f["depth_conf"] >= 1).all()
        assert f["rays"].shape == (48, 64, 6) and f["ray_conf"].shape == (48, 64)
        assert f["extrinsics"].shape == (3, 4) and f["intrinsics"].shape == (3, 3)
        assert f["points"].shape == (H, W, 3) and np.isfinite(f["points"]).all()
        assert not f["motion"].any() and np.array_equal(f["points_target"], f["points"])  # tau = t_i

        # the point map is the unprojected depth: z of points in the frame's camera == depth
        R, t = f["extrinsics"][:, :3], f["extrinsics"][:, 3]
        cam = f["points"] @ R.T + t
        assert np.allclose(cam[..., 2], f["depth"], rtol=1e-3, atol=1e-4)

        mot = get_mp(q, "/query", params={"video_id": vid, "source": 2, "target_time": 0.33})
        assert mot["target"] == 4 and mot["requested_time"] == 0.33
        assert abs(mot["target_time"] - 4 / 12.0) < 1e-3
        m = mot["fields"]
        assert set(m) == {
            "depth",
            "depth_conf",
            "extrinsics",
            "intrinsics",
            "points",
            "motion",
            "motion_conf",
            "points_target",
        }
        assert m["motion"].shape == (H, W, 3) and m["motion_conf"].shape == (H, W)
        assert np.allclose(m["points_target"], m["points"] + m["motion"])
        assert np.allclose(m["points"], f["points"])  # the same frame's geometry, whichever query

        # JSON carries the same numbers as nested lists
        js = q.get("/query", params={"video_id": vid, "source": 2, "target": 4, "fields": "motion,camera"})
        assert js.status_code == 200 and js.headers["content-type"].startswith("application/json")
        jf = js.json()["fields"]
        assert set(jf) == {"motion", "extrinsics", "intrinsics"}
        assert np.allclose(np.array(jf["motion"], np.float32), m["motion"], atol=1e-6)

        batch = post_mp(
            q,
            "/query",
            {
                "video_id": vid,
                "pairs": [{"source": 2, "target": 4}, {"source": 0, "target": 5}, {"source": 3, "target_time": 0.25}],
                "fields": ["motion", "points_target"],
            },
        )
        assert [(p["source"], p["target"]) for p in batch["results"]] == [(2, 4), (0, 5), (3, 3)]
        assert np.allclose(batch["results"][0]["fields"]["motion"], m["motion"], atol=1e-5)
        assert not batch["results"][2]["fields"]["motion"].any()

        xy = [[10.0, 20.0], [55.5, 40.25], [111.0, 83.0]]
        tracks = post_mp(q, f"/videos/{vid}/tracks", {"source": 2, "points": xy})
        assert tracks["targets"] == list(range(FRAMES))
        assert tracks["tracks"].shape == (FRAMES, 3, 3) and tracks["confidence"].shape == (FRAMES, 3)
        # at integer pixels a track equals the dense point maps it was sampled from
        assert np.allclose(tracks["tracks"][2, 0], f["points"][20, 10], atol=1e-5)
        assert np.allclose(tracks["tracks"][4, 0], m["points_target"][20, 10], atol=1e-5)

        cams = get_mp(q, f"/videos/{vid}/cameras")
        assert cams["extrinsics"].shape == (FRAMES, 3, 4) and cams["intrinsics"].shape == (FRAMES, 3, 3)
        assert np.allclose(cams["extrinsics"][2], f["extrinsics"], atol=1e-5)
        assert 0 <= cams["reference_view"] < FRAMES

        # the same upload again: the same id, answered from the cache, no second encode
        again = upload(up, synthetic_video, max_frames=FRAMES, resolution=RESOLUTION)
        assert again.status_code == 200 and again.json()["id"] == vid and again.json()["status"] == "ready"
        other = upload(up, synthetic_video, max_frames=FRAMES - 1, resolution=RESOLUTION)
        assert other.json()["id"] != vid  # other pre-processing, other video

        metrics = q.get("/metrics").text
        assert metric_value(metrics, "fourrc_encoder_runs_total") - runs_before in (1, 2)  # + the other one
        wait_ready(q, other.json()["id"])
        metrics = q.get("/metrics").text
        assert metric_value(metrics, "fourrc_encoder_runs_total") - runs_before == 2
        assert metric_value(metrics, "fourrc_head_batch_size_count", 'head="motion"') >= 1
        assert 'fourrc_query_seconds_count{endpoint="tracks"}' in metrics

        assert up.delete(f"/videos/{vid}").status_code == 204
        assert q.get(f"/videos/{vid}").status_code == 404
        assert q.get("/query", params={"video_id": vid, "source": 0}).status_code == 404


def test_motion_calls_keep_to_the_pixel_budget_and_answer_as_one(embedded_server, synthetic_video):
    """5 motion pairs at a budget of 2 pairs' pixels run as 3 head calls (2 + 2 + 1) and answer
    exactly as the pairs asked one by one."""
    with httpx.Client(base_url=embedded_server.url, timeout=120) as http:
        vid = upload(http, synthetic_video, max_frames=FRAMES, resolution=RESOLUTION).json()["id"]
        wait_ready(http, vid)
        pairs = [(0, 1), (1, 3), (2, 5), (4, 0), (5, 2)]
        calls, items = "fourrc_head_calls_total", "fourrc_head_batch_size_sum"
        before = http.get("/metrics").text
        batch = post_mp(
            http,
            "/query",
            {"video_id": vid, "pairs": [{"source": a, "target": b} for a, b in pairs], "fields": ["motion"]},
        )
        after = http.get("/metrics").text
        delta = {
            k: metric_value(after, k, 'head="motion"') - metric_value(before, k, 'head="motion"')
            for k in (calls, items)
        }
        assert delta == {calls: 3, items: 5}
        for (a, b), res in zip(pairs, batch["results"]):
            one = get_mp(http, "/query", params={"video_id": vid, "source": a, "target": b, "fields": "motion"})
            np.testing.assert_array_equal(res["fields"]["motion"], one["fields"]["motion"])


def test_bad_input_gets_documented_errors_and_the_server_keeps_serving(embedded_server, synthetic_video, tmp_path):
    with httpx.Client(base_url=embedded_server.url, timeout=60) as http:
        check = assert_error

        check(http.post("/videos", content=b"this is not a video\n" * 50), 422, "undecodable_video")
        check(http.post("/videos", content=b""), 400, "empty_body")
        data = synthetic_video.read_bytes()
        check(http.post("/videos", content=data[: len(data) // 2]), 422, "undecodable_video")
        check(http.post("/videos", content=b"\0" * 210_000), 413, "too_large")  # Content-Length > limit

        def chunks():  # no Content-Length: the limit is enforced while streaming
            for _ in range(30):
                yield b"\0" * 10_000

        check(http.post("/videos", content=chunks()), 413, "too_large")
        check(http.post("/videos", json={"video": "x"}), 415, "unsupported_media_type")
        check(http.post("/videos", params={"stride": 2, "fps": 3}, content=data), 422)
        check(http.post("/videos", params={"max_frames": 10_000}, content=data), 422, "too_many_frames")
        check(http.post("/videos", params={"resolution": 30}, content=data), 422, "resolution_too_small")
        check(http.get("/videos/0123456789abcdef"), 404, "not_found")
        check(http.get("/query", params={"video_id": "nope", "source": 0}), 404, "not_found")
        cut = (
            b'--xyz\r\nContent-Disposition: form-data; name="file"; filename="a.mp4"\r\n'
            b"Content-Type: video/mp4\r\n\r\n" + data
        )  # no closing boundary
        check(
            http.post("/videos", content=cut, headers={"Content-Type": "multipart/form-data; boundary=xyz"}),
            400,
            "bad_multipart",
        )
        # multipart works too
        r = http.post(
            "/videos",
            params={"max_frames": FRAMES, "resolution": RESOLUTION},
            files={"file": ("scene.mp4", data, "video/mp4")},
        )
        assert r.status_code in (200, 202), r.text
        vid = r.json()["id"]
        wait_ready(http, vid)
        check(http.get("/query", params={"video_id": vid, "source": FRAMES}), 422, "frame_out_of_range")
        check(http.get("/query", params={"video_id": vid, "source": 0, "target": 99}), 422, "frame_out_of_range")
        check(http.get("/query", params={"video_id": vid, "source": 0, "target_time": 50.0}), 422, "frame_out_of_range")
        check(http.get("/query", params={"video_id": vid, "source": -1}), 422, "invalid_request")
        check(
            http.get("/query", params={"video_id": vid, "source": 0, "fields": "depth,colour"}), 422, "invalid_fields"
        )
        check(http.post("/query", json={"video_id": vid, "pairs": []}), 422, "invalid_request")
        json_type = {"Content-Type": "application/json"}
        check(http.post("/query", content=b"{not json", headers=json_type), 400, "malformed_body")
        check(http.post("/query", content=b'{"video_id": "\xff"}', headers=json_type), 400, "malformed_body")
        check(http.post("/query", content=b"", headers=json_type), 400, "empty_body")
        check(
            http.post(f"/videos/{vid}/tracks", content=b'{"source": 0}', headers={"Content-Type": "text/plain"}),
            415,
            "unsupported_media_type",
        )
        check(http.post("/query", content=b"[1, 2]", headers=json_type), 422, "invalid_request")  # JSON, wrong shape
        check(
            http.post("/videos", content=data, headers={"Content-Type": b"application/\xe9"}),
            415,
            "unsupported_media_type",
        )
        check(http.post(f"/videos/{vid}/tracks", json={"source": 0, "points": [[500, 5]]}), 422, "point_out_of_range")
        check(http.get("/no/such/route"), 404)
        # a misspelt parameter is refused, not ignored; the operations endpoints take none, and
        # accept what probes and scrapers add
        check(http.get("/query", params={"video_id": vid, "source": 0, "feilds": "depth"}), 422, "unknown_parameter")
        check(http.post("/videos", params={"max_frame": 8}, content=data), 422, "unknown_parameter")
        for path in ("/healthz", "/readyz", "/metrics", "/limits", "/model"):
            assert http.get(path, params={"probe": "1"}).status_code == 200, path
        # and it still answers
        ok = http.get("/query", params={"video_id": vid, "source": 1, "fields": "depth"})
        assert ok.status_code == 200 and len(ok.json()["fields"]["depth"]) == 84
        assert http.get("/readyz").status_code == 200


def test_redis_replica_restart_and_worker_killed_mid_job(redis_deployment, synthetic_video):
    d = redis_deployment
    with httpx.Client(base_url=d.apis[0].url, timeout=120) as a:
        vid = upload(a, synthetic_video, max_frames=FRAMES, resolution=RESOLUTION, start=0.05).json()["id"]
        wait_ready(a, vid)
        before = get_mp(a, "/query", params={"video_id": vid, "source": 1, "target": 3})
    # restart the replica that took the upload: latents and job state live in Redis
    d.apis[0].stop()
    d.apis[0].start().wait_ready()
    with httpx.Client(base_url=d.apis[0].url, timeout=120) as a:
        after = get_mp(a, "/query", params={"video_id": vid, "source": 1, "target": 3})
        assert np.array_equal(after["fields"]["motion"], before["fields"]["motion"])

        # a longer job, so that the only worker can be killed while it runs
        from support import TEST_DATA

        r = upload(a, TEST_DATA / "bikes.mp4", max_frames=48, resolution=252)
        assert r.status_code == 202, r.text
        vid = r.json()["id"]
        wait_encoding(a, vid)
        d.workers[0].kill()
        time.sleep(0.5)
        assert a.get(f"/videos/{vid}").json()["status"] == "encoding"  # nobody finished it
        d.worker("w2").wait_started()  # claims the abandoned job once it has been idle for 2 s
        status = wait_ready(a, vid, timeout=400)
        assert status["attempts"] == 2 and status["frame_count"] == 48
        q = get_mp(a, "/query", params={"video_id": vid, "source": 0, "target": 47, "fields": "motion"})
        assert q["fields"]["motion"].shape == (status["image_size"][0], status["image_size"][1], 3)


def test_redis_worker_shutdown_hands_the_job_back(redis_deployment, synthetic_video):
    """SIGTERM mid-job: the worker gives the job back (not counted as a failed attempt) and
    another worker finishes it; nothing acknowledged is lost."""
    from support import TEST_DATA

    d = redis_deployment
    for w in d.workers:
        w.stop()
    # no grace: a job that finishes in the moment between SIGTERM and the cancel is not handed back
    leaving = d.worker("leaving", FOURRC_WORKER_GRACE_S="0").wait_started()
    with httpx.Client(base_url=d.apis[1].url, timeout=120) as a:
        r = upload(a, TEST_DATA / "bikes.mp4", max_frames=40, resolution=252, start=0.5)
        assert r.status_code == 202, r.text
        vid = r.json()["id"]
        wait_encoding(a, vid)
        leaving.proc.terminate()
        leaving.proc.wait(60)
        assert "handing job back" in leaving.log_path.read_text()
        assert a.get(f"/videos/{vid}").json()["status"] == "queued"
        d.worker("staying").wait_started()
        status = wait_ready(a, vid, timeout=400)
        assert status["attempts"] == 1  # the interrupted run was given back, not failed


def test_frames_are_the_pixels_the_model_saw_and_colour_the_points(deployment, synthetic_video):
    """GET /videos/{id}/frames/{i}: PNG of exactly the processed frame (what the worker's decode
    and resize gave the encoder); ``colors`` of points and tracks are those pixels."""
    import cv2

    from fourrc.model.preprocess import resize_frame
    from fourrc.server.ingest.decode import Sampling, decode

    upload_url, query_url = deployment
    seen = decode(synthetic_video, Sampling(max_frames=FRAMES), lambda rgb: resize_frame(rgb, RESOLUTION)).frames
    with httpx.Client(base_url=upload_url, timeout=120) as up, httpx.Client(base_url=query_url, timeout=120) as q:
        vid = upload(up, synthetic_video, max_frames=FRAMES, resolution=RESOLUTION).json()["id"]
        wait_ready(q, vid)
        for i in (0, FRAMES - 1):
            r = q.get(f"/videos/{vid}/frames/{i}")
            assert r.status_code == 200 and r.headers["content-type"] == "image/png"
            png = cv2.cvtColor(cv2.imdecode(np.frombuffer(r.content, np.uint8), cv2.IMREAD_COLOR), cv2.COLOR_BGR2RGB)
            assert np.array_equal(png, seen[i])
        jpeg = q.get(f"/videos/{vid}/frames/2", params={"format": "jpeg", "quality": 95})
        assert jpeg.headers["content-type"] == "image/jpeg" and jpeg.content[:2] == b"\xff\xd8"
        decoded = cv2.imdecode(np.frombuffer(jpeg.content, np.uint8), cv2.IMREAD_COLOR)[..., ::-1]
        assert decoded.shape == seen[2].shape and np.abs(decoded.astype(int) - seen[2]).mean() < 4
        assert_error(q.get(f"/videos/{vid}/frames/{FRAMES}"), 422, "frame_out_of_range")
        assert_error(q.get(f"/videos/{vid}/frames/0", params={"format": "gif"}), 422)
        assert_error(q.get("/videos/nope/frames/0"), 404, "not_found")

        f = get_mp(q, "/query", params={"video_id": vid, "source": 3, "target": 5, "fields": "points_target,colors"})[
            "fields"
        ]
        assert f["colors"].dtype == np.uint8 and np.array_equal(f["colors"], seen[3])
        tracks = post_mp(q, f"/videos/{vid}/tracks", {"source": 3, "points": [[10, 20], [100.4, 70.6]]})
        assert np.array_equal(tracks["colors"], np.stack([seen[3][20, 10], seen[3][71, 100]]))


def test_root_redirects_to_the_docs_and_the_query_has_a_video_path(embedded_server, synthetic_video):
    with httpx.Client(base_url=embedded_server.url, timeout=120) as http:
        root = http.get("/", follow_redirects=False)
        assert root.status_code in (302, 307) and root.headers["location"] == "/docs"
        vid = upload(http, synthetic_video, max_frames=FRAMES, resolution=RESOLUTION).json()["id"]
        wait_ready(http, vid)
        a = get_mp(http, "/query", params={"video_id": vid, "source": 1, "target": 4})
        b = get_mp(http, f"/videos/{vid}/query", params={"source": 1, "target": 4})
        assert b["video_id"] == vid and set(a["fields"]) == set(b["fields"])
        assert all(np.array_equal(a["fields"][k], b["fields"][k]) for k in a["fields"])
        assert_error(http.get(f"/videos/{vid}/query", params={"source": 1, "trget": 4}), 422, "unknown_parameter")
        # Server-Timing says where a query's time went: each stage within the request's total
        from fourrc.server.timing import parse

        stages = parse(http.get("/query", params={"video_id": vid, "source": 2, "target": 5}).headers["server-timing"])
        assert {"fetch", "queue", "geometry", "motion", "render", "total"} <= set(stages), stages
        assert stages["motion"] > 0 and all(0 <= v <= stages["total"] for v in stages.values()), stages
        assert set(parse(http.get("/healthz").headers["server-timing"])) == {"total"}
        # every response carries an X-Request-ID; an error body and the server's log name it too
        ok = http.get("/healthz")
        assert len(ok.headers["x-request-id"]) == 32
        missing = http.get("/videos/0123456789abcdef0123456789abcdef", headers={"X-Request-ID": "trace-42.a"})
        body = assert_error(missing, 404, "not_found")
        assert missing.headers["x-request-id"] == body["request_id"] == "trace-42.a"
        odd = http.get("/videos/nope", headers={"X-Request-ID": "not sane id; " + "x" * 80})
        assert len(odd.headers["x-request-id"]) == 32 and odd.json()["request_id"] == odd.headers["x-request-id"]
        from fourrc.client import Client, NotFoundError

        with Client(embedded_server.url) as sdk:
            with pytest.raises(NotFoundError) as err:
                sdk.get_video("0123456789abcdef0123456789abcdef")
        assert err.value.request_id and err.value.request_id in str(err.value)
        r = http.post(
            "/videos",
            params={"max_frames": FRAMES - 2, "resolution": RESOLUTION},
            content=synthetic_video.read_bytes(),
            headers={"Content-Type": "video/mp4", "X-Request-ID": "upload-7"},
        )
        assert r.status_code == 202 and r.headers["x-request-id"] == "upload-7"
        accepted = [
            json.loads(line)
            for line in embedded_server.log_tail(400).splitlines()
            if line.startswith("{") and "upload accepted" in line
        ]
        assert any(doc.get("request_id") == "upload-7" for doc in accepted), accepted
        # CORS is off unless FOURRC_CORS_ORIGINS is set: no cross-origin grant
        pre = http.options("/limits", headers={"Origin": "https://app.example", "Access-Control-Request-Method": "GET"})
        assert "access-control-allow-origin" not in pre.headers


def test_cors_origins_setting(tmp_path):
    env = {"FOURRC_CORS_ORIGINS": "https://app.example"}
    with LiveServer(tmp_path, env=env) as server, httpx.Client(base_url=server.url, timeout=60) as http:
        ok = http.get("/limits", headers={"Origin": "https://app.example"})
        assert ok.headers["access-control-allow-origin"] == "https://app.example"
        other = http.get("/limits", headers={"Origin": "https://evil.example"})
        assert "access-control-allow-origin" not in other.headers
