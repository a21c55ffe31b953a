"""`fourrc predict` on tiny synthetic image files and a tiny video."""

from __future__ import annotations

import cv2
import numpy as np
import pytest
import torch

from fourrc.cli import main
from fourrc.model import FourRC, ModelConfig, save_checkpoint
from fourrc.model import default as default_mod
from fourrc.model.cli_predict import decode_video
from fourrc.model.preprocess import processed_size
from fourrc.server.ingest.decode import Sampling

H0, W0, RES = 40, 60, 56


@pytest.fixture
def image_files(tmp_path):
    rng = np.random.default_rng(0)
    paths = []
    for i in range(3):
        img = rng.integers(0, 256, (H0, W0, 3), dtype=np.uint8)
        p = tmp_path / f"frame{i}.png"
        cv2.imwrite(str(p), img)
        paths.append(str(p))
    return paths


@pytest.fixture
def untrained_default(monkeypatch, tmp_path):
    monkeypatch.delenv("FOURRC_CHECKPOINT", raising=False)
    monkeypatch.setattr(default_mod, "SHIPPED", tmp_path / "no-weights")


def test_predict_images_writes_every_key_with_the_documented_shapes(image_files, tmp_path, untrained_default, capsys):
    out = tmp_path / "result.npz"
    with pytest.warns(RuntimeWarning, match="UNTRAINED"):
        rc = main(
            ["predict", *image_files, "--resolution", str(RES), "--out", str(out), "--motion-source", "1", "--fps", "4"]
        )
    assert rc == 0 and "UNTRAINED" in capsys.readouterr().out
    H, W = processed_size(H0, W0, RES)
    h, w = H // 14, W // 14
    S = 3
    r = np.load(out)
    expected = {
        "depth": (S, H, W),
        "depth_conf": (S, H, W),
        "rays": (S, 8 * h, 8 * w, 6),
        "ray_conf": (S, 8 * h, 8 * w),
        "extrinsics": (S, 3, 4),
        "intrinsics": (S, 3, 3),
        "points": (S, H, W, 3),
        "timestamps": (S,),
        "frame_indices": (S,),
        "reference_view": (),
        "images": (S, H, W, 3),
        "motion": (S, H, W, 3),
        "motion_conf": (S, H, W),
        "preprocessing": (),
    }
    assert {k: r[k].shape for k in r.files} == expected
    assert r["depth"].dtype == np.float32 and r["images"].dtype == np.uint8
    np.testing.assert_allclose(r["timestamps"], [0.0, 0.25, 0.5])
    assert r["frame_indices"].tolist() == [0, 1, 2] and 0 <= int(r["reference_view"]) < S
    assert np.all(r["motion"][1] == 0)  # the source frame itself
    assert np.isfinite(r["points"]).all()
    # the processed images are the inputs resized (DA3's resize), not something else
    src = cv2.cvtColor(cv2.imread(image_files[0]), cv2.COLOR_BGR2RGB)
    from fourrc.model.preprocess import resize_frame

    np.testing.assert_array_equal(r["images"][0], resize_frame(src, RES))


def test_predict_video_with_stride_and_max_frames(tmp_path):
    path = tmp_path / "clip.mp4"
    writer = cv2.VideoWriter(str(path), cv2.VideoWriter_fourcc(*"mp4v"), 10.0, (W0, H0))
    assert writer.isOpened()
    rng = np.random.default_rng(1)
    for _ in range(6):
        writer.write(rng.integers(0, 256, (H0, W0, 3), dtype=np.uint8))
    writer.release()
    frames, ts, idx = decode_video(path, Sampling(max_frames=2, stride=2))
    assert frames.shape == (2, H0, W0, 3) and idx.tolist() == [0, 2]
    np.testing.assert_allclose(ts, [0.0, 0.2], atol=1e-6)
    torch.manual_seed(0)
    ck = tmp_path / "ck"
    save_checkpoint(FourRC(ModelConfig(preset="tiny")), ck)
    out = tmp_path / "v.npz"
    rc = main(
        [
            "predict",
            str(path),
            "--checkpoint",
            str(ck),
            "--resolution",
            "28",
            "--stride",
            "2",
            "--max-frames",
            "3",
            "--out",
            str(out),
        ]
    )
    assert rc == 0
    r = np.load(out)
    assert r["frame_indices"].tolist() == [0, 2, 4] and r["depth"].shape == (3, 14, 28)
    np.testing.assert_allclose(r["timestamps"], [0.0, 0.2, 0.4], atol=1e-6)
    assert "motion" not in r.files


def test_predict_samples_a_video_by_the_servers_rules_and_shows_its_stages(tmp_path, capsys):
    """6 frames at 10 fps: --max-frames 3 spreads them by timestamp as POST /videos does
    ([0, 3, 5]); --fps 5 --start 0.1 takes the first frame of each 0.2 s slot from 0.1 s."""
    path = tmp_path / "clip.mp4"
    writer = cv2.VideoWriter(str(path), cv2.VideoWriter_fourcc(*"mp4v"), 10.0, (W0, H0))
    rng = np.random.default_rng(2)
    for _ in range(6):
        writer.write(rng.integers(0, 256, (H0, W0, 3), dtype=np.uint8))
    writer.release()
    torch.manual_seed(0)
    ck = tmp_path / "ck"
    save_checkpoint(FourRC(ModelConfig(preset="tiny")), ck)
    base = ["predict", str(path), "--checkpoint", str(ck), "--resolution", "28"]
    for options, frames in ((["--max-frames", "3"], [0, 3, 5]), (["--fps", "5", "--start", "0.1"], [1, 3, 5])):
        out = tmp_path / f"{frames[0]}.npz"
        assert main([*base, *options, "--out", str(out)]) == 0
        r = np.load(out)
        assert r["frame_indices"].tolist() == frames
        np.testing.assert_allclose(r["timestamps"], np.array(frames) / 10.0, atol=1e-6)
    err = capsys.readouterr().err
    assert "s] loading the model" in err and "s] 3 frames; encoding" in err and "s] done" in err
    blocks = len(FourRC(ModelConfig(preset="tiny")).encoder.blocks)
    assert f"100% encoder block {blocks}/{blocks}" in err  # the bar over the encoder's blocks, full
    assert main([*base, "--stride", "2", "--fps", "5", "--out", str(out)]) == 2  # POST /videos' 422, as a CLI error
    assert "give stride or fps, not both" in capsys.readouterr().err


def test_predict_refuses_motion_without_a_motion_head_and_bad_inputs(image_files, tmp_path, capsys):
    ck = tmp_path / "geo-only"
    save_checkpoint(FourRC(ModelConfig(preset="tiny", time_token=False, motion_head=False)), ck)
    out = tmp_path / "r.npz"
    rc = main(
        [
            "predict",
            *image_files,
            "--checkpoint",
            str(ck),
            "--resolution",
            "28",
            "--out",
            str(out),
            "--motion-source",
            "0",
        ]
    )
    assert rc == 2 and "no motion head" in capsys.readouterr().err and not out.exists()
    assert main(["predict", str(tmp_path / "missing.png"), "--out", str(out)]) == 2
    assert main(["predict", *image_files, "--checkpoint", str(ck), "--out", str(out), "--motion-source", "7"]) == 2


def test_predict_names_the_file_it_writes_and_refuses_a_tiny_resolution(
    image_files, tmp_path, untrained_default, capsys
):
    with pytest.warns(RuntimeWarning, match="UNTRAINED"):
        assert main(["predict", *image_files, "--resolution", str(RES), "--out", str(tmp_path / "r")]) == 0
    assert (tmp_path / "r.npz").exists() and f"{tmp_path / 'r.npz'}:" in capsys.readouterr().out
    assert main(["predict", *image_files, "--resolution", "10", "--out", str(tmp_path / "s.npz")]) == 2
    assert "below 28" in capsys.readouterr().err and not (tmp_path / "s.npz").exists()
