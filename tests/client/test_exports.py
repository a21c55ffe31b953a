"""Video.export: every format read back with its own reader, equal to what the API answers."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

trimesh = pytest.importorskip("trimesh")

FLIP = np.diag([1.0, -1.0, -1.0])  # OpenCV -> glTF/OpenGL axes


@pytest.fixture(scope="module")
def api(video):
    """What the API says: every frame's points at frame 1's time, colours, cameras."""
    results = video.query([(i, 1) for i in range(video.frame_count)], fields="points_target,motion_conf,colors")
    pts = np.concatenate([r.points_target.reshape(-1, 3) for r in results])
    rgb = np.concatenate([r.colors.reshape(-1, 3) for r in results])
    return pts, rgb, video.cameras()


def _quat_to_R(w, x, y, z):
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
            [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
            [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
        ]
    )


def test_glb_has_the_coloured_points_and_a_frustum_per_camera(video, api, tmp_path):
    pts, rgb, cams = api
    out = video.export(tmp_path / "scene.glb", "glb", target=1)
    scene = trimesh.load(out)
    cloud = scene.geometry["points"]
    assert isinstance(cloud, trimesh.PointCloud) and len(cloud.vertices) == len(pts)
    np.testing.assert_allclose(cloud.vertices, pts @ FLIP.T, rtol=1e-6, atol=1e-6)
    assert np.array_equal(np.asarray(cloud.colors)[:, :3], rgb)
    lines = scene.geometry["cameras"]
    assert len(lines.vertices) == 2 * 8 * video.frame_count  # segments: 4 rays + 4 rectangle edges a camera
    centres = cams.camera_to_world()[:, :3, 3] @ FLIP.T
    assert np.abs(lines.vertices[:, None] - centres[None]).sum(-1).min(axis=0).max() < 1e-6  # every centre drawn


def test_ply_round_trips_through_trimesh(video, api, tmp_path):
    pts, rgb, _ = api
    cloud = trimesh.load(video.export(tmp_path / "scene.ply", "ply", target=1))
    np.testing.assert_allclose(cloud.vertices, pts, rtol=1e-6, atol=1e-6)
    assert np.array_equal(np.asarray(cloud.colors)[:, :3], rgb)
    few = trimesh.load(video.export(tmp_path / "few.ply", "ply", target=1, stride=2))
    assert len(few.vertices) == sum(((h + 1) // 2) * ((w + 1) // 2) for h, w in [video.image_size] * video.frame_count)


def test_colmap_text_model(video, api, tmp_path):
    pts, rgb, cams = api
    root = video.export(tmp_path / "colmap", "colmap", target=1)
    cam_rows = [r.split() for r in (root / "cameras.txt").read_text().splitlines() if not r.startswith("#")]
    img_rows = [r.split() for r in (root / "images.txt").read_text().splitlines() if r and not r.startswith("#")]
    assert len(cam_rows) == len(img_rows) == video.frame_count
    H, W = video.image_size
    for k, (cam, img) in enumerate(zip(cam_rows, img_rows)):
        assert cam[1] == "PINHOLE" and (int(cam[2]), int(cam[3])) == (W, H)
        K = cams.intrinsics[k]
        np.testing.assert_allclose([float(v) for v in cam[4:8]], [K[0, 0], K[1, 1], K[0, 2], K[1, 2]], rtol=1e-6)
        q, t = [float(v) for v in img[1:5]], [float(v) for v in img[5:8]]
        np.testing.assert_allclose(_quat_to_R(*q), cams.extrinsics[k][:, :3], atol=1e-5)
        np.testing.assert_allclose(t, cams.extrinsics[k][:, 3], atol=1e-6)
        assert (root / "images" / img[9]).is_file()
    p3d = np.loadtxt(root / "points3D.txt", comments="#")
    np.testing.assert_allclose(p3d[:, 1:4], pts, rtol=1e-6, atol=1e-6)
    assert np.array_equal(p3d[:, 4:7].astype(np.uint8), rgb)


def test_nerfstudio_transforms(video, api, tmp_path):
    import cv2

    _, _, cams = api
    root = video.export(tmp_path / "ns", "nerfstudio")
    doc = json.loads((root / "transforms.json").read_text())
    assert doc["camera_model"] == "OPENCV" and len(doc["frames"]) == video.frame_count
    for k, frame in enumerate(doc["frames"]):
        c2w_gl = np.asarray(frame["transform_matrix"])
        w2c = np.linalg.inv(c2w_gl @ np.diag([1.0, -1.0, -1.0, 1.0]))  # back to OpenCV axes
        np.testing.assert_allclose(w2c[:3], cams.extrinsics[k], atol=1e-5)
        assert frame["fl_x"] == pytest.approx(float(cams.intrinsics[k][0, 0]))
        img = cv2.imread(str(root / frame["file_path"]))
        assert img.shape[:2] == tuple(video.image_size)


def test_the_server_export_equals_the_sdk_export(video, fourrc_server, tmp_path):
    """GET /videos/{id}/export is built by the same writers from the same answers."""
    import io
    import zipfile

    import httpx

    with httpx.Client(base_url=fourrc_server.url, timeout=120) as http:
        for fmt, suffix in (("ply", ".ply"), ("glb", ".glb")):
            r = http.get(f"/videos/{video.id}/export", params={"format": fmt, "target": 1})
            assert r.status_code == 200, r.text
            mine = video.export(tmp_path / f"sdk{suffix}", fmt, target=1)
            server = tmp_path / f"server{suffix}"
            server.write_bytes(r.content)
            a, b = trimesh.load(mine), trimesh.load(server)
            va = a.geometry["points"].vertices if fmt == "glb" else a.vertices
            vb = b.geometry["points"].vertices if fmt == "glb" else b.vertices
            np.testing.assert_array_equal(va, vb)
        r = http.get(f"/videos/{video.id}/export", params={"format": "colmap"})
        assert r.headers["content-type"] == "application/zip"
        names = set(zipfile.ZipFile(io.BytesIO(r.content)).namelist())
        assert {"cameras.txt", "images.txt", "points3D.txt", "images/frame_00000.png"} <= names
        bad = http.get(f"/videos/{video.id}/export", params={"format": "obj"})
        assert bad.status_code == 422 and bad.json()["error"] == "invalid_request"
        far = http.get(f"/videos/{video.id}/export", params={"target": 99})
        assert far.status_code == 422 and far.json()["error"] == "frame_out_of_range"


def read_rrd(path) -> tuple[dict, dict]:
    """An .rrd read back with rerun's own reader: ({entity: {column: {frame: value}}} with
    static rows under frame None, the recording's StoreEntry).  Row ids and the recording's
    start time (which differ between any two recordings) are left out."""
    from rerun.chunk import RrdReader

    reader = RrdReader(path)
    (entry,) = reader.recordings()
    out: dict = {}
    for chunk in reader.stream():
        if chunk.entity_path == "/__properties":
            continue
        batch = chunk.to_record_batch()
        names = batch.schema.names
        frames = batch.column("frame").to_pylist() if "frame" in names else [None] * batch.num_rows
        for name in names:
            if name in ("rerun.controls.RowId", "frame"):
                continue
            for f, v in zip(frames, batch.column(name).to_pylist()):
                out.setdefault(chunk.entity_path, {}).setdefault(name, {})[f] = v
    return out, entry


def _rgba_to_rgb(packed) -> np.ndarray:
    """Rerun's colours: 0xRRGGBBAA per point -> (N, 3) uint8."""
    c = np.asarray(packed, np.uint32)
    return np.stack([(c >> 24) & 255, (c >> 16) & 255, (c >> 8) & 255], axis=-1).astype(np.uint8)


def _mat3(flat) -> np.ndarray:
    return np.asarray(flat, float).reshape(3, 3).T  # rerun stores 3x3 matrices column-major


@pytest.fixture(scope="module")
def rrd(video, tmp_path_factory):
    pytest.importorskip("rerun")
    return video.export(tmp_path_factory.mktemp("rrd") / "scene.rrd", "rrd")


def test_rrd_holds_every_frame_camera_depth_image_points_and_the_tracks(video, rrd):
    import cv2

    from fourrc.client import pixel_grid

    data, entry = read_rrd(rrd)
    assert (entry.application_id, entry.recording_id) == ("fourrc", video.id)
    S, (H, W) = video.frame_count, video.image_size
    geo = video.query([(i, i) for i in range(S)], fields="points,depth,colors")
    cams = video.cameras()
    c2w = cams.camera_to_world()
    tracks = video.tracks(0, pixel_grid(video.image_size, 12, 16))
    frames = list(range(S))

    assert sorted(data["/world/camera"]["time"]) == frames
    np.testing.assert_allclose(
        [data["/world/camera"]["time"][k].total_seconds() for k in frames], cams.timestamps, atol=1e-6
    )
    assert data["/world"]["ViewCoordinates:xyz"][None] == [[3, 2, 5]]  # RDF: world = frame 0's OpenCV camera
    cam, pts = data["/world/camera"], data["/world/points"]
    for k in frames:
        np.testing.assert_allclose(cam["Transform3D:translation"][k][0], c2w[k, :3, 3], rtol=1e-3, atol=1e-5)
        np.testing.assert_allclose(_mat3(cam["Transform3D:mat3x3"][k][0]), c2w[k, :3, :3], rtol=1e-3, atol=1e-5)
        np.testing.assert_allclose(_mat3(cam["Pinhole:image_from_camera"][k][0]), cams.intrinsics[k], rtol=1e-3)
        assert cam["Pinhole:resolution"][k][0] == [W, H] and cam["Pinhole:camera_xyz"][k] == [[3, 2, 5]]

        depth = np.frombuffer(bytes(data["/world/camera/depth"]["DepthImage:buffer"][k][0]), np.float32)
        np.testing.assert_allclose(depth.reshape(H, W), geo[k].depth, rtol=1e-3)
        image = np.frombuffer(bytes(data["/world/camera/image"]["Image:buffer"][k][0]), np.uint8).reshape(H, W, 3)
        png = cv2.imdecode(np.frombuffer(video.frame_image(k), np.uint8), cv2.IMREAD_COLOR)
        assert np.array_equal(image, cv2.cvtColor(png, cv2.COLOR_BGR2RGB))  # the exact pixels the model saw

        np.testing.assert_allclose(pts["Points3D:positions"][k], geo[k].points.reshape(-1, 3), rtol=1e-3, atol=1e-5)
        assert np.array_equal(_rgba_to_rgb(pts["Points3D:colors"][k]), geo[k].colors.reshape(-1, 3))

        strips = data["/world/tracks"]["LineStrips3D:strips"][k]  # grown to frame k
        assert len(strips) == 12 * 16
        np.testing.assert_allclose(
            np.asarray(strips, float), tracks.tracks[: k + 1].transpose(1, 0, 2), rtol=1e-3, atol=1e-5
        )
        assert np.array_equal(_rgba_to_rgb(data["/world/tracks"]["LineStrips3D:colors"][k]), tracks.colors)
    (path,) = data["/world/camera_path"]["LineStrips3D:strips"][None]
    np.testing.assert_allclose(path, c2w[:, :3, 3], rtol=1e-3, atol=1e-5)


def test_the_server_rrd_equals_the_sdk_rrd_and_rrd_takes_no_target(video, rrd, fourrc_server, tmp_path):
    import httpx

    with httpx.Client(base_url=fourrc_server.url, timeout=120) as http:
        r = http.get(f"/videos/{video.id}/export", params={"format": "rrd"})
        assert r.status_code == 200 and r.headers["content-type"] == "application/vnd.rerun.rrd", r.text
        (tmp_path / "server.rrd").write_bytes(r.content)
        assert read_rrd(tmp_path / "server.rrd")[0] == read_rrd(rrd)[0]
        bad = http.get(f"/videos/{video.id}/export", params={"format": "rrd", "target": 1})
        assert bad.status_code == 422 and bad.json()["error"] == "invalid_export"
    from fourrc.client.exports import InvalidExport

    with pytest.raises(InvalidExport, match="no target"):
        video.export(tmp_path / "x.rrd", "rrd", target=1)


def test_a_server_without_rerun_answers_rrd_with_501(fourrc_server, tmp_path):
    """rerun-sdk made unimportable for the server process (a package of that name that raises
    ImportError first on its path): format=rrd is 501 export_unavailable, the others still work."""
    import httpx
    from live_server import LiveServer

    blocker = tmp_path / "no-rerun" / "rerun"
    blocker.mkdir(parents=True)
    (blocker / "__init__.py").write_text('raise ImportError("rerun-sdk is not installed here")\n')
    env = {"PYTHONPATH": str(blocker.parent), "FOURRC_MAX_UPLOAD_BYTES": fourrc_server.env["FOURRC_MAX_UPLOAD_BYTES"]}
    with (
        LiveServer(tmp_path / "server", env, onnx_cache_dir=Path(fourrc_server.env["FOURRC_ONNX_CACHE_DIR"])) as s,
        httpx.Client(base_url=s.url, timeout=60) as http,
    ):
        r = http.get("/videos/anything/export", params={"format": "rrd"})
        assert r.status_code == 501, r.text
        body = r.json()
        assert body["error"] == "export_unavailable" and "rerun" in body["message"] and body["request_id"]
        assert http.get("/videos/anything/export", params={"format": "ply"}).status_code == 404


def test_rrd_camera_axes_on_a_turned_camera(tmp_path):
    """write_rrd on made-up arrays with a camera turned 30 degrees about y and moved: the pose in
    the recording is camera-to-world (rotation not transposed, translation the centre)."""
    pytest.importorskip("rerun")
    from fourrc.client.exports import camera_to_world, write_rrd
    from fourrc.client.types import Cameras, QueryResult

    a = np.radians(30)
    R = np.array([[np.cos(a), 0, np.sin(a)], [0, 1, 0], [-np.sin(a), 0, np.cos(a)]])
    ext = np.stack([np.eye(3, 4), np.concatenate([R, [[0.5], [-0.2], [1.0]]], axis=1)]).astype(np.float32)
    K = np.array([[40.0, 0, 15.5], [0, 42.0, 11.5], [0, 0, 1]], np.float32)
    cams = Cameras("v", ext, np.stack([K, K]), np.array([0.0, 0.25]), 0, (24, 32))
    rng = np.random.default_rng(0)
    results = [
        QueryResult(
            "v",
            k,
            k,
            0.25 * k,
            depth=rng.random((24, 32), dtype=np.float32) + 1,
            points=rng.random((24, 32, 3), dtype=np.float32),
            colors=rng.integers(0, 256, (24, 32, 3), dtype=np.uint8),
        )
        for k in range(2)
    ]
    data, _ = read_rrd(write_rrd(tmp_path / "t.rrd", results, cams))
    tasks = Path("/proc/self/task")
    if tasks.is_dir():  # a server writes one per export: none may leave a thread behind
        before = len(list(tasks.iterdir()))
        for k in range(3):
            write_rrd(tmp_path / f"again{k}.rrd", results, cams)
        assert len(list(tasks.iterdir())) == before
    c2w = camera_to_world(ext.astype(float))
    for k in range(2):
        np.testing.assert_allclose(_mat3(data["/world/camera"]["Transform3D:mat3x3"][k][0]), c2w[k, :3, :3], atol=1e-6)
        np.testing.assert_allclose(data["/world/camera"]["Transform3D:translation"][k][0], c2w[k, :3, 3], atol=1e-6)
        np.testing.assert_allclose(_mat3(data["/world/camera"]["Pinhole:image_from_camera"][k][0]), K)
        assert data["/world/camera"]["Pinhole:resolution"][k][0] == [32, 24]
    assert "/world/tracks" not in data


@pytest.mark.anyio
async def test_the_async_sdk_writes_the_same_rrd(anyio_backend, fourrc_server, video, rrd, tmp_path):
    from fourrc.client import AsyncClient

    async with AsyncClient(fourrc_server.url, timeout=120) as client:
        v = await client.get_video(video.id)
        out = await v.export(tmp_path / "async.rrd", "rrd")
    assert read_rrd(out)[0] == read_rrd(rrd)[0]
