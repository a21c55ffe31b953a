"""Disk round trip: rgb.mp4 decodes with OpenCV, scene.npz/meta.json reload exactly; the CLI."""

from __future__ import annotations

import json

import numpy as np

from fourrc.cli import main
from fourrc.synth import generate_scene, load, read_video

FIELDS = ("rgb", "depth", "object_id", "local", "poses", "intrinsics", "extrinsics", "times")


def test_save_load_round_trip(tmp_path):
    s = generate_scene(4, 7, 32, 48)
    s.save(tmp_path)
    video = read_video(tmp_path / "rgb.mp4")
    assert video.shape == s.rgb.shape
    assert np.abs(video.astype(np.int16) - s.rgb).mean() < 12  # lossy mp4v, but the same frames
    back = load(tmp_path)
    for k in FIELDS:
        assert np.array_equal(getattr(back, k), getattr(s, k)), k
        assert getattr(back, k).dtype == getattr(s, k).dtype
    assert back.primitives == s.primitives
    np.testing.assert_array_equal(back.positions(0, 6), s.positions(0, 6))
    rgb, *_ = back.render(2)
    assert np.array_equal(rgb, s.rgb[2])
    meta = json.loads((tmp_path / "meta.json").read_text())
    assert meta["seed"] == 4 and meta["shape"] == {"frames": 7, "height": 32, "width": 48}


def test_cli_writes_a_scene(tmp_path, capsys):
    out = tmp_path / "clip"
    rc = main(
        [
            "synth",
            "--seed",
            "2",
            "--frames",
            "3",
            "--out",
            str(out),
            "--height",
            "24",
            "--width",
            "32",
            "--static-camera",
        ]
    )
    assert rc == 0
    assert {p.name for p in out.iterdir()} == {"rgb.mp4", "scene.npz", "meta.json"}
    s = load(out)
    assert s.rgb.shape == (3, 24, 32, 3) and s.meta["options"]["static_camera"] is True
    assert read_video(out / "rgb.mp4").shape[0] == 3
    ref = generate_scene(2, 3, 24, 32, static_camera=True)
    assert np.array_equal(s.rgb, ref.rgb)
