"""The AsyncClient against a real fourrc server: every method, both ways of waiting, errors."""

from __future__ import annotations

import httpx
import numpy as np
import pytest
from helpers import FRAMES, RESOLUTION

from fourrc.client import (
    AsyncClient,
    AsyncVideo,
    BadRequestError,
    Cameras,
    Geometry,
    Motion,
    NotFoundError,
    PointMap,
    QueryResult,
    TooLargeError,
    Tracks,
    VideoFailedError,
)

TOL = dict(rtol=1e-4, atol=1e-4)


@pytest.mark.anyio
async def test_async_every_method(anyio_backend, fourrc_server, sample_video, video):
    seen: list[tuple[str, str]] = []

    async def record(request):
        seen.append((request.method, request.url.path))

    http = httpx.AsyncClient(timeout=60, event_hooks={"request": [record]})
    async with AsyncClient(fourrc_server.url, http_client=http) as client:
        data = sample_video.read_bytes()
        sent = []
        v = await client.upload(
            data, max_frames=6, resolution=RESOLUTION, chunk_size=4096, on_progress=lambda s, t: sent.append(s)
        )
        assert isinstance(v, AsyncVideo) and v.id != video.id
        assert sent == sorted(set(sent)) and sent[-1] == len(data)
        updates = []
        assert await v.wait(timeout=120, on_progress=lambda x: updates.append(x.status)) is v
        assert v.is_ready and v.frame_count == 6 and updates[-1] == "ready"
        assert ("GET", f"/videos/{v.id}/events") in seen
        H, W = v.image_size

        assert (await v.refresh()).is_ready
        listed = await client.list_videos()
        assert v.id in [x.id for x in listed] and all(isinstance(x, AsyncVideo) for x in listed)
        assert (await client.limits()).max_frames >= 6
        again = await client.get_video(v.id)
        assert again.timestamps == v.timestamps and isinstance(again, AsyncVideo)

        g = await v.geometry(1)
        assert isinstance(g, Geometry) and g.points.shape == (H, W, 3) and g.depth.shape == (H, W)
        m = await v.motion(1, 4)
        assert isinstance(m, Motion) and m.target == 4 and m.motion.shape == (H, W, 3)
        p = await v.points(1, 4)
        assert isinstance(p, PointMap)
        np.testing.assert_allclose(p.points, g.points + m.motion, **TOL)
        assert (await v.points(1, target_time=v.timestamps[4])).target == 4
        results = await v.query([(1, 4), {"source": 0, "target": 0}], fields="points_target")
        assert [type(r) for r in results] == [QueryResult, QueryResult]
        np.testing.assert_allclose(results[0].points_target, p.points, **TOL)
        small = await v.geometry(1, scale=0.25)
        assert small.depth.shape == (H // 4, W // 4)
        assert (await v.motion(1, 4, scale=0.5)).motion.shape == (H // 2, W // 2, 3)
        assert (await v.points(1, 4, scale=0.5)).points.shape == (H // 2, W // 2, 3)
        (half,) = await v.query([(1, 4)], fields="points_target", scale=0.5)
        np.testing.assert_allclose(half.points_target, (await v.points(1, 4, scale=0.5)).points, **TOL)
        assert (await client.model_info()).scales == (1.0, 0.5, 0.25)
        tr = await v.tracks(1, [(3, 4), (W - 1, H - 1)], targets=[1, 4])
        assert isinstance(tr, Tracks) and tr.tracks.shape == (2, 2, 3)
        np.testing.assert_allclose(tr.tracks[1], p.points[[4, H - 1], [3, W - 1]], **TOL)

        with pytest.raises(BadRequestError) as info:
            await v.geometry(0, fields=["nope"])
        assert info.value.code == "invalid_fields"
        with pytest.raises(BadRequestError) as info:
            await v.motion(0, 6)
        assert info.value.code == "frame_out_of_range"
        with pytest.raises(TooLargeError):
            await client.upload(b"\0" * 50_000)
        with pytest.raises(BadRequestError) as info:
            await client.upload(b"definitely not a video" * 50)
        assert info.value.code == "undecodable_video"

        await v.delete()
        with pytest.raises(NotFoundError):
            await client.get_video(v.id)
        with pytest.raises(NotFoundError):
            await v.tracks(0, [(1, 1)])
    assert not http.is_closed  # injected: not ours to close
    await http.aclose()


@pytest.mark.anyio
async def test_async_cameras(anyio_backend, fourrc_server, video):
    async with AsyncClient(fourrc_server.url) as client:
        v = await client.get_video(video.id)
        cams = await v.cameras()
    assert isinstance(cams, Cameras) and cams.extrinsics.shape == (FRAMES, 3, 4)
    assert cams.intrinsics.shape == (FRAMES, 3, 3) and cams.image_size == video.image_size
    np.testing.assert_allclose(cams.timestamps, video.timestamps)


@pytest.mark.anyio
async def test_async_wait_by_polling_and_failure(anyio_backend, fourrc_server, sample_video):
    async with AsyncClient(fourrc_server.url) as client:
        v = await client.upload(sample_video, max_frames=5, resolution=RESOLUTION)
        updates = []
        await v.wait(timeout=120, poll_interval=0.1, use_events=False, on_progress=lambda x: updates.append(x.status))
        assert v.is_ready and v.frame_count == 5 and updates[-1] == "ready"
        await client.delete_video(v.id)

        failed = await client.upload(sample_video, start=50.0, max_frames=FRAMES, resolution=RESOLUTION)
        with pytest.raises(VideoFailedError) as info:
            await failed.wait(timeout=60)
        assert "no frame" in info.value.message and failed.is_failed
        with pytest.raises(VideoFailedError):  # polling reaches the same verdict
            await (await client.get_video(failed.id)).wait(timeout=60, use_events=False)
        await failed.delete()
