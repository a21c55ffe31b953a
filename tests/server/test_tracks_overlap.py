"""/tracks runs its geometry call (the base points) beside its motion calls, as /query does.

The app runs in-process with its real services (embedded store and worker, the shipped model's
ONNX Runtime heads), so the test can see the two head calls from the inside: the geometry call
waits, in its worker thread, for the motion head's call to begin.  Run one after the other, the
motion call would begin only after the geometry call returned, and the wait would time out.
"""

from __future__ import annotations

import asyncio
import os
import threading

import httpx
import numpy as np
import pytest
from support import write_synthetic_video

from fourrc.server.app import create_app
from fourrc.server.settings import Settings

pytestmark = pytest.mark.anyio

FRAMES = 4


async def _ready(http: httpx.AsyncClient, timeout_s: float = 600) -> None:
    deadline = asyncio.get_running_loop().time() + timeout_s
    while (await http.get("/readyz")).status_code != 200:
        assert asyncio.get_running_loop().time() < deadline, "server not ready"
        await asyncio.sleep(0.2)


async def test_tracks_runs_its_geometry_call_beside_its_motion_calls(tmp_path):
    settings = Settings(
        upload_dir=tmp_path / "uploads",
        onnx_cache_dir=os.environ.get("FOURRC_TEST_ONNX_CACHE_DIR") or tmp_path / "onnx",
    )
    app = create_app(settings)
    video = write_synthetic_video(tmp_path / "scene.mp4", seed=3, frames=FRAMES, height=96, width=128)
    async with app.router.lifespan_context(app):
        transport = httpx.ASGITransport(app=app)
        async with httpx.AsyncClient(transport=transport, base_url="http://fourrc", timeout=120) as http:
            await _ready(http)
            r = await http.post(
                "/videos",
                params={"max_frames": FRAMES},
                content=video.read_bytes(),
                headers={"Content-Type": "video/mp4"},
            )
            assert r.status_code == 202, r.text
            vid = r.json()["id"]
            while (doc := (await http.get(f"/videos/{vid}")).json())["status"] not in ("ready", "failed"):
                await asyncio.sleep(0.1)
            assert doc["status"] == "ready", doc
            H, W = doc["image_size"]

            heads = app.state.services.query.heads
            motion_began = threading.Event()
            overlapped: list[bool] = []
            run_geometry, run_motion = heads.geometry._run, heads.motion._run

            def geometry(feeds):
                overlapped.append(motion_began.wait(timeout=20))
                return run_geometry(feeds)

            def motion(feeds):
                motion_began.set()
                return run_motion(feeds)

            heads.geometry._run, heads.motion._run = geometry, motion
            points = [[0.0, 0.0], [W - 1.0, H - 1.0], [W / 2, H / 3]]
            r = await http.post(f"/videos/{vid}/tracks", json={"source": 1, "points": points, "targets": [1, 3]})
            assert r.status_code == 200, r.text
            assert overlapped == [True]

            # and the answer is still P_1 + ΔP at the points, P_1 itself at the source's own time
            heads.geometry._run, heads.motion._run = run_geometry, run_motion
            tracks = np.asarray(r.json()["tracks"], np.float32)
            q = (await http.get("/query", params={"video_id": vid, "source": 1, "target": 3})).json()["fields"]
            pt, p = np.asarray(q["points_target"], np.float32), np.asarray(q["points"], np.float32)
            assert np.allclose(tracks[1, 0], pt[0, 0], atol=1e-5) and np.allclose(tracks[1, 1], pt[-1, -1], atol=1e-5)
            assert np.allclose(tracks[0, 0], p[0, 0], atol=1e-5) and np.allclose(tracks[0, 1], p[-1, -1], atol=1e-5)
