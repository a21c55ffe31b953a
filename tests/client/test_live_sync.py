"""The blocking Client against a real fourrc server (uvicorn subprocess, tiny model, real video)."""

from __future__ import annotations

import math
import os

import httpx
import numpy as np
import pytest
from helpers import FRAMES, MAX_UPLOAD_BYTES, RESOLUTION, read_ply

from fourrc.client import (
    BadRequestError,
    Cameras,
    Client,
    Geometry,
    Motion,
    NotFoundError,
    NotReadyError,
    PointMap,
    QueryResult,
    TooLargeError,
    Tracks,
    UnsupportedMediaTypeError,
    VideoFailedError,
    pixel_grid,
)

TOL = dict(rtol=1e-4, atol=1e-4)


def recording_client(url: str) -> tuple[Client, list[tuple[str, str]]]:
    """A Client whose (injected) httpx client records every request it sends."""
    seen: list[tuple[str, str]] = []
    http = httpx.Client(timeout=60, event_hooks={"request": [lambda r: seen.append((r.method, r.url.path))]})
    return Client(url, http_client=http), seen


# -- videos -----------------------------------------------------------------------------------
def test_video_status(client, video, sample_video):
    assert video.is_ready and video.status == "ready" and video.progress == 1.0
    assert video.frame_count == FRAMES and len(video.timestamps) == FRAMES
    assert video.timestamps == sorted(video.timestamps)
    H, W = video.image_size
    assert max(H, W) == RESOLUTION and H % 14 == 0 and W % 14 == 0
    assert video.patch_grid == (H // 14, W // 14)
    assert video.source_size == (64, 80)
    assert video.upload_bytes == sample_video.stat().st_size and video.resolution == RESOLUTION
    assert video.model is not None and video.model.preset
    again = client.get_video(video.id)
    assert (again.id, again.timestamps, again.image_size) == (video.id, video.timestamps, video.image_size)
    assert video.refresh() is video and video.is_ready


def test_same_file_and_settings_give_the_same_video(client, video, sample_video):
    with open(sample_video, "rb") as fh:  # a file object this time, and bytes
        assert client.upload(fh, max_frames=FRAMES, resolution=RESOLUTION).id == video.id
    same = client.upload(sample_video.read_bytes(), max_frames=FRAMES, resolution=RESOLUTION)
    assert same.id == video.id and same.is_ready


def test_upload_progress_wait_events_and_delete(fourrc_server, sample_video):
    client, seen = recording_client(fourrc_server.url)
    with client:
        total = sample_video.stat().st_size
        sent = []
        v = client.upload(
            sample_video,
            max_frames=4,
            resolution=RESOLUTION,
            chunk_size=2048,
            on_progress=lambda s, t: sent.append((s, t)),
        )
        assert [s for s, _ in sent] == sorted({s for s, _ in sent}) and sent[-1] == (total, total)
        assert len(sent) == math.ceil(total / 2048) and all(t == total for _, t in sent)
        assert v.status in ("queued", "encoding", "ready")
        updates = []
        assert v.wait(timeout=120, on_progress=lambda x: updates.append((x.status, x.progress))) is v
        assert v.is_ready and v.frame_count == 4 and updates[-1] == ("ready", 1.0)
        assert [p for _, p in updates] == sorted(p for _, p in updates)
        events = seen.index(("GET", f"/videos/{v.id}/events"))  # followed the SSE stream ...
        assert ("GET", f"/videos/{v.id}") not in seen[events:]  # ... and did not poll
        v.delete()
        with pytest.raises(NotFoundError) as info:
            client.get_video(v.id)
        assert info.value.code == "not_found"
        with pytest.raises(NotFoundError):
            v.geometry(0)


def test_wait_by_polling(fourrc_server, sample_video):
    client, seen = recording_client(fourrc_server.url)
    with client:
        v = client.upload(sample_video, max_frames=3, resolution=RESOLUTION)
        updates = []
        v.wait(timeout=120, poll_interval=0.1, use_events=False, on_progress=lambda x: updates.append(x.status))
        assert v.is_ready and updates[-1] == "ready"
        assert not any(path.endswith("/events") for _, path in seen)
        client.delete_video(v.id)
        with pytest.raises(NotFoundError):
            v.refresh()


def test_failed_encode_raises_video_failed(client, sample_video):
    v = client.upload(sample_video, start=100.0, resolution=RESOLUTION)  # no frame after 100 s
    with pytest.raises(VideoFailedError) as info:
        v.wait(timeout=60)
    assert "no frame" in info.value.message and info.value.video.status == "failed" and v.is_failed
    assert info.value.code == "empty_sampling" and v.error_code == "empty_sampling"
    with pytest.raises(NotReadyError) as info:
        v.geometry(0)
    assert info.value.code == "encode_failed"
    v.delete()


def test_list_videos_and_limits(client, video):
    listed = client.list_videos()
    assert video.id in [v.id for v in listed]
    mine = next(v for v in listed if v.id == video.id)
    assert mine.status == "ready" and mine.frame_count == video.frame_count
    assert client.list_videos(limit=1, offset=10_000) == []
    limits = client.limits()
    assert limits.max_upload_bytes == MAX_UPLOAD_BYTES and limits.max_frames >= FRAMES
    assert limits.auth_required is False


# -- queries ----------------------------------------------------------------------------------
def test_geometry(video):
    H, W = video.image_size
    h, w = video.patch_grid
    g = video.geometry(2)
    assert isinstance(g, Geometry) and (g.frame, g.source, g.target) == (2, 2, 2)
    assert g.target_time == pytest.approx(video.timestamps[2]) and g.video_id == video.id
    assert set(g.fields) == {"depth", "depth_conf", "extrinsics", "intrinsics", "points"}
    assert g.depth.shape == (H, W) and g.depth_conf.shape == (H, W) and g.points.shape == (H, W, 3)
    assert g.extrinsics.shape == (3, 4) and g.intrinsics.shape == (3, 3)
    assert all(a.dtype == np.float32 for a in g.fields.values())
    r = video.geometry(2, fields=["rays", "ray_conf"])
    assert set(r.fields) == {"rays", "ray_conf"} and r.rays.shape == (8 * h, 8 * w, 6)
    cam = video.geometry(2, fields="camera")
    assert set(cam.fields) == {"extrinsics", "intrinsics"}
    np.testing.assert_allclose(cam.extrinsics, g.extrinsics, **TOL)


def test_motion_and_points(video):
    H, W = video.image_size
    m = video.motion(0, 3)
    assert isinstance(m, Motion) and (m.source, m.target) == (0, 3) and m.moving
    assert set(m.fields) == {"motion", "motion_conf", "points_target"} and m.motion.shape == (H, W, 3)
    t5 = video.timestamps[5]
    by_time = video.motion(0, target_time=t5 + 0.01)
    assert by_time.target == 5 and by_time.target_time == pytest.approx(t5)
    assert by_time.requested_time == pytest.approx(t5 + 0.01)
    base = video.geometry(0).points
    p0 = video.points(0)
    assert isinstance(p0, PointMap) and (p0.source, p0.target) == (0, 0) and p0.confidence.shape == (H, W)
    np.testing.assert_allclose(p0.points, base, **TOL)
    np.testing.assert_allclose(video.points(0, 0).points, base, **TOL)
    p3 = video.points(0, 3)
    assert p3.target == 3
    np.testing.assert_allclose(p3.points, base + m.motion, **TOL)
    np.testing.assert_allclose(video.points(0, target_time=video.timestamps[3]).points, p3.points, **TOL)
    with pytest.raises(ValueError):
        video.motion(0)


def test_scale_reaches_every_query_method(client, video):
    H, W = video.image_size
    assert client.model_info().scales == (1.0, 0.5, 0.25)
    g = video.geometry(2, scale=0.5)
    assert g.depth.shape == (H // 2, W // 2) and g.points.shape == (H // 2, W // 2, 3)
    full = video.geometry(2)
    assert g.intrinsics[0, 0] < full.intrinsics[0, 0] / 1.9  # in pixels of the returned maps
    m = video.motion(0, 3, scale=0.25)
    assert m.motion.shape == m.points_target.shape == (H // 4, W // 4, 3)
    p = video.points(0, 3, scale=0.25)
    assert p.points.shape == (H // 4, W // 4, 3) and p.colors.shape == (H // 4, W // 4, 3)
    np.testing.assert_allclose(p.points, m.points_target, **TOL)
    (r,) = video.query([(1, 4)], fields="all", scale=0.5)
    assert r.rays.shape == (H // 2, W // 2, 6) and r.motion_conf.shape == (H // 2, W // 2)
    with pytest.raises(BadRequestError) as info:
        video.geometry(0, scale=0.3)
    assert (info.value.status_code, info.value.code) == (422, "invalid_scale")
    with pytest.raises(BadRequestError) as info:
        video.query([0], scale=2)
    assert info.value.code == "invalid_scale"
    with pytest.raises(TypeError):
        video.geometry(0, scale="0.5")


def test_batch_query(video):
    t4 = video.timestamps[4]
    results = video.query([(0, 0), (0, 3), {"source": 1, "target_time": t4}, 2], fields=["points_target", "depth"])
    assert [type(r) for r in results] == [QueryResult] * 4
    assert [(r.source, r.target) for r in results] == [(0, 0), (0, 3), (1, 4), (2, 2)]
    assert results[2].requested_time == pytest.approx(t4) and results[0].requested_time is None
    assert all(set(r.fields) == {"depth", "points_target"} for r in results)
    np.testing.assert_allclose(results[1].points_target, video.points(0, 3).points, **TOL)
    np.testing.assert_allclose(results[0].points_target, video.geometry(0).points, **TOL)
    default = video.query([(0, 1)])
    assert {"points", "motion", "points_target"} <= set(default[0].fields)


def test_tracks(video):
    H, W = video.image_size
    xy = np.array([[0, 0], [W - 1, H - 1], [10, 7], [W // 2, H // 3]], np.float32)  # integer pixels
    tr = video.tracks(1, xy)
    assert isinstance(tr, Tracks) and tr.source == 1
    assert list(tr.targets) == list(range(FRAMES)) and np.allclose(tr.target_times, video.timestamps)
    assert tr.tracks.shape == (FRAMES, 4, 3) and tr.confidence.shape == (FRAMES, 4)
    np.testing.assert_array_equal(tr.points, xy)
    cols, rows = xy[:, 0].astype(int), xy[:, 1].astype(int)
    np.testing.assert_allclose(tr.tracks[1], video.geometry(1).points[rows, cols], **TOL)  # t = source
    np.testing.assert_allclose(tr.tracks[6], video.points(1, 6).points[rows, cols], **TOL)
    some = video.tracks(1, xy, targets=[6, 2])
    assert list(some.targets) == [6, 2] and some.tracks.shape == (2, 4, 3)
    np.testing.assert_allclose(some.tracks[0], tr.tracks[6], **TOL)
    none = video.tracks(1, xy, targets=[])  # no targets: empty arrays (msgpack, as the SDK reads)
    assert none.tracks.shape == (0, 4, 3) and none.confidence.shape == (0, 4) and len(none.targets) == 0
    src = video.tracks(1, [(39.5, 31.5)], targets=[1], coords="source")  # decoded-video pixels
    H0, W0 = video.source_size
    np.testing.assert_allclose(src.points[0], [(39.5 + 0.5) * W / W0 - 0.5, (31.5 + 0.5) * H / H0 - 0.5], atol=1e-4)
    # every source pixel is valid, the edge ones too: they map up to half a processed pixel past
    # the outermost processed pixel centres and are clamped onto them
    corners = video.tracks(1, [(0, 0), (W0 - 1, H0 - 1)], targets=[1], coords="source")
    expected = np.clip((np.array([[0, 0], [W0 - 1, H0 - 1]]) + 0.5) * [W / W0, H / H0] - 0.5, 0, [W - 1, H - 1])
    np.testing.assert_allclose(corners.points, expected, atol=1e-4)
    with pytest.raises(BadRequestError) as err:
        video.tracks(1, [(W0 - 0.5, 0)], targets=[1], coords="source")
    assert (
        err.value.status_code == 422 and err.value.code == "point_out_of_range" and f"x <= {W0 - 1}" in str(err.value)
    )


def test_cameras(video):
    cams = video.cameras()
    assert isinstance(cams, Cameras) and cams.video_id == video.id
    assert cams.extrinsics.shape == (FRAMES, 3, 4) and cams.intrinsics.shape == (FRAMES, 3, 3)
    np.testing.assert_allclose(cams.timestamps, video.timestamps)
    assert 0 <= cams.reference_view < FRAMES and cams.image_size == video.image_size
    # the world is frame 0's camera (the paper's), whichever view the encoder used as reference
    np.testing.assert_allclose(cams.extrinsics[0], np.hstack([np.eye(3), np.zeros((3, 1))]), atol=1e-4)
    np.testing.assert_allclose(video.geometry(0).extrinsics, cams.extrinsics[0], atol=1e-4)
    np.testing.assert_allclose(video.geometry(FRAMES - 1).extrinsics, cams.extrinsics[-1], atol=1e-4)
    E = np.concatenate([cams.extrinsics, np.tile([[[0, 0, 0, 1]]], (FRAMES, 1, 1))], axis=1)
    np.testing.assert_allclose(E @ cams.camera_to_world(), np.tile(np.eye(4), (FRAMES, 1, 1)), atol=1e-4)
    assert cams.centers.shape == (FRAMES, 3)


def test_ply_from_the_server(video, tmp_path):
    pm = video.points(0, 5)
    elements, _ = read_ply(pm.to_ply(tmp_path / "p.ply"))
    v = elements["vertex"]
    keep = pm.valid.reshape(-1) & np.isfinite(pm.confidence).reshape(-1)
    assert len(v) == keep.sum() > 0
    np.testing.assert_array_equal(np.stack([v["x"], v["y"], v["z"]], -1), pm.points.reshape(-1, 3)[keep])
    np.testing.assert_array_equal(v["confidence"], pm.confidence.reshape(-1)[keep])
    tr = video.tracks(0, pixel_grid(video.image_size, 3, 4))
    elements, _ = read_ply(tr.to_ply(tmp_path / "t.ply"))
    ok = np.isfinite(tr.tracks).all(-1) & np.isfinite(tr.confidence)
    assert len(elements["vertex"]) == ok.sum() and len(elements["edge"]) == (ok[:-1] & ok[1:]).sum()


# -- errors -----------------------------------------------------------------------------------
def test_error_mapping(client, video):
    with pytest.raises(NotFoundError) as info:
        client.get_video("no-such-video")
    assert (info.value.status_code, info.value.code) == (404, "not_found") and "no-such-video" in info.value.message
    with pytest.raises(BadRequestError) as info:
        video.geometry(0, fields="depth,bogus")
    assert (info.value.status_code, info.value.code) == (422, "invalid_fields") and "bogus" in info.value.message
    for call in (
        lambda: video.geometry(FRAMES),
        lambda: video.motion(0, FRAMES + 3),
        lambda: video.motion(0, target_time=video.timestamps[-1] + 10),
        lambda: video.query([(FRAMES, 0)]),
        lambda: video.tracks(FRAMES, [(1, 1)]),
    ):
        with pytest.raises(BadRequestError) as info:
            call()
        assert info.value.code == "frame_out_of_range", info.value
    with pytest.raises(BadRequestError) as info:
        video.tracks(0, [(-5, 1)])
    assert info.value.code == "point_out_of_range"


def test_upload_errors(client):
    with pytest.raises(BadRequestError) as info:
        client.upload(b"this is not a video\n" * 200)
    assert info.value.code == "undecodable_video"
    with pytest.raises(TooLargeError) as info:
        client.upload(os.urandom(60_000))  # the session server accepts 40 000 bytes
    assert (info.value.status_code, info.value.code) == (413, "too_large")
    with pytest.raises(UnsupportedMediaTypeError) as info:
        client.upload(b"\x89PNG....", content_type="image/png")
    assert info.value.status_code == 415
    with pytest.raises(BadRequestError) as info:
        client.upload(b"")
    assert (info.value.status_code, info.value.code) == (400, "empty_body")
    with pytest.raises(BadRequestError) as info:
        client.upload(b"x" * 100, resolution=10)  # below the minimum: the server's own validation
    assert info.value.code == "invalid_request"


# -- examples ---------------------------------------------------------------------------------
@pytest.mark.parametrize("script", ["quickstart.py", "batch_motion.py"])
def test_examples_run(fourrc_server, sample_video, video, tmp_path, script):
    import subprocess
    import sys

    from support import ROOT

    cmd = [
        sys.executable,
        str(ROOT / "examples" / script),
        str(sample_video),
        "--url",
        fourrc_server.url,
        "--max-frames",
        str(FRAMES),
        "--resolution",
        str(RESOLUTION),
        "--out",
        str(tmp_path),
    ]
    if script == "quickstart.py":
        cmd += ["--grid", "4"]
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    written = sorted(tmp_path.glob("*.ply"))
    assert written, proc.stdout
    for path in written:
        elements, _ = read_ply(path)
        assert len(elements["vertex"]) > 0
    if script == "quickstart.py":
        assert {p.name for p in written} == {"frame0_points.ply", "frame0_tracks.ply"}
        assert len(read_ply(tmp_path / "frame0_tracks.ply")[0]["edge"]) > 0
    else:  # one row per frame; an in-between time is named on the row of the frame it snapped to
        rows = [line.split() for line in proc.stdout.splitlines() if line[:7].strip().isdigit()]
        assert [int(r[0]) for r in rows] == list(range(video.frame_count))
        ts = video.timestamps
        asked = [(a + b) / 2 for a, b in zip(ts[:-1:4], ts[1::4])]
        named = sorted((float(t.rstrip(",")), int(r[0])) for r in rows for t in r[5:])
        np.testing.assert_allclose([t for t, _ in named], sorted(asked), atol=1e-3)
        for t, frame in named:  # at a nearest frame (a midpoint may tie between two)
            assert abs(ts[frame] - t) <= np.abs(np.asarray(ts) - t).min() + 1e-3


def test_api_key_against_a_server_with_keys(tmp_path, sample_video):
    from live_server import LiveServer

    from fourrc.client import AuthenticationError, Client

    with LiveServer(tmp_path, env={"FOURRC_API_KEYS": "acme:k-3f9a1c7e2b5d8e60"}) as server:
        with Client(server.url, max_retries=0) as anonymous:
            with pytest.raises(AuthenticationError) as info:
                anonymous.limits()
            assert info.value.status_code == 401 and info.value.code == "unauthorized"
            assert anonymous.readiness().ready  # health endpoints stay open
        with Client(server.url, api_key="wrong", max_retries=0) as wrong, pytest.raises(AuthenticationError):
            wrong.list_videos()
        with Client(server.url, api_key="k-3f9a1c7e2b5d8e60") as acme:
            assert acme.limits().auth_required is True
            video = acme.upload(sample_video, max_frames=FRAMES, resolution=RESOLUTION).wait(timeout=120)
            assert [v.id for v in acme.list_videos()] == [video.id]
            assert video.geometry(0, fields="depth").depth.shape == tuple(video.image_size)


def test_list_videos_pages_through_the_total(client, sample_video):
    """list_videos() with no limit returns every video, fetched page by page up to ``total``."""
    import fourrc.client._client as sdk

    videos = [client.upload(sample_video, max_frames=k, resolution=RESOLUTION) for k in (1, 2, 3)]
    ids = {v.wait(timeout=120).id for v in videos}  # encoded: they hold no encode slot of later tests
    everything = client.list_videos()
    page = sdk.LIST_PAGE
    try:
        sdk.LIST_PAGE = 2  # force several pages
        paged = client.list_videos()
        assert [v.id for v in paged] == [v.id for v in everything] and ids <= {v.id for v in paged}
        assert [v.id for v in client.list_videos(limit=3, offset=1)] == [v.id for v in everything[1:4]]
    finally:
        sdk.LIST_PAGE = page
