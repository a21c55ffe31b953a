"""PLY export: an independent reader (header parsed by hand, body with numpy) checks what
``PointMap.to_ply`` and ``Tracks.to_ply`` write."""

from __future__ import annotations

import numpy as np
from helpers import read_ply

from fourrc.client import PointMap, Tracks, pixel_grid


def test_point_map_ply_round_trip_skips_non_finite(tmp_path):
    rng = np.random.default_rng(0)
    pts = rng.normal(size=(4, 5, 3)).astype(np.float32)
    pts[1, 2] = np.nan
    pts[3, 0, 1] = np.inf
    conf = rng.uniform(1, 3, size=(4, 5)).astype(np.float32)
    colors = rng.integers(0, 256, size=(4, 5, 3), dtype=np.uint8)
    pm = PointMap(video_id="v", source=0, target=2, target_time=0.2, points=pts, confidence=conf)
    elements, header = read_ply(pm.to_ply(tmp_path / "p.ply", colors=colors))
    v = elements["vertex"]
    keep = np.isfinite(pts).all(-1).reshape(-1)
    assert len(v) == keep.sum() == 18
    assert [line.split()[-1] for line in header if line.startswith("property")] == [
        "x",
        "y",
        "z",
        "confidence",
        "red",
        "green",
        "blue",
    ]
    np.testing.assert_array_equal(np.stack([v["x"], v["y"], v["z"]], -1), pts.reshape(-1, 3)[keep])
    np.testing.assert_array_equal(v["confidence"], conf.reshape(-1)[keep])
    np.testing.assert_array_equal(np.stack([v["red"], v["green"], v["blue"]], -1), colors.reshape(-1, 3)[keep])
    # min_confidence drops points; float colours in [0, 1] are scaled; no confidence -> no property
    few, _ = read_ply(pm.to_ply(tmp_path / "q.ply", min_confidence=2.0))
    assert len(few["vertex"]) == int((keep & (conf.reshape(-1) >= 2.0)).sum())
    plain = PointMap(video_id="v", source=0, target=0, target_time=0.0, points=pts)
    only, header = read_ply(plain.to_ply(tmp_path / "r.ply", colors=np.ones((4, 5, 3))))
    assert only["vertex"].dtype.names == ("x", "y", "z", "red", "green", "blue")
    assert (only["vertex"]["red"] == 255).all()


def test_tracks_ply_vertices_and_edges(tmp_path):
    T, K = 4, 3
    tracks = np.arange(T * K * 3, dtype=np.float32).reshape(T, K, 3)
    tracks[2, 1] = np.nan  # breaks track 1 between t=1..2 and t=2..3
    conf = np.full((T, K), 2.0, np.float32)
    tr = Tracks(
        video_id="v",
        source=0,
        targets=np.array([0, 1, 2, 3]),
        target_times=np.array([0.0, 0.1, 0.2, 0.3]),
        points=np.zeros((K, 2), np.float32),
        tracks=tracks,
        confidence=conf,
    )
    elements, _ = read_ply(tr.to_ply(tmp_path / "t.ply"))
    v, e = elements["vertex"], elements["edge"]
    assert len(v) == T * K - 1
    assert v.dtype.names == ("x", "y", "z", "confidence", "t", "k")
    for row in v:  # each vertex is the sample (t, k)
        np.testing.assert_array_equal([row["x"], row["y"], row["z"]], tracks[row["t"], row["k"]])
    pairs = {
        (int(v[a]["t"]), int(v[a]["k"]), int(v[b]["t"]), int(v[b]["k"])) for a, b in zip(e["vertex1"], e["vertex2"])
    }
    expected = {(t, k, t + 1, k) for t in range(T - 1) for k in range(K)} - {(1, 1, 2, 1), (2, 1, 3, 1)}
    assert pairs == expected and len(e) == len(expected)


def test_pixel_grid_covers_the_frame():
    g = pixel_grid((84, 112), 3, 4)
    assert g.shape == (12, 2) and g.dtype == np.float32
    assert (g[:, 0] >= 0).all() and (g[:, 0] <= 111).all() and (g[:, 1] >= 0).all() and (g[:, 1] <= 83).all()
    assert len(np.unique(g[:, 0])) == 4 and len(np.unique(g[:, 1])) == 3
