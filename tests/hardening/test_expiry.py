"""The cache lifetime (FOURRC_VIDEO_TTL_S) against a real API replica, worker and Redis: it
applies to encoded videos only.  An accepted upload waits in the queue as long as it takes, and an
encoded video whose latents expired answers 410 (upload again, same id) for
FOURRC_RECORD_KEEP_S more, not 404, and is listed as expired."""

from __future__ import annotations

import time

import pytest
from hardening_support import Deployment, assert_error, client, upload, videos
from support import wait_status

pytestmark = pytest.mark.redis

TTL_S = 2


def test_queued_uploads_outlive_the_cache_ttl_and_expired_videos_answer_410(tmp_path, redis_url):
    d = Deployment(tmp_path, redis_url, env={"FOURRC_VIDEO_TTL_S": str(TTL_S)})
    try:
        d.start()
        clip = videos(tmp_path, 1)[0]
        with client(d.url) as http:
            r = upload(http, clip)
            assert r.status_code == 202, r.text
            vid = r.json()["id"]
            time.sleep(TTL_S + 1.5)  # no worker yet: the job waits past the cache lifetime
            waiting = http.get(f"/videos/{vid}")
            assert waiting.status_code == 200 and waiting.json()["status"] == "queued", waiting.text
            d.worker("w1")
            ready = wait_status(http, vid)
            assert http.get("/query", params={"video_id": vid, "source": 0, "fields": "depth"}).status_code == 200
            time.sleep(max(0.0, ready["expires_at"] - time.time()) + 1.0)
            assert_error(http.get(f"/videos/{vid}"), 410, "gone")
            assert_error(http.get("/query", params={"video_id": vid, "source": 0}), 410, "gone")
            listed = {v["id"]: v["status"] for v in http.get("/videos").json()["videos"]}
            assert listed[vid] == "expired", listed  # the listing no longer calls it ready
            again = upload(http, clip)  # the same file and settings: the same id, encoded again
            assert again.status_code == 202 and again.json()["id"] == vid, again.text
            assert wait_status(http, vid)["status"] == "ready"
            assert {v["id"]: v["status"] for v in http.get("/videos").json()["videos"]}[vid] == "ready"
    finally:
        d.stop()
