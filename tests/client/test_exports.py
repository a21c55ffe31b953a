"""Video.export: every format read back with its own reader, equal to what the API answers."""

from __future__ import annotations

import json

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
