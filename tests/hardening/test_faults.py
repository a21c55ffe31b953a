"""Faults (issue 7, item 3) with real processes: an API replica and `fourrc worker` processes on
two redis-server processes of the test's own (latents: allkeys-lru; state: noeviction; both
with an append-only file, so a stopped Redis comes back with what it had acknowledged).

The tests run in order on one deployment; each asserts what the client sees and that nothing
acknowledged was lost."""

from __future__ import annotations

import threading
import time

import httpx
import numpy as np
import pytest
import redis
from hardening_support import Deployment, assert_error, client, msgpack_arrays, upload, videos, wait_status
from support import TEST_DATA, RedisServer, free_port, metric_value

pytestmark = pytest.mark.redis
MSGPACK = {"Accept": "application/msgpack"}


class Faulty:
    def __init__(self, tmp):
        self.tmp = tmp
        self.ports = {"latents": free_port(), "state": free_port()}
        self.args = {
            "latents": ("--maxmemory-policy", "allkeys-lru", "--appendonly", "yes", "--dir", str(self._dir("latents"))),
            "state": ("--maxmemory-policy", "noeviction", "--appendonly", "yes", "--dir", str(self._dir("state"))),
        }
        self.redis: dict[str, RedisServer] = {}
        self.d = Deployment(
            tmp,
            f"redis://127.0.0.1:{self.ports['latents']}/0",
            state_redis_url=f"redis://127.0.0.1:{self.ports['state']}/0",
            env={"FOURRC_STALE_UPLOAD_S": "0"},
        )
        self.clips = videos(tmp, 8)

    def _dir(self, name):
        path = self.tmp / f"redis-{name}"
        path.mkdir(parents=True, exist_ok=True)
        return path

    def redis_up(self) -> None:
        for name, port in self.ports.items():
            if name not in self.redis:
                self.redis[name] = RedisServer(*self.args[name], port=port)
            elif self.redis[name].proc is None:
                self.redis[name].start()

    def redis_down(self) -> None:
        for server in self.redis.values():
            server.stop()  # SIGTERM: the AOF is flushed, like a clean restart

    def latents(self) -> redis.Redis:
        return redis.Redis(port=self.ports["latents"])

    def lat_keys(self) -> list[bytes]:
        with self.latents() as r:
            return list(r.scan_iter(match=f"{self.d.prefix}:lat:*"))

    def stop(self) -> None:
        self.d.stop()
        for server in self.redis.values():
            server.stop()


@pytest.fixture(scope="module")
def faulty(tmp_path_factory):
    f = Faulty(tmp_path_factory.mktemp("faults"))
    try:
        f.d.start(ready=False)  # no Redis yet
        yield f
    finally:
        f.stop()


def wait_readyz(url: str, ready: bool, timeout: float = 120) -> dict:
    deadline = time.monotonic() + timeout
    with httpx.Client(base_url=url, timeout=10) as http:
        while time.monotonic() < deadline:
            try:
                r = http.get("/readyz")
                doc = r.json()
                if doc["ready"] == ready and (ready or doc["checks"]["model"] == "ok"):
                    assert r.status_code == (200 if ready else 503)
                    return doc
            except httpx.TransportError:
                pass
            time.sleep(0.2)
    raise AssertionError(f"/readyz never said ready={ready}")


def test_redis_unreachable_at_start_is_not_ready_then_ready_without_restart(faulty):
    d = faulty.d
    doc = wait_readyz(d.url, ready=False)  # the model loaded, the stores do not answer
    assert doc["checks"]["latent_store"].startswith("unreachable") and doc["checks"]["job_store"].startswith(
        "unreachable"
    )
    assert str(faulty.ports["latents"]) in doc["checks"]["latent_store"]  # says which
    with client(d.url) as http:
        r = http.get("/videos")
        assert_error(r, 503, "unavailable")
        assert int(r.headers["retry-after"]) >= 1
    pid = d.apis[0].proc.pid
    faulty.redis_up()
    wait_readyz(d.url, ready=True)
    assert d.apis[0].proc.pid == pid  # same process: it recovered by itself
    assert "the server runs OPEN" in d.apis[0].log_path.read_text()  # no keys: said at start
    d.worker("w1").wait_started()


def test_redis_lost_while_serving_answers_503_then_recovers_without_losing_anything(faulty):
    d = faulty.d
    with client(d.url) as http:
        vid = upload(http, faulty.clips[0]).json()["id"]
        wait_status(http, vid)
        params = {"video_id": vid, "source": 0, "target": 2, "fields": "motion,points"}
        before = msgpack_arrays(http.get("/query", params=params, headers=MSGPACK))
        pending = upload(http, faulty.clips[1])  # acknowledged just before the outage
        assert pending.status_code == 202
        faulty.redis_down()
        for r in (
            http.get("/query", params=params),
            http.get(f"/videos/{vid}"),
            http.get("/videos"),
            upload(http, faulty.clips[2]),
            http.post(f"/videos/{vid}/tracks", json={"source": 0, "points": [[1, 1]]}),
            http.get(f"/videos/{vid}/cameras"),
        ):
            assert_error(r, 503, "unavailable")
            assert int(r.headers["retry-after"]) >= 1
        assert "unreachable" in http.get("/readyz").json()["checks"]["latent_store"]
        assert d.apis[0].proc.poll() is None and all(w.proc.poll() is None for w in d.workers)
        faulty.redis_up()
        wait_readyz(d.url, ready=True)
        after = msgpack_arrays(http.get("/query", params=params, headers=MSGPACK))
        assert np.array_equal(after["fields"]["motion"], before["fields"]["motion"])
        assert np.array_equal(after["fields"]["points"], before["fields"]["points"])
        done = wait_status(http, pending.json()["id"])  # the acknowledged upload was not lost
        assert done["frame_count"] == 3
        listed = {v["id"]: v["status"] for v in http.get("/videos").json()["videos"]}
        assert listed == {vid: "ready", pending.json()["id"]: "ready"}


def test_corrupt_records_are_a_miss_never_wrong_numbers(faulty):
    d = faulty.d
    with client(d.url) as http, faulty.latents() as r:
        vid, other = (v["id"] for v in http.get("/videos").json()["videos"][::-1])
        key = f"{d.prefix}:lat:{vid}"
        blob = bytearray(r.hget(key, "f1.0"))  # frame 1: not in the API's hot cache yet
        blob[len(blob) // 2] ^= 0x40  # one flipped bit in the payload
        r.hset(key, "f1.0", bytes(blob))
        assert_error(http.get("/query", params={"video_id": vid, "source": 1}), 410, "gone")
        assert_error(http.get(f"/videos/{vid}"), 410, "gone")  # dropped whole: upload again
        assert not r.exists(key)
        r.hset(f"{d.prefix}:lat:{other}", "meta", b"\xc1 not msgpack")  # a corrupt header
        assert_error(http.get("/query", params={"video_id": other, "source": 0}), 410, "gone")
        assert metric_value(http.get("/metrics").text, "fourrc_corrupt_records_total") >= 1
        again = upload(http, faulty.clips[0])  # the same bytes: re-encoded under the same id
        assert again.status_code == 202 and again.json()["id"] == vid
        wait_status(http, vid)
        assert http.get("/query", params={"video_id": vid, "source": 1, "fields": "depth"}).status_code == 200


def test_worker_killed_mid_job_is_claimed_again_then_fails_after_the_attempt_budget(faulty):
    d = faulty.d
    for w in d.workers:
        w.stop()
    budget = {"FOURRC_JOB_MAX_ATTEMPTS": "2"}
    with client(d.url) as http:
        vid = upload(http, TEST_DATA / "bikes.mp4", max_frames=24, resolution=252).json()["id"]
        for attempt in (1, 2):
            worker = d.worker(f"doomed{attempt}", **budget).wait_started()
            deadline = time.monotonic() + 120
            while True:
                doc = http.get(f"/videos/{vid}").json()
                if doc["status"] == "encoding" and doc["attempts"] == attempt:
                    break
                assert time.monotonic() < deadline and doc["status"] != "failed", doc
                time.sleep(0.05)
            worker.kill()  # SIGKILL mid-job: nothing handed back
        d.worker("survivor", **budget).wait_started()  # claims it once idle for 2 s: over budget
        doc = wait_status(http, vid, want=("failed",))
        assert doc["error_code"] == "attempts_exhausted" and "interrupted 2 times" in doc["error"], doc
        assert_error(http.get("/query", params={"video_id": vid, "source": 0}), 409, "encode_failed")
        assert not any(vid in k.decode() for k in faulty.lat_keys())
        ok = upload(http, faulty.clips[3])  # the deployment keeps encoding
        assert wait_status(http, ok.json()["id"])["attempts"] == 1


def test_api_killed_mid_upload_leaves_nothing_visible(faulty):
    d = faulty.d
    with client(d.url) as http:
        before = http.get("/videos").json()["total"]
    hold, outcome = threading.Event(), {}

    def body():
        yield faulty.clips[4].read_bytes()[:4096]
        hold.wait(60)
        yield b"rest"

    def send():
        try:
            outcome["response"] = httpx.post(d.url + "/videos", content=body(), timeout=60)
        except httpx.HTTPError as exc:
            outcome["error"] = exc

    sender = threading.Thread(target=send)
    sender.start()
    deadline = time.monotonic() + 30
    while not list(d.upload_dir.glob("*.part")):
        assert time.monotonic() < deadline
        time.sleep(0.05)
    d.apis[0].proc.kill()
    d.apis[0].proc.wait(10)
    hold.set()
    sender.join(30)
    assert "error" in outcome, outcome  # never acknowledged
    d.apis[0].start().wait_ready()
    assert not list(d.upload_dir.glob("*.part"))  # the partial upload was removed at start
    with client(d.url) as http:
        assert http.get("/videos").json()["total"] == before


def test_full_latent_redis_evicts_whole_videos_only(faulty):
    d = faulty.d
    with client(d.url) as http, faulty.latents() as r:
        first = upload(http, faulty.clips[5]).json()["id"]
        wait_status(http, first)
        # samples=0: every field (the default samples 5 of a hash whose frame parts, PNG frames
        # and camera tokens differ in size by orders of magnitude)
        video_bytes = r.memory_usage(f"{d.prefix}:lat:{first}", samples=0)
        r.config_set("maxmemory", r.info("memory")["used_memory"] + int(2.5 * video_bytes))
        ids = [first]
        for clip in faulty.clips[6:8]:
            for end in (1.0, 2.0, 3.0):  # another sampling of all 3 frames: another video each time
                ids.append(upload(http, clip, end=end).json()["id"])
                wait_status(http, ids[-1])
        gone = 0
        for vid in ids:  # every acknowledged video answers in full or is cleanly gone
            q = http.get("/query", params={"video_id": vid, "source": 2, "target": 0, "fields": "motion"})
            if q.status_code == 410:
                gone += 1
                assert_error(http.get(f"/videos/{vid}"), 410, "gone")
            else:
                assert q.status_code == 200 and len(q.json()["fields"]["motion"]) == 84
        assert gone >= 1 and http.get(f"/videos/{ids[-1]}").status_code == 200
        for key in faulty.lat_keys():  # no torn video: every cached key is a committed whole
            # gen, meta, 3 frames, cams, 3 frame images
            assert r.hget(key, "meta") is not None and r.hlen(key) == 1 + 1 + 3 + 1 + 3
        assert http.get("/videos").json()["total"] >= len(ids)  # job state is on the other Redis

        # a Redis that refuses writes (noeviction at maxmemory): the encode fails cleanly
        r.config_set("maxmemory-policy", "noeviction")
        r.config_set("maxmemory", r.info("memory")["used_memory"] + 20_000)
        full = upload(http, faulty.clips[7], end=4.0).json()["id"]
        doc = wait_status(http, full, want=("failed",))
        assert doc["error_code"] == "store_full", doc
        assert not any(full in k.decode() for k in faulty.lat_keys())  # nothing half-written left
        r.config_set("maxmemory", 0)
        r.config_set("maxmemory-policy", "allkeys-lru")
        assert upload(http, faulty.clips[7], end=4.0).json()["id"] == full
        wait_status(http, full)
